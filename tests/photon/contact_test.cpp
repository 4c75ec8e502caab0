// No leaks at contacts (issue 17 item 3): scenes/contact.json, a box standing
// on the Cornell box's floor. Its front face is lit only indirectly (the light
// is behind its plane), mostly by the floor in front, which near the base lies
// in the box's shadow. The photon integrator's image of the face along the
// contact against path tracing, and the photon filter's tangent-plane test on
// a step.
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <cstdio>
#include <string>

#include "engine/path_tracer.hpp"
#include "engine/scene_loader.hpp"
#include "engine/triangle_sampler.hpp"
#include "photon/photon_integrator.hpp"
#include "photon/render_settings_table.hpp"
#include "tests/support/test_scenes.hpp"

namespace gspm {
namespace {

using test::setUp;

struct Band {
  double photon = 0.0, reference = 0.0;  // mean luminance
  double relative() const { return photon / reference - 1.0; }
};

// Mean radiance of the box's front face (z = 150, x in [180, 380]) over the
// heights `heights` (mm above the floor) at 24 points across x in [192, 368],
// seen along +z as the camera sees it: the photon integrator (gathers per
// point) against the path tracer (paths per point); `stream` picks the
// random numbers of both.
Band faceBand(const test::TracedScene& t, const PhotonIntegrator& integrator,
              const std::vector<float>& heights, int gathers, int paths, int stream) {
  constexpr int kAcross = 24;
  PathTracer pt(t.scene, *t.embree, *t.lights, 64, DirectLightMode::Light);
  const size_t n = heights.size() * kAcross;
  std::vector<double> photon(n), reference(n);
  tbb::parallel_for(size_t(0), n, [&](size_t i) {
    enableFlushToZero();
    const float y = heights[i / kAcross];
    const float x = 192.0f + 176.0f * (float(i % kAcross) + 0.5f) / float(kAcross);
    const Ray ray{{x, y, 100.0f}, {0.0f, 0.0f, 1.0f}, 0.0f, kInfinity};
    const RayHit hit = t.embree->intersect(ray);
    ASSERT_TRUE(hit.hit());
    const SurfaceHit s = makeSurfaceHit(t.scene, ray, hit);
    ASSERT_NEAR(s.p.z, 150.0f, 1e-3f);
    Rng rng(11 + uint64_t(stream), RngDomain::Test, i);
    Color sum(0.0f);
    for (int g = 0; g < gathers; ++g) sum += integrator.shadeDiffuse(s, rng);
    photon[i] = double(luminance(sum)) / gathers;
    Rng pathRng(100 + uint64_t(stream), RngDomain::Test, i);
    Color ref(0.0f);
    for (int p = 0; p < paths; ++p) ref += pt.radiance(ray, pathRng);
    reference[i] = double(luminance(ref)) / paths;
  });
  Band b;
  for (size_t i = 0; i < n; ++i) {
    b.photon += photon[i] / double(n);
    b.reference += reference[i] / double(n);
  }
  return b;
}

// The face's first 13 mm above the floor (the first 8-pixel row of
// scenes/contact.json's 192 x 128 image, 1.67 mm a pixel there) within 5% of
// path tracing, with the scene's own settings (100k photons, k 64,
// projection gather, geodesic:145), averaged over four photon maps (seeds
// 0-3): one map's noise moves the band by a few percent, the contact's bias
// does not average out. 40-70 mm up, within 5% too. Measured (docs/quality.md):
// before the texels held their own estimates (each held the nearest
// precomputed point's: those follow the photons, so they are sparse in the
// box's shadow in front of it), +24.8% (seeds +9.0, +33.1, +26.3, +30.9%;
// 40-70 mm: +6.2%); after, +1.0% (+2.5, -3.8, +1.9, +3.4%; 40-70 mm: -0.8%).
TEST(Contact, BoxFaceAlongTheFloorMatchesPathTracing) {
  auto t = setUp(loadScene(std::string(GSPM_SOURCE_DIR) + "/scenes/contact.json",
                           renderSettingDescriptions()));
  Band base, above;
  constexpr int kSeeds = 4;
  for (int seed = 0; seed < kSeeds; ++seed) {
    RenderSettings rs = t->scene.settings;
    rs.seed = uint64_t(seed);
    PhotonIntegrator integrator(t->scene, *t->embree, *t->lights, rs, true);
    RenderStats stats;
    integrator.prepare(stats);
    ASSERT_FALSE(integrator.radianceLookup().empty());
    // The reference's paths are the same for every seed; more of them each time.
    const Band b = faceBand(*t, integrator, {1, 3, 5, 7, 9, 11, 13}, 32, 2000, seed);
    const Band a = faceBand(*t, integrator, {40, 50, 60, 70}, 32, 1000, seed);
    std::printf("seed %d: face 0-13 mm %+.4f, 40-70 mm %+.4f\n", seed, b.relative(), a.relative());
    base.photon += b.photon / kSeeds;
    base.reference += b.reference / kSeeds;
    above.photon += a.photon / kSeeds;
    above.reference += a.reference / kSeeds;
  }
  std::printf(
      "face 0-13 mm: photon %.5f path %.5f (%+.4f); 40-70 mm: photon %.5f path %.5f (%+.4f)\n",
      base.photon, base.reference, base.relative(), above.photon, above.reference,
      above.relative());
  EXPECT_LT(std::abs(base.relative()), 0.05);
  EXPECT_LT(std::abs(above.relative()), 0.05);
}

// The atlas against the k-NN estimate it resamples, in the mean (signed),
// at random points of the diffuse surfaces of the shipped Cornell box: a
// texel holding its own estimate (or the mean of its estimated neighbours)
// has next to no bias of its own; one holding the
// nearest precomputed point's reads the estimate where the photons are (the
// points are photons: dense where E is high), and at a photon, which counts
// itself. Measured: Estimate -0.25%, NearestPoint +3.6% (seed 0, 200k
// photons, 20000 points).
TEST(Contact, AtlasHasNoBiasOfItsOwn) {
  auto t = setUp(loadScene(std::string(GSPM_SOURCE_DIR) + "/scenes/cornell-box.json",
                           renderSettingDescriptions()));
  PhotonIntegrator integrator(t->scene, *t->embree, *t->lights, t->scene.settings, true);
  RenderStats stats;
  integrator.prepare(stats);
  const EstimateParams params = integrator.estimateParams(PhotonFilter::kAllPaths);
  const float texel = integrator.radianceLookup().texelSize();
  const auto diffuse = TriangleSampler<double>::byArea(
      t->scene, [&](uint32_t tri) { return t->scene.materialOf(tri).isDiffuse(); });
  struct Query {
    uint32_t tri;
    Vec3 p, n;
  };
  std::vector<Query> queries;
  Rng rng(5, RngDomain::Test, 0);
  for (int i = 0; i < 20000; ++i) {
    const uint32_t tri = diffuse.triangle(diffuse.pick(rng.uniformDouble()));
    const float u1 = rng.uniform(), u2 = rng.uniform();
    const Barycentrics b = uniformTriangleBarycentrics(u1, u2);
    queries.push_back({tri, t->scene.pointOn(tri, b.b1, b.b2), t->scene.faceNormal[tri]});
  }
  std::vector<double> knn(queries.size());
  tbb::parallel_for(size_t(0), queries.size(), [&](size_t i) {
    const Query& q = queries[i];
    knn[i] = double(luminance(integrator.globalMap().irradiance(q.p, q.n, params)));
  });
  double knnSum = 0.0;
  for (double v : knn) knnSum += v;
  ASSERT_GT(knnSum, 0.0);
  // Points with their estimates (the integrator's have none: its fill does
  // not read them), at one photon in 16 as the integrator's.
  PrecomputedIrradiance pre;
  pre.build(integrator.globalMap(), params,
            PrecomputedIrradiance::everyNth(integrator.globalMap().photons(),
                                            integrator.settings().resolvedPrecomputeStride()));
  auto bias = [&](TexelFill fill) {
    RadianceLookup lookup;
    lookup.build(t->scene, integrator.globalMap(), pre, params, texel, fill);
    double sum = 0.0;
    for (const Query& q : queries) sum += double(luminance(lookup.irradiance(q.tri, q.p, q.n)));
    return sum / knnSum - 1.0;
  };
  const double own = bias(TexelFill::Estimate), nearest = bias(TexelFill::NearestPoint);
  std::printf("atlas / k-NN - 1 in the mean: Estimate %+.4f, NearestPoint %+.4f\n", own, nearest);
  EXPECT_LT(std::abs(own), 0.01);
}

// The tangent-plane test: a floor at y = 0 and a step at y = 0.1 (photons
// with the same normal), a query on the floor. The normal test alone counts
// the step's photons; the plane test (on by default) leaves them out: within
// the k-NN radius (~0.2) they are seen at least 27 degrees above the floor's
// plane, more than asin(sqrt((1 - 0.9) / 2)) = 13 degrees.
TEST(Contact, PlaneTestRejectsAParallelSurfaceAStepAway) {
  std::vector<Photon> photons;
  Rng rng(3, RngDomain::Test, 0);
  for (int i = 0; i < 4000; ++i) {
    Photon p;
    const bool step = i % 2 == 1;
    p.position = Vec3(rng.uniform() * 2.0f - 1.0f, step ? 0.1f : 0.0f, rng.uniform() * 2.0f - 1.0f);
    p.power = Color(step ? 3.0f : 1.0f);
    p.setDirection(Vec3(0.0f, 1.0f, 0.0f));
    p.setNormalAndPath(Vec3(0.0f, 1.0f, 0.0f), PhotonPath::Direct, 1);
    photons.push_back(p);
  }
  const PhotonMap map(photons);
  EstimateParams params;
  params.k = 64;
  params.maxRadius = 0.5f;
  EXPECT_TRUE(params.planeTest);
  EXPECT_NEAR(params.filterAt(Vec3(0.0f), Vec3(0.0f, 1.0f, 0.0f)).planeSine, 0.2236f, 1e-4f);
  const Vec3 q(0.0f), n(0.0f, 1.0f, 0.0f);
  // 2000 floor photons of power 1 on an area of 4: E = 500 on the floor alone;
  // the step's photons (3 * 500 per unit area, but 0.1 away in 3D, which
  // thins them inside the k-NN sphere) more than double it.
  const float floorOnly = luminance(map.irradiance(q, n, params));
  params.planeTest = false;
  const float both = luminance(map.irradiance(q, n, params));
  EXPECT_NEAR(floorOnly, 500.0f, 100.0f);
  EXPECT_GT(both, 2.0f * floorOnly);
}

}  // namespace
}  // namespace gspm
