// Geometry that no camera ray sees must not change the image (issue 14):
// the ray offset is local to the triangle a ray leaves (engine/ray_offset.hpp),
// so a far triangle, a large one below the floor or a 1e15 one outside a
// closed Cornell-like room leave its image and its photons as they were.
#include "engine/ray_offset.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/path_tracer.hpp"
#include "engine/renderer.hpp"
#include "engine/stats.hpp"
#include "photon/photon_integrator.hpp"
#include "tests/support/test_scenes.hpp"

namespace gspm {
namespace {

using test::setUp;

// The closed Cornell-like room of the photon tests, seen from inside.
Scene room() {
  return test::cornellRoomFromFront(0.45, 24);
}

enum class Extra { None, Far, BelowFloor, Huge };

// The room with one more white triangle outside it, where no camera ray goes.
Scene roomWith(Extra extra) {
  Scene s = room();
  const uint32_t white = 0;  // cornellRoom's first material
  const uint32_t shape = uint32_t(s.shapeNames.size());
  s.shapeNames.push_back("outside");
  switch (extra) {
    case Extra::None:
      return s;
    case Extra::Far:  // a 1-unit triangle 1e5 away
      s.addTriangle({1e5, 0.5, 0.5}, {1e5 + 1.0, 0.5, 0.5}, {1e5, 1.5, 0.5}, white, shape);
      break;
    case Extra::BelowFloor:  // a 2e4-unit triangle just below the floor, facing it
      s.addTriangle({-1e4, -0.01, -1e4}, {0.0, -0.01, 2e4}, {1e4, -0.01, -1e4}, white, shape);
      break;
    case Extra::Huge:  // a 1e15 triangle below the room
      s.addTriangle({-1e15, -1.0, -1e15}, {0.0, -1.0, 1e15}, {1e15, -1.0, -1e15}, white, shape);
      break;
  }
  s.finalize();
  return s;
}

const char* nameOf(Extra e) {
  switch (e) {
    case Extra::None:
      return "none";
    case Extra::Far:
      return "a 1-unit triangle 1e5 away";
    case Extra::BelowFloor:
      return "a 2e4 triangle below the floor";
    case Extra::Huge:
      return "a 1e15 triangle";
  }
  return "";
}

double meanOf(const Image& image) {
  double sum = 0.0;
  for (const Color& c : image.pixels) sum += double(c.r + c.g + c.b) / 3.0;
  return sum / double(image.pixels.size());
}

RenderOptions options() {
  RenderOptions o;
  o.spp = 4;
  o.seed = 7;
  o.threads = 2;
  o.quiet = true;
  return o;
}

double pathTracedMean(const Scene& scene) {
  auto t = setUp(scene);
  PathTracer integrator(t->scene, *t->embree, *t->lights, 64, DirectLightMode::Mis);
  RenderStats stats;
  integrator.prepare(stats);
  return meanOf(renderImage(Camera(t->scene), integrator, options()).image);
}

struct PhotonImage {
  double mean = 0.0;
  uint64_t stored = 0;
};

PhotonImage photonImage(const Scene& scene) {
  auto t = setUp(scene);
  RenderSettings rs;
  rs.integrator = IntegratorKind::Photon;
  rs.parts.get<GatherSettings>().method = GatherMethod::Projection;
  rs.parts.get<GatherSettings>().samples = "geodesic:145";
  rs.parts.get<PhotonRenderSettings>().photons = 20000;
  rs.seed = 3;
  // The room's own radius (5% of its diagonal): the automatic one follows
  // the whole scene's size, which is not the offset's business.
  rs.parts.get<PhotonRenderSettings>().maxRadius = 0.05f * std::sqrt(3.0f);
  PhotonIntegrator integrator(t->scene, *t->embree, *t->lights, rs, true);
  RenderStats stats;
  integrator.prepare(stats);
  PhotonImage out;
  out.mean = meanOf(renderImage(Camera(t->scene), integrator, options()).image);
  out.stored = stats.toJson()["photons"]["stored_global"].get<uint64_t>();
  return out;
}

// An offset bounded by the triangle's own coordinates, whatever the scene's size.
TEST(RayOffset, IsLocalToTheTriangle) {
  const Scene base = roomWith(Extra::None);
  for (Extra e : {Extra::Far, Extra::BelowFloor}) {
    const Scene s = roomWith(e);
    ASSERT_TRUE(s.frame.identity()) << nameOf(e);
    for (uint32_t t = 0; t < base.triangleCount(); ++t)
      EXPECT_EQ(s.surfaceOffset(t), base.surfaceOffset(t)) << nameOf(e) << ", triangle " << t;
  }
  for (uint32_t t = 0; t < base.triangleCount(); ++t) {
    EXPECT_LE(base.surfaceOffset(t), kRayOffsetPerExtent * 1.0f);
    EXPECT_GT(base.surfaceOffset(t), 0.0f);
  }
  EXPECT_EQ(rayOffset(0.0f, 0.0f), kRayOffsetMin);
  // The larger of the size term and the rounding term.
  EXPECT_EQ(rayOffset(2.0f, 4.0f), 2.0f * kRayOffsetPerExtent);
  EXPECT_EQ(rayOffset(1e-3f, 4.0f), 4.0f * kRayOffsetPerMagnitude);
}

TEST(RayOffset, ShadowRayEndsOffBothSurfaces) {
  const Ray r =
      shadowRayBetween(Vec3(0.0f), Vec3(0, 1, 0), 1e-3f, Vec3(0, 10, 0), Vec3(0, -1, 0), 2e-3f);
  EXPECT_EQ(r.origin, Vec3(0.0f, 1e-3f, 0.0f));
  const Vec3 end = r.origin + r.tfar * r.dir;
  EXPECT_GT(end.y, r.origin.y);
  EXPECT_LT(end.y, 10.0f - 2e-3f);
}

// The three cases of issue 14: far or huge geometry outside the room
// changed its image (0.225 -> 0.193 for the far triangle, black walls, a
// black photon image). Same seed, so only what the extra triangle changes
// differs; the far and below-floor triangles leave the scene's frame alone,
// hence bit-identical images; the 1e15 one rescales it (rounding only).
TEST(RayOffset, FarOrHugeGeometryLeavesThePathTracedImage) {
  const double base = pathTracedMean(roomWith(Extra::None));
  std::printf("path traced mean: room %.5f\n", base);
  ASSERT_GT(base, 0.05);
  for (Extra e : {Extra::Far, Extra::BelowFloor, Extra::Huge}) {
    const double mean = pathTracedMean(roomWith(e));
    std::printf("path traced mean: with %s %.5f\n", nameOf(e), mean);
    EXPECT_NEAR(mean, base, (e == Extra::Huge ? 0.02 : 1e-6) * base) << nameOf(e);
  }
}

TEST(RayOffset, FarOrHugeGeometryLeavesThePhotonImage) {
  const PhotonImage base = photonImage(roomWith(Extra::None));
  std::printf("photon image mean: room %.5f (%llu photons stored)\n", base.mean,
              static_cast<unsigned long long>(base.stored));
  ASSERT_GT(base.mean, 0.05);
  for (Extra e : {Extra::Far, Extra::BelowFloor, Extra::Huge}) {
    const PhotonImage p = photonImage(roomWith(e));
    std::printf("photon image mean: with %s %.5f (%llu photons stored)\n", nameOf(e), p.mean,
                static_cast<unsigned long long>(p.stored));
    // Not bit-identical even where the frame stays: the radiance lookup's
    // texel size follows the mean photon density over all diffuse area, the
    // extra triangle's included (photon_integrator.cpp), which moves the
    // mean by up to 0.8% here.
    EXPECT_NEAR(p.mean, base.mean, (e == Extra::Huge ? 0.03 : 0.01) * base.mean) << nameOf(e);
    EXPECT_NEAR(double(p.stored), double(base.stored),
                (e == Extra::Huge ? 0.02 : 0.0) * base.stored)
        << nameOf(e);
  }
}

}  // namespace
}  // namespace gspm
