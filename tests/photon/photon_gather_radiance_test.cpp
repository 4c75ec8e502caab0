// The final gather's photon radiance (PhotonMapRadiance::irradiance: runs of
// samples on one chart, eight at a time) against the plain per-sample sum of
// the same lookups, its chart views in the gather context (nothing carried
// over between points, sized by the charts a point touches), and the atlas's
// shared charts for split quads; with each ISA's kernel.
#include "photon/photon_gather_radiance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/scene_loader.hpp"
#include "engine/stats.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/sample_set_factory.hpp"
#include "photon/photon_integrator.hpp"
#include "photon/render_settings_table.hpp"
#include "tests/support/test_scenes.hpp"

namespace gspm {
namespace {

struct Prepared {
  std::unique_ptr<test::TracedScene> t;
  std::unique_ptr<PhotonIntegrator> integrator;
};

// The Cornell box, optionally with a tessellated white sphere (radius 100 at
// (278, 120, 150), as issue 12's scaling scenes) of 2 slices (stacks - 1)
// triangles: a gather point near it meets hundreds of charts.
Prepared cornell(int stacks = 0, int slices = 0) {
  Prepared p;
  Scene scene = loadScene(std::string(GSPM_SOURCE_DIR) + "/scenes/cornell-box.json",
                          renderSettingDescriptions());
  if (stacks > 0) {
    uint32_t white = 0;
    while (scene.materials[white].name != "white") ++white;
    const uint32_t shape = uint32_t(scene.shapeNames.size());
    scene.shapeNames.push_back("sphere");
    const glm::dvec3 c(278.0, 120.0, 150.0);
    auto at = [&](int i, int j) {
      const double pi = 3.14159265358979323846;
      const double th = pi * i / stacks, ph = 2.0 * pi * j / slices;
      return c + 100.0 * glm::dvec3(std::sin(th) * std::cos(ph), std::cos(th),
                                    std::sin(th) * std::sin(ph));
    };
    for (int i = 0; i < stacks; ++i)
      for (int j = 0; j < slices; ++j) {
        if (i > 0) scene.addTriangle(at(i, j), at(i, j + 1), at(i + 1, j + 1), white, shape);
        if (i < stacks - 1)
          scene.addTriangle(at(i, j), at(i + 1, j + 1), at(i + 1, j), white, shape);
      }
    scene.finalize();
  }
  p.t = test::setUp(std::move(scene));
  RenderSettings rs = p.t->scene.settings;
  rs.parts.get<PhotonRenderSettings>().photons = 40000;
  p.integrator =
      std::make_unique<PhotonIntegrator>(p.t->scene, *p.t->embree, *p.t->lights, rs, true);
  RenderStats stats;
  p.integrator->prepare(stats);
  return p;
}

// Checks `got` against the reference: one view and one nearest-texel read
// per hit sample, summed in double.
void expectNearPerSampleSum(const Color& got, const RadianceLookup& lookup, const GatherFrame& f,
                            const SampleSet& set, const GatherHits& hits, const std::string& what) {
  glm::dvec3 expected(0.0);
  for (size_t i = 0; i < set.size(); ++i) {
    const uint32_t tri = hits.triangle[i];
    if (tri == kNoTriangle) continue;
    const auto view = lookup.viewFrom(tri, f.origin, f.frame);
    if (view.res == 0) continue;
    expected += double(set.weights()[i]) *
                glm::dvec3(RadianceLookup::outgoing(view, set.positions()[i].x,
                                                    set.positions()[i].y, hits.height[i]));
  }
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(double(got[c]), expected[c], 2e-3 * expected[c] + 1e-7) << what << " channel " << c;
}

TEST(PhotonMapRadiance, BatchSumMatchesPerSampleLookups) {
  const Prepared p = cornell();
  const RadianceLookup& lookup = p.integrator->radianceLookup();
  ASSERT_FALSE(lookup.empty());
  // Both kernels (gather/cpu_isa.hpp), where the CPU has them.
  for (const Isa isa : {Isa::X86_64, Isa::X86_64_V3}) {
    if (!cpuHas(isa)) continue;
    const PhotonMapRadiance radiance(lookup, isa);
    for (const char* spec : {"geodesic:145", "geodesic:2113", "poisson:685"}) {
      const auto set = sampleSetFromSpec(spec);
      for (const char* method : {"projection", "rays"}) {
        const auto gather = makeGather(method, *p.t->embree, set);
        GatherContext ctx;
        Rng rng(0, RngDomain::Test, 0);
        for (const GatherPoint& gp : randomSurfacePoints(p.t->scene, 60, 3)) {
          const GatherFrame f =
              GatherFrame::at(gp.x, gp.n, p.t->scene.surfaceOffsetBound(), gp.phi);
          gather->gather(f, ctx);
          expectNearPerSampleSum(
              radiance.irradiance(f, *set, ctx, rng), lookup, f, *set, ctx.hits,
              std::string(spec) + " " + method + " " + std::string(isaName(isa)));
        }
      }
    }
  }
}

// The chart views live in the context's radiance scratch, a table by chart
// that grows with the charts a gather point meets and is reused, stale,
// across points: the sum must not depend on what the context saw before
// (bit for bit, against a fresh context), and the scratch must stay sized
// by the charts of one point, not by the scene.
TEST(PhotonMapRadiance, ScratchOfManyChartsIsSmallAndForgetsEarlierPoints) {
  const Prepared p = cornell(60, 120);  // 14,160 triangles in the sphere
  const Scene& s = p.t->scene;
  const RadianceLookup& lookup = p.integrator->radianceLookup();
  ASSERT_FALSE(lookup.empty());
  const PhotonMapRadiance radiance(lookup);
  const auto set = sampleSetFromSpec("geodesic:2113");
  const auto gather = makeGather("projection", *p.t->embree, set);
  // Random points, plus points on the floor under and beside the sphere.
  std::vector<GatherFrame> frames;
  for (const GatherPoint& gp : randomSurfacePoints(s, 40, 9))
    frames.push_back(GatherFrame::at(gp.x, gp.n, s.surfaceOffsetBound(), gp.phi));
  for (double x : {190.0, 250.0, 300.0, 380.0})
    frames.push_back(GatherFrame::at(s.frame.toLocal(glm::dvec3(x, 0.0, 150.0)), Vec3(0, 1, 0),
                                     s.surfaceOffsetBound(), 0.3f));
  GatherContext ctx;
  size_t mostCharts = 0, pointsOverMinCapacity = 0;
  for (const GatherFrame& f : frames) {
    gather->gather(f, ctx);
    std::vector<uint32_t> charts;
    for (uint32_t tri : ctx.hits.triangle)
      if (tri != kNoTriangle) charts.push_back(std::min(tri, lookup.partner(tri)));
    std::sort(charts.begin(), charts.end());
    const size_t touched = size_t(std::unique(charts.begin(), charts.end()) - charts.begin());
    mostCharts = std::max(mostCharts, touched);
    pointsOverMinCapacity += 2 * touched > 64;
    Rng r1(0, RngDomain::Test, 0), r2(0, RngDomain::Test, 0);
    const Color reused = radiance.irradiance(f, *set, ctx, r1);
    GatherContext fresh;
    fresh.hits = ctx.hits;
    EXPECT_EQ(reused, radiance.irradiance(f, *set, fresh, r2));
    expectNearPerSampleSum(reused, lookup, f, *set, ctx.hits, "sphere scene");
  }
  // Points where the table grew within the point (more than 32 charts).
  EXPECT_GE(pointsOverMinCapacity, 4u);
  EXPECT_GT(mostCharts, 200u);
  // A slot holds a view (~352 bytes) and its key; the table has at most 4
  // slots per chart of the busiest point (load above 1/4 after a doubling),
  // however many triangles the scene has. The thread_local cache it
  // replaced held a view per triangle (~5 MB here, 350 MB at 1M triangles).
  const size_t slots = std::max<size_t>(64, 4 * mostCharts);
  EXPECT_LE(ctx.radianceScratchBytes(), slots * 400);
  EXPECT_LT(ctx.radianceScratchBytes(), s.triangleCount() * 352 / 2);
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
