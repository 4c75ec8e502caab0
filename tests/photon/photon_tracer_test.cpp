// Photon tracing: power conservation in a closed box, path tags, determinism.
#include "photon/photon_tracer.hpp"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "tests/support/test_scenes.hpp"

namespace gspm {
namespace {

using test::setUp;

// Closed box: every photon's first hit is stored with the power it left the
// light with, so the first-bounce photons carry exactly the lights' power;
// the second bounce carries albedo times that, up to Russian roulette noise.
TEST(PhotonTracer, ClosedBoxConservesPowerPerBounce) {
  const Color albedo(0.7f, 0.5f, 0.3f);
  auto t = setUp(test::closedBoxWithLight(albedo, Color(10.0f, 8.0f, 6.0f)));
  PhotonSettings settings;
  const uint64_t n = 200000;
  const PhotonTraceResult r =
      tracePhotons(t->scene, *t->embree, *t->lights, PhotonPass::Global, n, settings);
  EXPECT_EQ(r.emitted, n);
  glm::dvec3 first(0.0), second(0.0);
  uint64_t firstCount = 0;
  for (const Photon& p : r.photons) {
    if (p.bounce() == 1) {
      first += glm::dvec3(p.power);
      ++firstCount;
      EXPECT_EQ(p.path(), PhotonPath::Direct);
    } else {
      EXPECT_EQ(p.path(), PhotonPath::Indirect);
      if (p.bounce() == 2) second += glm::dvec3(p.power);
    }
  }
  EXPECT_EQ(firstCount, n);  // closed: nothing escapes
  const glm::dvec3 emitted(t->lights->totalPower());
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(first[c] / emitted[c], 1.0, 1e-4) << "channel " << c;
  // Second bounce: survivors ~ Binomial(n, pmax) each carrying power * albedo / pmax.
  const double pmax = 0.7;
  const double relSigma = std::sqrt((1.0 - pmax) / (pmax * double(n)));
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(second[c] / (double(albedo[c]) * first[c]), 1.0, 5.0 * relSigma) << "channel " << c;
}

// Issue 14: with every surface of albedo 1 and max_depth 2^31-1, roulette
// never ended a photon: each stored one photon a bounce until memory ran out.
// Past 16 bounces survival is capped at 0.95, and the power stays unbiased.
TEST(PhotonTracer, AlbedoOneBoxEndsEveryPathWithoutBias) {
  auto t = setUp(test::closedBoxWithLight(Color(1.0f), Color(1.0f)));
  PhotonSettings settings;
  settings.maxDepth = std::numeric_limits<int32_t>::max();
  const uint64_t n = 20000;
  const PhotonTraceResult r =
      tracePhotons(t->scene, *t->embree, *t->lights, PhotonPass::Global, n, settings);
  // 16 free bounces, then 1 / (1 - 0.95) = 20 more on average.
  EXPECT_LT(r.photons.size(), 40 * n);
  EXPECT_GT(r.photons.size(), 30 * n);
  double first = 0.0, late = 0.0;
  for (const Photon& p : r.photons) {
    if (p.bounce() == 1) first += double(p.power.g);
    if (p.bounce() == 31) late += double(p.power.g);
  }
  // Bounce 31 is 14 roulette steps past the free ones: survivors ~ Binomial(n,
  // 0.95^14 = 0.49), each carrying power / 0.49, so its mean power is the first's.
  const double p = std::pow(0.95, 14);
  EXPECT_NEAR(late / first, 1.0, 5.0 * std::sqrt((1.0 - p) / (p * double(n))));
}

TEST(PhotonTracer, SameMapForAnyThreadCount) {
  auto t = setUp(test::cornellRoom(true));
  PhotonSettings settings;
  settings.batchSize = 1000;
  auto run = [&](int threads) {
    tbb::task_arena arena(threads);
    PhotonTraceResult r;
    arena.execute([&] {
      r = tracePhotons(t->scene, *t->embree, *t->lights, PhotonPass::Global, 30000, settings);
    });
    return r;
  };
  const PhotonTraceResult one = run(1), two = run(2), four = run(4);
  ASSERT_GT(one.photons.size(), 30000u);
  ASSERT_EQ(one.photons.size(), two.photons.size());
  ASSERT_EQ(one.photons.size(), four.photons.size());
  EXPECT_EQ(
      0, std::memcmp(one.photons.data(), two.photons.data(), one.photons.size() * sizeof(Photon)));
  EXPECT_EQ(
      0, std::memcmp(one.photons.data(), four.photons.data(), one.photons.size() * sizeof(Photon)));
  EXPECT_EQ(one.raysCast, two.raysCast);
}

TEST(PhotonTracer, CausticPassKeepsOnlySpecularToDiffusePaths) {
  auto t = setUp(test::cornellRoom(true));
  PhotonSettings settings;
  const PhotonTraceResult caustic =
      tracePhotons(t->scene, *t->embree, *t->lights, PhotonPass::Caustic, 50000, settings);
  ASSERT_GT(caustic.photons.size(), 100u);
  for (const Photon& p : caustic.photons) {
    EXPECT_EQ(p.path(), PhotonPath::Caustic);
    EXPECT_EQ(p.bounce(), 1u);
  }
  // The global pass holds caustic paths too, in about the same total power.
  const PhotonTraceResult global =
      tracePhotons(t->scene, *t->embree, *t->lights, PhotonPass::Global, 50000, settings);
  double causticInGlobal = 0.0, causticMap = 0.0;
  for (const Photon& p : global.photons)
    if (p.path() == PhotonPath::Caustic) causticInGlobal += double(luminance(p.power));
  for (const Photon& p : caustic.photons) causticMap += double(luminance(p.power));
  EXPECT_NEAR(causticInGlobal / causticMap, 1.0, 0.1);
}

TEST(PhotonTracer, NoSpecularMeansNoCausticPaths) {
  auto t = setUp(test::cornellRoom(false));
  PhotonSettings settings;
  const PhotonTraceResult r =
      tracePhotons(t->scene, *t->embree, *t->lights, PhotonPass::Global, 20000, settings);
  for (const Photon& p : r.photons) EXPECT_NE(p.path(), PhotonPath::Caustic);
  const PhotonTraceResult c =
      tracePhotons(t->scene, *t->embree, *t->lights, PhotonPass::Caustic, 20000, settings);
  EXPECT_TRUE(c.photons.empty());
}

TEST(PhotonTracer, NoLightsNoPhotons) {
  auto t = setUp(test::closedBox("diffuse", Color(0.5f)));
  const PhotonTraceResult r =
      tracePhotons(t->scene, *t->embree, *t->lights, PhotonPass::Global, 1000, PhotonSettings{});
  EXPECT_TRUE(r.photons.empty());
}

}  // namespace
}  // namespace gspm
