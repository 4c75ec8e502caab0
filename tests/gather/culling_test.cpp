// The projection gather's hierarchy walk (DESIGN.md 7.1) only removes work:
// culled and unculled walks (the same order, every polygon projected) give
// the same hits and heights, sample by sample, on the scale scenes of `gspm
// bench gather` and on the small cases that stress it; and both agree with
// the ray gather.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "engine/embree_scene.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/gradient_space_gather.hpp"
#include "gather/ray_gather.hpp"
#include "gather/sample_set_factory.hpp"
#include "tests/gather/hit_tally.hpp"
#include "tests/support/test_scenes.hpp"
#include "verify/scale_scenes.hpp"

namespace gspm {
namespace {

using Walk = GradientSpaceGather<float>::Walk;

struct CullingResult {
  uint64_t samples = 0, differing = 0, heightsDiffering = 0;
  test::Tally rays;              // culled against the ray gather
  double projectedCulled = 0.0;  // polygons projected per point
  double projectedUnculled = 0.0;
};

CullingResult runCulling(const Scene& scene, const std::string& spec,
                         const std::vector<GatherFrame>& frames) {
  const auto set = sampleSetFromSpec(spec);
  const GradientSpaceGather<float> culled(scene, set, Walk::Culled),
      unculled(scene, set, Walk::Unculled);
  const EmbreeScene embree(scene, 1);
  const RayGather rays(embree, set);
  GatherContext a, b, r;
  CullingResult out;
  for (const GatherFrame& f : frames) {
    culled.gather(f, a);
    unculled.gather(f, b);
    rays.gather(f, r);
    out.projectedCulled += double(a.work.polygonsProjected);
    out.projectedUnculled += double(b.work.polygonsProjected);
    for (size_t i = 0; i < set->size(); ++i) {
      ++out.samples;
      out.differing += a.hits.triangle[i] != b.hits.triangle[i];
      out.heightsDiffering +=
          a.hits.triangle[i] == b.hits.triangle[i] && !(a.hits.height[i] == b.hits.height[i]);
    }
    test::compare(a.hits, r.hits, 1e-3, out.rays);
  }
  out.projectedCulled /= double(frames.size());
  out.projectedUnculled /= double(frames.size());
  return out;
}

std::vector<GatherFrame> framesAt(const Scene& scene, const std::vector<GatherPoint>& points) {
  std::vector<GatherFrame> frames;
  for (const GatherPoint& p : points)
    frames.push_back(GatherFrame::at(p.x, p.n, scene.surfaceOffsetBound(), p.phi));
  return frames;
}

// Random points over every surface, plus points on the sphere (centre
// (278, 120, 150), radius 100): at its silhouette from above (the equator,
// normals along it), at its bottom, on the floor under it and beside it, and
// inside it.
std::vector<GatherFrame> sphereSceneFrames(const ScaleScene& s, size_t random) {
  std::vector<GatherPoint> points = randomSurfacePoints(s.scene, random, 11);
  const Vec3 c(278.0f, 120.0f, 150.0f);
  for (int k = 0; k < 24; ++k) {
    const float a = 2.0f * kPi * (float(k) + 0.5f) / 24.0f;
    const Vec3 radial(std::cos(a), 0.0f, std::sin(a));
    // On the sphere's equator, gathering outward (its silhouette seen from above).
    points.push_back({c + 100.0f * radial, radial, 0.3f * float(k)});
    // On the floor: under the sphere, and just beyond its shadow's edge.
    points.push_back({Vec3(c.x, 0.0f, c.z) + 60.0f * radial, Vec3(0, 1, 0), 0.7f * float(k)});
    points.push_back({Vec3(c.x, 0.0f, c.z) + 104.0f * radial, Vec3(0, 1, 0), 0.2f * float(k)});
    // Near the sphere's bottom, gathering down towards the floor.
    const Vec3 low = glm::normalize(radial - Vec3(0.0f, 3.0f, 0.0f));
    points.push_back({c + 100.0f * low, low, 0.5f * float(k)});
    // Inside the sphere (as on the box's blocks that it cuts): the horizon
    // plane cuts the sphere along a great circle, where the nodes straddle
    // it and are bounded by the window rather than opened.
    const Vec3 along = glm::normalize(Vec3(-radial.z, 0.4f * std::sin(3.0f * a), radial.x));
    points.push_back({c + 60.0f * radial, along, 0.9f * float(k)});
  }
  // The points on the generated sphere lie on its tessellation's chords
  // only approximately; lift them a hair off the surface along the normal.
  for (GatherPoint& p : points)
    if (glm::length(p.x - c) > 99.0f && glm::length(p.x - c) < 101.0f) p.x += 0.05f * p.n;
  return framesAt(s.scene, points);
}

class ScaleSceneCulling : public ::testing::TestWithParam<const char*> {};

TEST_P(ScaleSceneCulling, ChangesNoHit) {
  const ScaleScene s = makeScaleScene(scaleSceneSpec(GetParam()),
                                      std::string(GSPM_SOURCE_DIR) + "/scenes/cornell-box.json");
  const auto frames = sphereSceneFrames(s, 150);
  for (const char* spec : {"geodesic:145", "geodesic:2113", "geodesic:145,order=bins"}) {
    const CullingResult r = runCulling(s.scene, spec, frames);
    EXPECT_EQ(r.differing, 0u) << GetParam() << " " << spec << ": of " << r.samples;
    EXPECT_EQ(r.heightsDiffering, 0u) << GetParam() << " " << spec;
    // (Most of these points are chosen where ties on shared edges are
    // common: silhouettes, contacts. gspm compare's random points give
    // >= 0.9999 on these scenes, docs/gather.md.)
    EXPECT_GE(r.rays.fraction(), 0.9995) << GetParam() << " " << spec;
    EXPECT_EQ(r.rays.badHeights, 0u) << GetParam() << " " << spec;
    EXPECT_EQ(r.rays.nonFinite, 0u) << GetParam() << " " << spec;
    // And culling removes work: well under the scene's polygons are projected.
    EXPECT_LT(r.projectedCulled, 0.5 * r.projectedUnculled) << GetParam() << " " << spec;
  }
}

INSTANTIATE_TEST_SUITE_P(Spheres, ScaleSceneCulling,
                         ::testing::Values("sphere-1k", "sphere-10k", "sphere-100k", "occlusion"));

// A finely tessellated wall standing on a floor: at points on the floor
// next to it, and on it at its base, the wall's nodes straddle the horizon
// (their boxes reach from below it to above it). They must be opened, never
// culled: the wall covers about half the hemisphere there.
TEST(Culling, NodesStraddlingTheHorizonAreOpened) {
  SceneBuilder b(test::sceneWithOneMaterial("room"));
  b.quad(Vec3(-10, 0, -10), Vec3(-10, 0, 10), Vec3(10, 0, 10), Vec3(10, 0, -10), 0, 0);
  const int n = 24;  // the wall x = 0, y in [0, 5], z in [-5, 5], 2 n^2 triangles
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const float y0 = 5.0f * float(i) / n, y1 = 5.0f * float(i + 1) / n;
      const float z0 = -5.0f + 10.0f * float(j) / n, z1 = -5.0f + 10.0f * float(j + 1) / n;
      b.triangle(glm::dvec3(0, y0, z0), glm::dvec3(0, y1, z0), glm::dvec3(0, y1, z1), 0u, 0u);
      b.triangle(glm::dvec3(0, y0, z0), glm::dvec3(0, y1, z1), glm::dvec3(0, y0, z1), 0u, 0u);
    }
  const Scene scene = b.finish();
  std::vector<GatherPoint> points;
  for (int k = 0; k < 16; ++k) {
    const float z = -4.0f + 8.0f * float(k) / 15.0f;
    points.push_back({Vec3(1e-3f * float(k + 1), 0.0f, z), Vec3(0, 1, 0), 0.37f * float(k)});
    points.push_back({Vec3(0.0f, 1e-3f * float(k + 1), z), Vec3(1, 0, 0), 0.61f * float(k)});
    points.push_back({Vec3(0.5f, 0.0f, z), Vec3(0, 1, 0), 0.11f * float(k)});
  }
  const auto frames = framesAt(scene, points);
  for (const char* spec : {"geodesic:145", "geodesic:2113"}) {
    const CullingResult r = runCulling(scene, spec, frames);
    EXPECT_EQ(r.differing, 0u) << spec;
    EXPECT_EQ(r.heightsDiffering, 0u) << spec;
    EXPECT_GE(r.rays.fraction(), 0.9995) << spec;  // (edge ties along the wall's grid)
  }
  // At a floor point touching the wall, about half the samples see it.
  const auto set = sampleSetFromSpec("geodesic:2113");
  const GradientSpaceGather<float> culled(scene, set, Walk::Culled);
  GatherContext ctx;
  culled.gather(frames[0], ctx);
  size_t wall = 0;
  for (uint32_t t : ctx.hits.triangle) wall += t != kNoTriangle && t >= 2;
  EXPECT_GT(double(wall) / double(set->size()), 0.3);
  EXPECT_GT(ctx.work.nodesVisited, 0u);
}

// Hierarchies of the smallest and oddest scenes: one triangle; coplanar
// triangles overlapping one another; a triangle through the gather origin.
TEST(Culling, SmallAndDegenerateHierarchies) {
  const auto set = sampleSetFromSpec("geodesic:365");
  auto check = [&](const Scene& scene, const std::vector<GatherFrame>& frames, bool againstRays,
                   const char* what) {
    const CullingResult r = runCulling(scene, "geodesic:365", frames);
    EXPECT_EQ(r.differing, 0u) << what;
    EXPECT_EQ(r.heightsDiffering, 0u) << what;
    if (againstRays) {
      EXPECT_GE(r.rays.fraction(), 0.9999) << what;
    }
    EXPECT_EQ(r.rays.nonFinite, 0u) << what;
  };
  std::vector<GatherFrame> above;
  for (int k = 0; k < 8; ++k)
    above.push_back(GatherFrame::at(Vec3(0.1f * float(k), -2.0f, 0.05f * float(k)), Vec3(0, 1, 0),
                                    1e-4f, 0.9f * float(k)));
  {
    Scene s = test::sceneWithOneMaterial("test");
    s.addTriangle(glm::dvec3(-1, 0, -1), glm::dvec3(1, 0, -1), glm::dvec3(0, 0, 1), 0u, 0u);
    s.finalize();
    const GradientSpaceGather<float> g(s, set, Walk::Culled);
    EXPECT_EQ(g.hierarchy().nodes().size(), 1u);
    check(s, above, true, "one triangle");
  }
  {
    Scene s = test::sceneWithOneMaterial("test");
    for (int k = 0; k < 40; ++k) {  // 40 coplanar triangles overlapping at the centre
      const double a = 0.157 * k;
      s.addTriangle(glm::dvec3(std::cos(a), 0, std::sin(a)),
                    glm::dvec3(std::cos(a + 2.1), 0, std::sin(a + 2.1)),
                    glm::dvec3(std::cos(a + 4.2), 0, std::sin(a + 4.2)), 0u, 0u);
    }
    s.finalize();
    // (The ray gather breaks ties between coplanar faces its own way.)
    check(s, above, false, "coplanar overlapping triangles");
  }
  {
    SceneBuilder b(test::sceneWithOneMaterial("test"));
    b.quad(Vec3(-3, -3, 3), Vec3(3, -3, 3), Vec3(3, 3, 3), Vec3(-3, 3, 3), 0, 0);
    // A triangle through the origin of every frame below.
    b.triangle(glm::dvec3(-1, -1, 0), glm::dvec3(1, -1, 0), glm::dvec3(0, 1, 0), 0u, 0u);
    const Scene s = b.finish();
    std::vector<GatherFrame> through;
    for (int k = 0; k < 8; ++k)
      through.push_back(GatherFrame::at(Vec3(0.0f, 0.1f * float(k) - 0.3f, 0.0f),
                                        glm::normalize(Vec3(0.3f, 0.2f, 1.0f)), 0.0f,
                                        0.7f * float(k)));
    check(s, through, false, "a triangle through o");
  }
}

}  // namespace
}  // namespace gspm
