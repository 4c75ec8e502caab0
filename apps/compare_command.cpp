// gspm compare: the projection gather and the ray gather at the same gather
// points, same origins, frames and directions — how often they see the same
// triangle, how far their irradiance differs, and what each costs.
#include <cstdio>

#include "apps/command.hpp"
#include "apps/scene_flags.hpp"
#include "engine/error.hpp"
#include "engine/image_io.hpp"
#include "engine/renderer.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/sample_set_factory.hpp"
#include "photon/photon_gather_radiance.hpp"
#include "photon/photon_integrator.hpp"

namespace gspm::app {

namespace {

struct CompareArgs {
  std::string scene, jsonPath, radiance = "photons";
  size_t points = 10000;
  bool pixels = false;
  SceneFlags flags;
};

// First diffuse hit of the ray through each pixel centre (no specular bounces).
std::vector<GatherPoint> pixelPoints(const Scene& scene, const EmbreeScene& embree, uint64_t seed) {
  std::vector<GatherPoint> out;
  const CameraDesc& cd = *scene.camera;
  const Camera cam(cd, cd.width, cd.height);
  Rng rng(seed, RngDomain::GatherPoints, ~0ull);
  for (int y = 0; y < cd.height; ++y)
    for (int x = 0; x < cd.width; ++x) {
      const Ray r = cam.generateRay(x + 0.5f, y + 0.5f);
      const RayHit h = embree.intersect(r);
      if (!h.hit()) continue;
      const SurfaceHit s = makeSurfaceHit(scene, r, h);
      if (!s.material->isDiffuse()) continue;
      out.push_back({s.p, s.n, 2.0f * kPi * rng.uniform()});
    }
  return out;
}

void printComparison(const GatherComparison& c, const std::string& radianceName) {
  std::printf("scene        %s\n", c.scene.c_str());
  std::printf("samples      %s (%zu per point)\n", c.samples.c_str(),
              static_cast<size_t>(c.samplesCompared / std::max<size_t>(c.points, 1)));
  std::printf("points       %zu\n", c.points);
  std::printf("agreement    %.7f  (%llu of %llu samples see another triangle)\n", c.agreement,
              static_cast<unsigned long long>(c.samplesDiffering),
              static_cast<unsigned long long>(c.samplesCompared));
  const RelativeDifference& e = c.emission;
  std::printf("irradiance relative difference, emission only:  mean %.3g  p99 %.3g  max %.3g\n",
              e.mean, e.p99, e.max);
  if (c.radiance)
    std::printf("irradiance relative difference, %s:  mean %.3g  p99 %.3g  max %.3g\n",
                radianceName.c_str(), c.radiance->mean, c.radiance->p99, c.radiance->max);
  std::printf("non-finite   %llu\n", static_cast<unsigned long long>(c.nonFinite));
  std::printf("us per point (one thread)   projection %8.2f   rays %8.2f   speedup %6.2fx  (visibility)\n",
              c.usProjection, c.usRays, c.speedup());
  std::printf("                            projection %8.2f   rays %8.2f   speedup %6.2fx  (with %s)\n",
              c.usProjectionWithRadiance, c.usRaysWithRadiance, c.speedupWithRadiance(),
              radianceName.c_str());
}

int runCompare(CompareArgs& a) {
  Scene scene = loadSceneWithFlags(a.scene, a.flags);
  if (!a.jsonPath.empty() && std::filesystem::path(a.jsonPath).has_parent_path() &&
      !std::filesystem::is_directory(std::filesystem::path(a.jsonPath).parent_path()))
    throw InputError("--json", "", "directory of '" + a.jsonPath + "' does not exist");
  const auto samples = sampleSetFromSpec(scene.settings.samples);
  const int threads = effectiveThreads(a.flags.threads);
  EmbreeScene embree(scene, threads);
  LightSampler lights(scene);

  std::vector<GatherPoint> points = randomSurfacePoints(scene, a.points, scene.settings.seed);
  if (a.pixels) {
    const auto px = pixelPoints(scene, embree, scene.settings.seed);
    points.insert(points.end(), px.begin(), px.end());
  }
  if (points.empty()) throw InputError(a.scene, "/shapes", "the scene has no diffuse surface to gather at");

  // The radiance gathered at the hits (emission-only is always compared too).
  std::unique_ptr<PhotonIntegrator> photons;
  std::unique_ptr<HitRadiance> radiance;
  if (a.radiance == "photons") {
    RenderSettings s = scene.settings;
    s.integrator = "photon";
    s.indirect = "photons";
    s.gather = "projection";  // makes the plan precompute irradiance for the lookup
    photons = std::make_unique<PhotonIntegrator>(scene, embree, lights, s, a.flags.quiet);
    RenderStats stats;
    runWithThreads(threads, [&] { photons->prepare(stats); });
    if (!photons->radianceLookup().empty())
      radiance = std::make_unique<PhotonMapRadiance>(photons->radianceLookup());
  } else if (a.radiance == "direct") {
    radiance = std::make_unique<DirectLightRadiance>(embree, lights, scene.surfaceEpsilon());
  }

  GatherComparisonOptions opt;
  opt.radiance = radiance.get();
  opt.seed = scene.settings.seed;
  const GatherComparison c = compareGathers(embree, samples, points, opt);
  printComparison(c, radiance ? a.radiance : "emission only");
  if (!a.jsonPath.empty()) {
    nlohmann::json j = toJson(c);
    j["scene"] = a.scene;
    j["radiance"] = radiance ? a.radiance : "emission";
    writeTextAtomically(a.jsonPath, j.dump(2) + "\n");
  }
  return 0;
}

}  // namespace

Command addCompareCommand(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "run the projection and the ray gather at the same points and compare them");
  cmd->add_option("scene", args->scene, "scene file (JSON)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--points", args->points, "random surface points (area-weighted, from --seed)")
      ->check(CLI::Range(size_t(1), size_t(100000000)));
  cmd->add_flag("--pixels", args->pixels, "also gather at every pixel's first diffuse hit");
  cmd->add_option("--json", args->jsonPath, "write the results as JSON");
  cmd->add_option("--radiance", args->radiance,
                  "what the gathers collect besides emission: photons (the photon map's Lo, "
                  "default), direct (light reflected once at the hit) or emission")
      ->check(CLI::IsMember({"photons", "direct", "emission"}));
  addSceneFlags(*cmd, args->flags, /*renderOnly=*/false);
  return {cmd, [args] { return runCompare(*args); }};
}

}  // namespace gspm::app
