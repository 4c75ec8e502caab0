// The final gather's photon radiance (PhotonMapRadiance::irradiance: runs of
// samples on one chart, eight at a time) against the plain per-sample sum of
// the same lookups, and the atlas's shared charts for split quads.
#include "photon/photon_gather_radiance.hpp"

#include <gtest/gtest.h>

#include "engine/scene_loader.hpp"
#include "engine/stats.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/sample_set_factory.hpp"
#include "photon/photon_integrator.hpp"
#include "test_scenes.hpp"

namespace gspm {
namespace {

struct Prepared {
  std::unique_ptr<testing::TracedScene> t;
  std::unique_ptr<PhotonIntegrator> integrator;
};

Prepared cornell() {
  Prepared p;
  p.t = testing::setUp(loadScene(std::string(GSPM_SOURCE_DIR) + "/scenes/cornell-box.json"));
  RenderSettings rs = p.t->scene.settings;
  rs.photons = 40000;
  p.integrator =
      std::make_unique<PhotonIntegrator>(p.t->scene, *p.t->embree, *p.t->lights, rs, true);
  RenderStats stats;
  p.integrator->prepare(stats);
  return p;
}

TEST(PhotonMapRadiance, BatchSumMatchesPerSampleLookups) {
  const Prepared p = cornell();
  const RadianceLookup& lookup = p.integrator->radianceLookup();
  ASSERT_FALSE(lookup.empty());
  const PhotonMapRadiance radiance(lookup);
  for (const char* spec : {"geodesic:145", "geodesic:2113", "poisson:685"}) {
    const auto set = sampleSetFromSpec(spec);
    for (const char* method : {"projection", "rays"}) {
      const auto gather = makeGather(method, *p.t->embree, set);
      GatherContext ctx;
      Rng rng(0, RngDomain::Test, 0);
      for (const GatherPoint& gp : randomSurfacePoints(p.t->scene, 60, 3)) {
        const GatherFrame f = GatherFrame::at(gp.x, gp.n, p.t->scene.surfaceEpsilon(), gp.phi);
        gather->gather(f, ctx);
        // The reference: one view and one nearest-texel read per hit sample, in double.
        glm::dvec3 expected(0.0);
        for (size_t i = 0; i < set->size(); ++i) {
          const uint32_t tri = ctx.hits.triangle[i];
          if (tri == kNoTriangle) continue;
          const auto view = lookup.viewFrom(tri, f.origin, f.frame);
          if (view.res == 0) continue;
          expected += double(set->weights()[i]) *
                      glm::dvec3(RadianceLookup::outgoing(
                          view, set->positions()[i].x, set->positions()[i].y, ctx.hits.height[i]));
        }
        const Color got = radiance.irradiance(f, *set, ctx.hits, rng);
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(double(got[c]), expected[c], 2e-3 * expected[c] + 1e-7)
              << spec << " " << method << " channel " << c;
      }
    }
  }
}

// The loader splits every quad and box face into two triangles; the atlas
// gives both halves one chart, so a run of samples crosses the diagonal.
TEST(RadianceLookup, SplitQuadsShareOneChart) {
  const Prepared p = cornell();
  const Scene& s = p.t->scene;
  const RadianceLookup& lookup = p.integrator->radianceLookup();
  size_t paired = 0;
  Rng rng(1, RngDomain::Test, 0);
  for (uint32_t t = 0; t < s.triangleCount(); ++t) {
    const uint32_t q = lookup.partner(t);
    EXPECT_EQ(lookup.partner(q), t);
    if (q == t) continue;
    ++paired;
    // The same value whichever half is asked, at points of either half.
    for (int k = 0; k < 20; ++k) {
      const float a = std::sqrt(rng.uniform()), b = rng.uniform();
      const Vec3 x = s.pointOn(t, a * (1.0f - b), a * b);
      EXPECT_EQ(lookup.outgoing(t, x, s.faceNormal[t]), lookup.outgoing(q, x, s.faceNormal[t]));
    }
  }
  // 14 of the Cornell box's 19 quads are parallelograms; the floor, the back
  // and left walls and the blocks' tops are not (the measured data is skewed),
  // and their triangles keep charts of their own.
  EXPECT_EQ(paired, 28u);
}

}  // namespace
}  // namespace gspm
