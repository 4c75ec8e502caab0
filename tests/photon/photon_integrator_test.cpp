// The photon integrator (gather none) against analytic and path-traced
// answers, its stats, the edge cases (k > photons, no photons), and the
// precomputed radiance lookup against the direct k-NN estimate.
#include "photon/photon_integrator.hpp"

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>

#include "engine/bsdf.hpp"
#include "engine/direct_light.hpp"
#include "engine/scene_builder.hpp"
#include "photon/render_settings_table.hpp"
#include "tests/support/test_scenes.hpp"

namespace gspm {
namespace {

using test::setUp;

RenderSettings gatherNone(int64_t photons) {
  RenderSettings rs;
  rs.integrator = IntegratorKind::Photon;
  rs.parts.get<GatherSettings>().method = GatherMethod::None;
  rs.parts.get<PhotonRenderSettings>().photons = photons;
  rs.parts.get<PhotonRenderSettings>().causticPhotons = photons / 2;
  return rs;
}

// Closed box, walls emitting Le with albedo a: radiance Le / (1 - a) everywhere.
TEST(PhotonIntegrator, FurnaceConvergesToLeOverOneMinusA) {
  const float Le = 1.0f, a = 0.5f;
  auto t = setUp(test::makeFurnaceBox(a, Le));
  PhotonIntegrator integrator(t->scene, *t->embree, *t->lights, gatherNone(300000), true);
  RenderStats stats;
  integrator.prepare(stats);
  enableFlushToZero();
  const double mean = test::meanRadianceAround(integrator, Vec3(0.5f), 4000);
  std::printf("furnace: mean radiance %.4f, expected %.4f\n", mean, double(Le / (1.0f - a)));
  EXPECT_NEAR(mean, double(Le / (1.0f - a)), 0.03);
}

// The furnace with a perfect mirror cube inside: the mirror reflects the
// uniform field, so the radiance is still Le / (1 - a) everywhere. With the
// final gather, the samples that hit the mirror (a fifth to a third of the
// hemisphere of the walls near it) must be followed to the walls they see:
// counted as dark, they took the mean 9% low (1.81 of 2; now 1.97, one in
// four of them followed, weighted 4).
TEST(PhotonIntegrator, GatherFurnaceWithAMirrorCubeConvergesToLeOverOneMinusA) {
  const float Le = 1.0f, a = 0.5f;
  SceneBuilder b(test::makeFurnaceBox(a, Le));
  const uint32_t mirror = b.material("mirror", "mirror", Color(1.0f));
  test::addBox(b, Vec3(0.25f), Vec3(0.75f), {mirror, mirror, mirror, mirror, mirror, mirror},
               test::Facing::Outward);
  auto t = setUp(b.finish());
  RenderSettings rs = gatherNone(300000);
  rs.parts.get<GatherSettings>().method = GatherMethod::Projection;
  PhotonIntegrator integrator(t->scene, *t->embree, *t->lights, rs, true);
  RenderStats stats;
  integrator.prepare(stats);
  ASSERT_TRUE(integrator.hasCausticMap());
  enableFlushToZero();
  const double mean = test::meanRadianceAround(integrator, Vec3(0.1f, 0.5f, 0.5f), 16000);
  std::printf("furnace with a mirror cube, gather: mean radiance %.4f, expected %.4f\n", mean,
              double(Le / (1.0f - a)));
  EXPECT_NEAR(mean, double(Le / (1.0f - a)), 0.04);
}

TEST(PhotonIntegrator, StatsAndPlanWithoutSpecular) {
  auto t = setUp(test::cornellRoom(false));
  PhotonIntegrator integrator(t->scene, *t->embree, *t->lights, gatherNone(20000), true);
  RenderStats stats;
  integrator.prepare(stats);
  const nlohmann::json j = stats.toJson();
  const nlohmann::json& ph = j.at("photons");
  EXPECT_EQ(ph.at("emitted"), 20000);
  EXPECT_GT(ph.at("stored_global").get<int64_t>(), 20000);
  EXPECT_EQ(ph.at("stored_caustic"), 0);
  EXPECT_GT(ph.at("bytes").get<int64_t>(), 0);
  bool sawCausticSkip = false;
  for (const PassRecord& p : stats.passes())
    if (p.name == "photon_caustic") sawCausticSkip = !p.ran && !p.why.empty();
  EXPECT_TRUE(sawCausticSkip);
  EXPECT_TRUE(j.at("time_s").contains("photon_trace"));
  EXPECT_TRUE(j.at("time_s").contains("photon_build"));
}

TEST(PhotonIntegrator, SpecularSceneGetsCausticMap) {
  auto t = setUp(test::cornellRoom(true));
  PhotonIntegrator integrator(t->scene, *t->embree, *t->lights, gatherNone(20000), true);
  RenderStats stats;
  integrator.prepare(stats);
  EXPECT_TRUE(integrator.hasCausticMap());
  EXPECT_GT(integrator.causticMap().size(), 0u);
  EXPECT_EQ(stats.section("photons").at("stored_caustic").get<size_t>(),
            integrator.causticMap().size());
  // The indirect term must not count the global map's caustic photons again.
  EXPECT_EQ(integrator.indirectPathMask(), PhotonFilter::kIndirectOnly);
}

// A single upward-facing light with nothing above: every photon escapes.
TEST(PhotonIntegrator, ZeroPhotonsStoredGivesDirectOnlyWithWarning) {
  SceneBuilder s;
  const uint32_t floor = s.material("", "diffuse", Color(0.5f));
  const uint32_t light = s.material("", "emissive", Color(0.0f), Color(5.0f));
  s.quad({-1, 0, -1}, {-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, floor);  // normal +y
  s.quad({-0.1f, 0.5f, -0.1f}, {-0.1f, 0.5f, 0.1f}, {0.1f, 0.5f, 0.1f}, {0.1f, 0.5f, -0.1f},
         light);  // normal +y: faces up, away from the floor
  auto t = setUp(s.finish());
  PhotonIntegrator integrator(t->scene, *t->embree, *t->lights, gatherNone(5000), true);
  RenderStats stats;
  integrator.prepare(stats);
  EXPECT_EQ(integrator.globalMap().size(), 0u);
  EXPECT_FALSE(stats.section("photons").at("warnings").empty());
  Rng rng(1, RngDomain::Pixel, 0);
  const Color floorSeen = integrator.radiance(Ray{{0.5f, 1.0f, 0.5f}, {0, -1, 0}}, rng);
  EXPECT_EQ(floorSeen, Color(0.0f));  // the light faces away: no direct light either
  const Color lightSeen = integrator.radiance(Ray{{0.0f, 2.0f, 0.0f}, {0, -1, 0}}, rng);
  EXPECT_EQ(lightSeen, Color(5.0f));
}

TEST(PhotonIntegrator, KLargerThanPhotonsStoredWarnsAndStaysFinite) {
  auto t = setUp(test::closedBoxWithLight(Color(0.5f), Color(10.0f)));
  RenderSettings rs = gatherNone(10);
  rs.parts.get<PhotonRenderSettings>().k = 1000;
  PhotonIntegrator integrator(t->scene, *t->embree, *t->lights, rs, true);
  RenderStats stats;
  integrator.prepare(stats);
  EXPECT_LT(integrator.globalMap().size(), 1000u);
  EXPECT_FALSE(stats.section("photons").at("warnings").empty());
  for (int i = 0; i < 100; ++i) {
    Rng rng(1, RngDomain::Pixel, uint64_t(i));
    const Color c = integrator.radiance(
        Ray{Vec3(0.5f), glm::normalize(Vec3(0.3f, -1.0f, 0.01f * float(i)))}, rng);
    EXPECT_TRUE(isFinite(c));
    EXPECT_GE(c.r, 0.0f);
  }
}

TEST(PhotonIntegrator, NoPhotonPassWhenIndirectNone) {
  auto t = setUp(test::cornellRoom(true));
  RenderSettings rs = gatherNone(10000);
  rs.parts.get<PhotonRenderSettings>().indirect = IndirectMode::None;
  PhotonIntegrator integrator(t->scene, *t->embree, *t->lights, rs, true);
  RenderStats stats;
  integrator.prepare(stats);
  EXPECT_TRUE(integrator.globalMap().empty());
  EXPECT_TRUE(integrator.causticMap().empty());
  for (const PassRecord& p : stats.passes()) EXPECT_FALSE(p.ran) << p.name;
}

// Issue 14: a camera ray in a closed box of albedo-1 mirrors never reaches a
// diffuse surface; with max_depth 2^31-1 it bounced 2^31 times. Roulette past
// 16 bounces ends it.
TEST(PhotonIntegrator, CameraRayInAMirrorBoxEnds) {
  auto t = setUp(test::closedBox("mirror", Color(1.0f)));
  RenderSettings rs = gatherNone(0);
  rs.parts.get<PhotonRenderSettings>().indirect = IndirectMode::None;
  rs.maxDepth = std::numeric_limits<int32_t>::max();
  PhotonIntegrator integrator(t->scene, *t->embree, *t->lights, rs, true);
  RenderStats stats;
  integrator.prepare(stats);
  enableFlushToZero();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 1000; ++i) {
    Rng rng(3, RngDomain::Pixel, uint64_t(i));
    EXPECT_EQ(integrator.radiance(Ray{Vec3(0.5f), glm::normalize(Vec3(0.3f, 0.5f, 0.7f))}, rng),
              Color(0.0f));
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

// Reference: a plain path tracer with next-event estimation.
Color pathTrace(const test::TracedScene& t, Ray ray, Rng& rng) {
  Color L(0.0f), T(1.0f);
  bool countEmission = true;
  for (int depth = 0; depth < 64; ++depth) {
    const RayHit hit = t.embree->intersect(ray);
    if (!hit.hit()) break;
    const SurfaceHit s = makeSurfaceHit(t.scene, ray, hit);
    if (countEmission) L += T * s.emitted();
    if (s.material->isDiffuse()) L += T * directLight(*t.embree, *t.lights, s, rng);
    const BsdfSample bs = sampleBsdf(s, rng);
    if (!bs.valid) break;
    countEmission = bs.specular;
    T *= bs.weight;
    if (depth > 2) {
      const float q = std::min(0.95f, maxComponent(T));
      if (rng.uniform() >= q) break;
      T /= q;
    }
    ray = Ray{offsetOrigin(s, bs.wi), bs.wi, 0.0f, kInfinity};
  }
  return L;
}

// A diffuse floor inside glass: like the open-bottomed block of
// scenes/cornell-box-glass.json, a glass block without a bottom face stands
// on the floor, so the floor under it is seen, and lit, through glass only.
// Photon estimates there are radiance in glass; the camera path takes them
// out through the refraction's 1 / eta^2 (TransportMode::Radiance), and the
// gather's samples, which all hit the block from inside, follow it out.
// Measured (ratio to path tracing, gather none / projection): 1.04 / 1.03;
// without that factor 1.91 / 1.56; with the gather's samples on glass
// counted as dark, 1.04 / 0.62.
TEST(PhotonIntegrator, FloorUnderAGlassBlockMatchesPathTracing) {
  SceneBuilder b(test::closedBoxWithLight(Color(0.6f), Color(4.0f), 0.6f));
  const uint32_t glass = b.material("glass", "dielectric", Color(1.0f));
  const glm::dvec3 lo(0.3, 0.0, 0.3), hi(0.7, 0.3, 0.7), centre = 0.5 * (lo + hi);
  const auto face = [&](glm::dvec3 p0, glm::dvec3 p1, glm::dvec3 p2, glm::dvec3 p3) {
    const glm::dvec3 m = 0.25 * (p0 + p1 + p2 + p3);
    b.quadToward(p0, p1, p2, p3, glass, m + (m - centre));  // normals outward
  };
  face({lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z});
  face({lo.x, 0.0, lo.z}, {hi.x, 0.0, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z});
  face({lo.x, 0.0, hi.z}, {hi.x, 0.0, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z});
  face({lo.x, 0.0, lo.z}, {lo.x, 0.0, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z});
  face({hi.x, 0.0, lo.z}, {hi.x, 0.0, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z});
  auto t = setUp(b.finish());
  // Rays from above onto the floor under the block, through its top.
  std::vector<Ray> rays;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      rays.push_back(Ray{Vec3(0.38f + 0.03f * float(i), 0.8f, 0.38f + 0.03f * float(j)),
                         glm::normalize(Vec3(0.1f, -1.0f, 0.05f))});
  const auto meanOver = [&](int spp, auto&& radiance) {
    std::vector<double> sums(rays.size());
    tbb::parallel_for(size_t(0), rays.size(), [&](size_t i) {
      enableFlushToZero();
      for (int s = 0; s < spp; ++s) {
        Rng rng(5, RngDomain::Pixel, i * uint64_t(spp) + uint64_t(s));
        sums[i] += double(luminance(radiance(rays[i], rng)));
      }
    });
    double mean = 0.0;
    for (double v : sums) mean += v / spp;
    return mean / double(rays.size());
  };
  const double reference =
      meanOver(2048, [&](const Ray& ray, Rng& rng) { return pathTrace(*t, ray, rng); });
  for (const GatherMethod method : {GatherMethod::None, GatherMethod::Projection}) {
    RenderSettings rs = gatherNone(400000);
    rs.parts.get<GatherSettings>().method = method;
    PhotonIntegrator integrator(t->scene, *t->embree, *t->lights, rs, true);
    RenderStats stats;
    integrator.prepare(stats);
    const double mean =
        meanOver(64, [&](const Ray& ray, Rng& rng) { return integrator.radiance(ray, rng); });
    std::printf("floor under glass, gather %s: photon %.4f, path tracing %.4f (ratio %.3f)\n",
                nameOf(method).c_str(), mean, reference, mean / reference);
    EXPECT_NEAR(mean / reference, 1.0, 0.08) << nameOf(method);
  }
}

// The --gather none image against a path-traced reference: the error falls as
// photons grow from 1e4 to 1e6.
TEST(PhotonIntegrator, ErrorAgainstPathTracedReferenceFallsWithPhotons) {
  auto t = setUp(test::cornellRoom(false));
  constexpr int W = 24, H = 24;
  std::vector<Ray> rays;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float u = (float(x) + 0.5f) / W * 1.6f - 0.8f, v = (float(y) + 0.5f) / H * 1.6f - 0.8f;
      rays.push_back(Ray{{0.5f, 0.5f, 0.02f}, glm::normalize(Vec3(u, v, 1.0f))});
    }
  std::vector<Color> reference(rays.size());
  tbb::parallel_for(size_t(0), rays.size(), [&](size_t i) {
    enableFlushToZero();
    Color sum(0.0f);
    const int spp = 2048;
    for (int s = 0; s < spp; ++s) {
      Rng rng(9, RngDomain::Pixel, i * spp + s);
      sum += pathTrace(*t, rays[i], rng);
    }
    reference[i] = sum / float(spp);
  });
  double refMean = 0.0;
  for (const Color& c : reference) refMean += double(luminance(c));
  refMean /= double(rays.size());

  std::vector<double> errors;
  for (int64_t photons : {int64_t(10000), int64_t(100000), int64_t(1000000)}) {
    PhotonIntegrator integrator(t->scene, *t->embree, *t->lights, gatherNone(photons), true);
    RenderStats stats;
    integrator.prepare(stats);
    std::vector<Color> image(rays.size());
    tbb::parallel_for(size_t(0), rays.size(), [&](size_t i) {
      enableFlushToZero();
      Rng rng(3, RngDomain::Pixel, i);
      const RayHit hit = t->embree->intersect(rays[i]);
      if (!hit.hit()) return;
      const SurfaceHit s = makeSurfaceHit(t->scene, rays[i], hit);
      // Direct light averaged well, so that the photon map's error shows.
      Color direct(0.0f);
      for (int k = 0; k < 512; ++k) direct += integrator.direct(s, rng);
      image[i] = s.emitted() + direct / 512.0f + integrator.indirect(s, rng);
    });
    double se = 0.0, imgMean = 0.0;
    for (const Color& c : image) imgMean += double(luminance(c));
    imgMean /= double(rays.size());
    std::printf("mean image %.4f reference %.4f\n", imgMean, refMean);
    for (size_t i = 0; i < rays.size(); ++i) {
      const double d = double(luminance(image[i]) - luminance(reference[i]));
      se += d * d;
    }
    const double rel = std::sqrt(se / double(rays.size())) / refMean;
    std::printf("photons %8lld: relative RMS error vs path tracing %.4f\n",
                static_cast<long long>(photons), rel);
    errors.push_back(rel);
  }
  EXPECT_LT(errors[1], errors[0]);
  EXPECT_LT(errors[2], errors[1]);
}

// RadianceLookup (precomputed irradiance, per-triangle atlas) against the
// direct k-NN estimate of the same map.
TEST(RadianceLookup, CloseToDirectEstimate) {
  auto t = setUp(test::cornellRoom(true));
  RenderSettings rs = gatherNone(300000);
  rs.parts.get<GatherSettings>().method = GatherMethod::Projection;
  PhotonIntegrator integrator(t->scene, *t->embree, *t->lights, rs, true);
  RenderStats stats;
  integrator.prepare(stats);
  ASSERT_FALSE(integrator.radianceLookup().empty());
  const LookupError err =
      measureLookupError(t->scene, integrator.globalMap(), integrator.radianceLookup(),
                         integrator.estimateParams(PhotonFilter::kAllPaths), 4000, 5);
  std::printf(
      "lookup vs k-NN: %d points, mean relative %.4f, rms relative %.4f; against a k=%d "
      "estimate: lookup %.4f, k-NN %.4f; k-NN %.2f us, lookup %.1f ns; %zu precomputed points, %zu "
      "texels\n",
      err.points, err.meanRelative, err.rmsRelative, 8 * integrator.settings().k,
      err.lookupVsReference, err.knnVsReference, err.knnSeconds * 1e6, err.lookupSeconds * 1e9,
      integrator.precomputedIrradiance().size(), integrator.radianceLookup().texelCount());
  EXPECT_GT(err.points, 1000);
  // The k-NN estimate's own noise (~1/sqrt(k)) dominates the difference; the
  // lookup must be about as close to a low-noise estimate as k-NN is.
  EXPECT_LT(err.meanRelative, 0.15);
  EXPECT_LT(err.lookupVsReference, 1.25 * err.knnVsReference + 0.01);
  // Its speed is a benchmark's business (photon_bench BM_RadianceLookup), not a test's.
}

}  // namespace
}  // namespace gspm

#include "engine/scene_loader.hpp"

namespace gspm {
namespace {

// The shipped Cornell box (diffuse only): no caustic pass, with its reason.
TEST(PhotonIntegrator, CornellBoxSceneFilePlansNoCausticMap) {
  auto t = setUp(loadScene(std::string(GSPM_SOURCE_DIR) + "/scenes/cornell-box.json",
                           renderSettingDescriptions()));
  ASSERT_FALSE(t->scene.hasSpecular()) << "the shipped Cornell box is meant to be diffuse only";
  RenderSettings rs = gatherNone(200000);
  rs.parts.get<GatherSettings>().method =
      GatherMethod::Projection;  // also times the precomputation
  PhotonIntegrator integrator(t->scene, *t->embree, *t->lights, rs, true);
  RenderStats stats;
  integrator.prepare(stats);
  const nlohmann::json j = stats.toJson();
  std::printf("%s\n", j.dump().c_str());
  EXPECT_EQ(j.at("photons").at("stored_caustic"), 0);
  bool skipped = false;
  for (const PassRecord& p : stats.passes())
    if (p.name == "photon_caustic") skipped = !p.ran && p.why.find("specular") != std::string::npos;
  EXPECT_TRUE(skipped);
}

}  // namespace
}  // namespace gspm
