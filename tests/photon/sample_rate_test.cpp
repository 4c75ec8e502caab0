// Camera-path sampling in the photon integrator: the gather rate decoupled
// from the pixel rate keeps the gather's mean, MIS direct light keeps light
// sampling's mean (and an analytic one), and every sampler gives the same
// image for any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/direct_light.hpp"
#include "engine/renderer.hpp"
#include "engine/sampler.hpp"
#include "photon/photon_integrator.hpp"
#include "tests/support/test_scenes.hpp"

namespace gspm {
namespace {

using test::setUp;

constexpr double kPiD = 3.14159265358979323846;

RenderSettings gatherProjection(int64_t photons) {
  RenderSettings rs;
  rs.integrator = IntegratorKind::Photon;
  rs.parts.get<GatherSettings>().method = GatherMethod::Projection;
  rs.parts.get<GatherSettings>().samples = "geodesic:145";
  rs.parts.get<PhotonRenderSettings>().photons = photons;
  rs.parts.get<PhotonRenderSettings>().causticPhotons = photons / 2;
  return rs;
}

SurfaceHit floorPoint(const Scene& scene, const EmbreeScene& embree, Vec3 p) {
  const Ray down{p + Vec3(0.0f, 0.05f, 0.0f), Vec3(0.0f, -1.0f, 0.0f), 0.0f, 1.0f};
  const RayHit hit = embree.intersect(down);
  EXPECT_TRUE(hit.hit());
  return makeSurfaceHit(scene, down, hit);
}

struct MeanAndError {
  double mean = 0.0, stdError = 0.0;
};

MeanAndError meanOf(const std::vector<double>& v) {
  MeanAndError m;
  for (double x : v) m.mean += x;
  m.mean /= double(v.size());
  double var = 0.0;
  for (double x : v) var += (x - m.mean) * (x - m.mean);
  m.stdError = std::sqrt(var / double(v.size() - 1) / double(v.size()));
  return m;
}

// A "pixel" here is spp samples at one floor point: the gather term of
// G = 4 of 16 samples, weighted 16 / 4, against every sample gathering. The
// means over 300 pixels (independent random numbers) agree within 4 standard
// errors of their difference.
TEST(SampleRate, GatheringAtGOfTheSamplesKeepsTheMean) {
  auto t = setUp(test::cornellRoom(false));
  PhotonIntegrator integrator(t->scene, *t->embree, *t->lights, gatherProjection(20000), true);
  RenderStats stats;
  integrator.prepare(stats);
  enableFlushToZero();
  const int spp = 16, pixels = 300;
  for (const Vec3 p : {Vec3(0.5f, 0.0f, 0.5f), Vec3(0.1f, 0.0f, 0.9f)}) {
    const SurfaceHit s = floorPoint(t->scene, *t->embree, p);
    for (const std::string_view kindName : EnumNames<SamplerKind>::names) {
      const std::string name(kindName);
      std::vector<double> full, partial;
      for (int g : {spp, 4}) {
        auto sampler = makeSampler(*enumFromName<SamplerKind>(name), spp, g == spp ? 1 : 2, pixels);
        for (int px = 0; px < pixels; ++px) {
          double sum = 0.0;
          for (int i = 0; i < spp; ++i) {
            sampler->startPixelSample(px, 0, i);
            sampler->setGatherWeight(i < g ? float(spp) / float(g) : 0.0f);
            sampler->getPixel2D();
            integrator.direct(s, *sampler);  // the dimensions before the gather's
            sum += double(integrator.indirect(s, *sampler).g);
          }
          (g == spp ? full : partial).push_back(sum / spp);
        }
      }
      const MeanAndError a = meanOf(full), b = meanOf(partial);
      const double sigma = std::hypot(a.stdError, b.stdError);
      std::printf("%s at (%.1f, %.1f): every sample %.5f +- %.5f, G = 4: %.5f +- %.5f\n",
                  name.c_str(), double(p.x), double(p.z), a.mean, a.stdError, b.mean, b.stdError);
      EXPECT_GT(a.mean, 0.0);
      EXPECT_LT(std::abs(a.mean - b.mean), 4.0 * sigma + 1e-6) << name;
    }
  }
}

// Irradiance at height h below the centre of a square emitter of half-size a
// and radiance L: four corner rectangles of the classic form factor.
double squareLightIrradiance(double L, double a, double h) {
  const double x = a / h, y = a / h;
  const double f = (x / std::sqrt(1 + x * x) * std::atan(y / std::sqrt(1 + x * x)) +
                    y / std::sqrt(1 + y * y) * std::atan(x / std::sqrt(1 + y * y))) /
                   (2.0 * kPiD);
  return 4.0 * kPiD * L * f;
}

TEST(SampleRate, MisDirectLightHasLightSamplingsMean) {
  auto t = setUp(test::cornellRoom(false));
  enableFlushToZero();
  const int n = 40000;
  // The floor's centre sees the whole light: the analytic value too. The
  // other two are near the short box (partly shadowed) and in a corner.
  for (const Vec3 p : {Vec3(0.5f, 0.0f, 0.5f), Vec3(0.42f, 0.0f, 0.47f), Vec3(0.9f, 0.0f, 0.1f)}) {
    const SurfaceHit s = floorPoint(t->scene, *t->embree, p);
    std::vector<double> light, mis;
    Rng rng(9, RngDomain::Test, 0);
    for (int i = 0; i < n; ++i) {
      const float u0 = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform();
      const float b1 = rng.uniform(), b2 = rng.uniform();
      light.push_back(double(directLight(*t->embree, *t->lights, s, u0, u1, u2).g));
      mis.push_back(double((directLightMisLight(*t->embree, *t->lights, s, u0, u1, u2) +
                            directLightMisBsdf(*t->embree, *t->lights, s, b1, b2))
                               .g));
    }
    const MeanAndError a = meanOf(light), b = meanOf(mis);
    std::printf("direct at (%.2f, %.2f): light %.5f +- %.5f, MIS %.5f +- %.5f\n", double(p.x),
                double(p.z), a.mean, a.stdError, b.mean, b.stdError);
    EXPECT_LT(std::abs(a.mean - b.mean), 4.0 * std::hypot(a.stdError, b.stdError) + 1e-6);
    if (p.x == 0.5f) {
      const double expected = 0.75 / kPiD * squareLightIrradiance(12.0, 0.12, 0.999);
      EXPECT_NEAR(b.mean, expected, 4.0 * b.stdError + 1e-3 * expected);
      EXPECT_NEAR(a.mean, expected, 4.0 * a.stdError + 1e-3 * expected);
    }
  }
}

Image renderRoom(SamplerKind sampler, int threads, int gathers) {
  auto t = setUp(test::cornellRoomFromFront(0.5, 16));
  PhotonIntegrator integrator(t->scene, *t->embree, *t->lights, gatherProjection(5000), true);
  RenderStats stats;
  runWithThreads(threads, [&] { integrator.prepare(stats); });
  RenderOptions opt;
  opt.spp = 8;
  opt.seed = 3;
  opt.threads = threads;
  opt.quiet = true;
  opt.sampler = sampler;
  opt.gathersPerPixel = gathers;
  opt.tileSize = 4;
  return renderImage(Camera(t->scene, 16, 16), integrator, opt).image;
}

TEST(SampleRate, SameImageForOneAndTwoThreadsWithEverySampler) {
  for (const std::string_view name : EnumNames<SamplerKind>::names) {
    const SamplerKind kind = *enumFromName<SamplerKind>(name);
    for (int g : {0, 2}) {
      const Image one = renderRoom(kind, 1, g), two = renderRoom(kind, 2, g);
      ASSERT_EQ(one.pixels.size(), two.pixels.size());
      for (size_t i = 0; i < one.pixels.size(); ++i)
        ASSERT_EQ(one.pixels[i], two.pixels[i]) << name << " G " << g << " pixel " << i;
    }
  }
}

}  // namespace
}  // namespace gspm
