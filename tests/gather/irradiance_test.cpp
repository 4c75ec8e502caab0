// Irradiance from the Cornell light alone (emission-only radiance) against
// Lambert's formula, for both gathers, and the comparison library behind
// `gspm compare`.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/light_sampler.hpp"
#include "engine/scene_builder.hpp"
#include "gather/gather.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/hit_radiance.hpp"
#include "gather/lambert.hpp"
#include "gather/sample_set_factory.hpp"
#include "tests/gather/test_scenes.hpp"

namespace gspm {
namespace {

struct Stats {
  double sumRef = 0, sumErr = 0, sumSqRel = 0;
  int counted = 0;
};

TEST(Irradiance, EmissionOnlyMatchesLambertForBothGathers) {
  enableFlushToZero();
  // The box without its blocks: every interior point sees all of the light.
  const Scene scene = test::emptyCornellBox();
  const EmbreeScene embree(scene, 1);
  const EmissionOnlyRadiance emission(scene);
  const float eps = scene.surfaceOffsetBound();
  const test::CornellLight cornellLight = test::cornellLight(scene);
  const auto& light = cornellLight.corner;
  const float le = cornellLight.radiance.r;
  // The dome's quadrature error for this light: it covers ~2 samples at 145
  // and ~30 at 2113, so per point the relative error is of the order of
  // 1/sqrt(samples covered) (measured RMS: 0.67 and 0.093), while over many
  // random points and rotations the mean error (bias) is small (measured
  // -4% and -0.2%). Bounds: 1.5x the measured values.
  struct Bound {
    const char* spec;
    double rms, bias;
  };
  double rmsBySpec[2] = {0, 0};
  int specIndex = 0;
  for (const Bound& bound :
       {Bound{"geodesic:145", 1.0, 0.06}, Bound{"geodesic:2113", 0.14, 0.005}}) {
    const auto set = sampleSetFromSpec(bound.spec);
    Stats stats[2];
    int pointsCompared = 0, gathersDisagree = 0;
    const char* methods[2] = {"projection", "rays"};
    const auto points = randomSurfacePoints(scene, 1500, 11);
    for (const GatherPoint& p : points) {
      const GatherFrame f = GatherFrame::at(p.x, p.n, eps, p.phi);
      glm::dvec3 q[4];
      for (int k = 0; k < 4; ++k) q[k] = glm::dvec3(light[size_t(k)]) - glm::dvec3(f.origin);
      const double reference = double(le) * cosineWeightedSolidAngle(q, glm::dvec3(p.n));
      double e[2];
      for (int m = 0; m < 2; ++m) {
        const auto g = makeGather(methods[m], embree, set);
        GatherContext ctx;
        g->gather(f, ctx);
        Rng rng(0, RngDomain::Test, 0);
        const Color c = emission.irradiance(f, *set, ctx, rng);
        ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b));
        e[m] = double(c.r);
        if (reference >
            0.01 * double(le)) {  // a light of at least ~1/4 of its size seen from the floor centre
          stats[m].sumRef += reference;
          stats[m].sumErr += e[m] - reference;
          stats[m].sumSqRel += (e[m] - reference) * (e[m] - reference) / (reference * reference);
          ++stats[m].counted;
        } else if (reference == 0.0) {
          EXPECT_EQ(e[m], 0.0) << methods[m] << " sees light that cannot be seen";
        }
      }
      ++pointsCompared;
      gathersDisagree += std::abs(e[0] - e[1]) > 1e-3 * std::max(e[0], e[1]);
    }
    for (int m = 0; m < 2; ++m) {
      ASSERT_GT(stats[m].counted, 300);
      const double rms = std::sqrt(stats[m].sumSqRel / stats[m].counted);
      const double bias = stats[m].sumErr / stats[m].sumRef;
      EXPECT_LT(rms, bound.rms) << methods[m] << " " << bound.spec;
      EXPECT_LT(std::abs(bias), bound.bias) << methods[m] << " " << bound.spec;
      std::printf("%s %s: rms relative error %.4f, bias %.5f over %d points\n", methods[m],
                  bound.spec, rms, bias, stats[m].counted);
      rmsBySpec[specIndex] = rms;
    }
    ++specIndex;
    EXPECT_LE(gathersDisagree, pointsCompared / 100) << bound.spec;
  }
  // Converges like 1/sqrt(N): sqrt(2113 / 145) = 3.8.
  EXPECT_LT(rmsBySpec[1], rmsBySpec[0] / 3.0);
}

TEST(Irradiance, ComparisonReportsAgreementAndNoNaN) {
  const Scene scene = test::cornellBox();
  const EmbreeScene embree(scene, 1);
  const LightSampler lights(scene);
  const DirectLightRadiance direct(embree, lights);
  GatherComparisonOptions options;
  options.radiance = &direct;
  const auto points = randomSurfacePoints(scene, 150, 12);
  const GatherComparison c =
      compareGathers(embree, sampleSetFromSpec("geodesic:365"), points, options);
  EXPECT_EQ(c.points, 150u);
  EXPECT_GE(c.agreement, 0.9999);
  EXPECT_LE(c.emission.p99, 1e-3);
  ASSERT_TRUE(c.radiance.has_value());
  EXPECT_LE(c.radiance->p99, 1e-3);
  EXPECT_EQ(c.nonFinite, 0u);
  EXPECT_GT(c.usProjection, 0.0);
  EXPECT_GT(c.usRays, 0.0);
  const nlohmann::json j = toJson(c);
  for (const char* key : {"scene", "samples", "points", "agreement", "irradiance_rel_diff",
                          "us_per_point", "speedup"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"mean", "max", "p99"})
    EXPECT_TRUE(j["irradiance_rel_diff"].contains(key)) << key;
  EXPECT_TRUE(j["us_per_point"].contains("projection"));
  EXPECT_TRUE(j["us_per_point"].contains("rays"));
}

TEST(Irradiance, UniformSkyIsPiTimesRadiance) {
  // Inside a closed box whose every face emits 1 toward the inside, E = pi
  // exactly at every point, for either gather and both weight kinds.
  SceneBuilder b(test::emptyCornellBox());
  b.quad(Vec3(552.8f, 0, 0), Vec3(556, 548.8f, 0), Vec3(0, 548.8f, 0), Vec3(0, 0, 0), 0);
  for (Material& m : b.scene().materials) {
    m.kind = &materialKind("emissive");
    m.radiance = Color(1.0f);
  }
  const Scene s = b.finish();
  const EmbreeScene embree(s, 1);
  // Two-sided: emission from the front only, so count every hit instead.
  struct AllOnes final : HitRadiance {
    Color radiance(uint32_t, const Vec3&, const Vec3&, Rng&) const override { return Color(1.0f); }
  } ones;
  for (const char* spec : {"geodesic:145", "geodesic:2113,weights=plain"})
    for (const char* method : {"projection", "rays"}) {
      const auto set = sampleSetFromSpec(spec);
      const auto g = makeGather(method, embree, set);
      GatherContext ctx;
      for (const GatherPoint& p : randomSurfacePoints(s, 50, 13)) {
        const GatherFrame f = GatherFrame::at(p.x, p.n, s.surfaceOffsetBound(), p.phi);
        g->gather(f, ctx);
        Rng rng(0, RngDomain::Test, 0);
        EXPECT_NEAR(ones.irradiance(f, *set, ctx, rng).r, kPi, 2e-5f) << method << " " << spec;
      }
    }
}

}  // namespace
}  // namespace gspm
