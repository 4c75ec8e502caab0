// gspm compare: the projection gather and the ray gather at the same gather
// points, same origins, frames and directions — how often they see the same
// triangle, how far their irradiance differs, and what each costs.
#include <cstdio>

#include "apps/command.hpp"
#include "apps/output_checks.hpp"
#include "apps/scene_flags.hpp"
#include "engine/error.hpp"
#include "engine/image_io.hpp"
#include "engine/renderer.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/gather_settings.hpp"
#include "gather/sample_set_factory.hpp"
#include "photon/photon_integrator.hpp"
#include "photon/photon_radiance_source.hpp"
#include "verify/image_metrics.hpp"

namespace gspm::app {

namespace {

struct CompareArgs {
  std::string scene, jsonPath, imagePath, radiance = "photons";
  size_t points = 10000;
  bool pixels = false;
  SceneFlags flags;
};

// First diffuse hit of the ray through each pixel centre (no specular bounces).
std::vector<GatherPoint> pixelPoints(const Scene& scene, const EmbreeScene& embree, uint64_t seed) {
  std::vector<GatherPoint> out;
  const Camera cam(scene);
  Rng rng(seed, RngDomain::GatherPoints, ~0ull);
  for (int y = 0; y < cam.height(); ++y)
    for (int x = 0; x < cam.width(); ++x) {
      const Ray r = cam.generateRay(x + 0.5f, y + 0.5f);
      const RayHit h = embree.intersect(r);
      if (!h.hit()) continue;
      const SurfaceHit s = makeSurfaceHit(scene, r, h);
      if (!s.material->isDiffuse()) continue;
      out.push_back({s.p, s.n, 2.0f * kPi * rng.uniform(), s.triangle});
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
  const double perPoint = c.points ? 1.0 / double(c.points) : 0.0;
  std::printf(
      "projection work per point   nodes visited %.1f   polygons projected %.1f   "
      "samples written %.1f  (scene: %zu triangles)\n",
      double(c.work.nodesVisited) * perPoint, double(c.work.polygonsProjected) * perPoint,
      double(c.work.samplesWritten) * perPoint, c.triangles);
  std::printf(
      "us per point (one thread)   projection %8.2f   rays %8.2f   speedup %6.2fx  (visibility)\n",
      c.usProjection, c.usRays, c.speedup());
  std::printf(
      "                            projection %8.2f   rays %8.2f   speedup %6.2fx  (with %s)\n",
      c.usProjectionWithRadiance, c.usRaysWithRadiance, c.speedupWithRadiance(),
      radianceName.c_str());
}

// The image of each gather and their difference that `-o FILE` writes:
// STEM-projection, STEM-rays, STEM-diff (STEM = FILE without its extension).
constexpr const char* kImageNames[3] = {"projection", "rays", "diff"};
std::string imageStem(const std::string& imagePath, int which) {
  return std::filesystem::path(imagePath).replace_extension("").string() + "-" + kImageNames[which];
}
// All six files, .exr and .png of each, for the checks before the run.
std::vector<std::string> compareImageFiles(const std::string& imagePath) {
  std::vector<std::string> files;
  for (int which = 0; which < 3; ++which)
    for (const std::string& f : imageOutputFiles(imageStem(imagePath, which) + ".exr"))
      files.push_back(f);
  return files;
}

// Renders the scene with the photon integrator and each gather, and writes
// both images and their absolute difference (PNG scaled so its maximum is white).
void renderBoth(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights,
                const CompareArgs& a, int threads) {
  const auto [width, height] = imageSize(scene, a.flags);
  const std::string stem = std::filesystem::path(a.imagePath).replace_extension("").string();
  Image images[2];
  const char* const* names = kImageNames;
  for (int i = 0; i < 2; ++i) {
    RenderSettings s = scene.settings;
    s.integrator = IntegratorKind::Photon;
    s.parts.get<GatherSettings>().method = *enumFromName<GatherMethod>(names[i]);
    PhotonIntegrator integrator(scene, embree, lights, s, /*quiet=*/true);
    RenderStats stats;
    runWithThreads(threads, [&] { integrator.prepare(stats); });
    RenderOptions opt = renderOptionsFrom(s);
    opt.threads = threads;
    opt.quiet = a.flags.quiet;
    images[i] = renderImage(Camera(scene, width, height), integrator, opt).image;
    writeExrAndPng(imageStem(a.imagePath, i) + ".exr", images[i], {{"gather", names[i]}});
  }
  Image diff(width, height), shown(width, height);
  float peak = 0.0f;
  for (size_t p = 0; p < diff.pixels.size(); ++p) {
    diff.pixels[p] = glm::abs(images[0].pixels[p] - images[1].pixels[p]);
    peak = std::max(peak, maxComponent(diff.pixels[p]));
  }
  for (size_t p = 0; p < diff.pixels.size(); ++p)
    shown.pixels[p] = diff.pixels[p] / std::max(peak, 1e-30f);
  writeExr(imageStem(a.imagePath, 2) + ".exr", diff, {{"what", "|projection - rays|"}});
  writePng(imageStem(a.imagePath, 2) + ".png", shown);
  const ErrorMetrics e = measureError(images[0], images[1], nullptr, {"projection", "rays"}).full;
  std::printf(
      "images       %s-{projection,rays,diff}.{exr,png}: mean relative difference %.3g, "
      "rmse %.3g, peak |difference| %.3g\n",
      stem.c_str(), e.meanRelDiff, e.rmse, static_cast<double>(peak));
}

int runCompare(CompareArgs& a) {
  Scene scene = loadSceneWithFlags(a.scene, a.flags);
  // The same checks as gspm render's (-o must end in .exr or .png).
  // The files -o names are not those it writes (FILE-projection.exr, ...):
  // those six are checked, each writable and none an input or --json.
  std::vector<NamedPath> inputs = {{a.scene, "the scene"}};
  for (const std::string& mesh : scene.meshFiles)
    inputs.push_back({mesh, "a file the scene loads"});
  if (!a.imagePath.empty()) {
    checkImageExtension(a.imagePath, "-o");
    std::vector<NamedPath> others = inputs;
    others.push_back({a.jsonPath, "--json"});
    for (const std::string& file : compareImageFiles(a.imagePath)) {
      checkOutputFile(file, "-o");
      checkNotOverwriting(file, "-o", others);
    }
  }
  if (!a.jsonPath.empty()) {
    checkOutputFile(a.jsonPath, "--json");
    checkNotOverwriting(a.jsonPath, "--json", inputs);
  }
  const auto samples = sampleSetFromSpec(scene.settings.parts.get<GatherSettings>().samples);
  const int threads = effectiveThreads(a.flags.threads);
  EmbreeScene embree(scene, threads);
  LightSampler lights(scene);

  std::vector<GatherPoint> points = randomSurfacePoints(scene, a.points, scene.settings.seed);
  if (a.pixels) {
    const auto px = pixelPoints(scene, embree, scene.settings.seed);
    points.insert(points.end(), px.begin(), px.end());
  }
  if (points.empty())
    throw InputError(a.scene, "/shapes", "the scene has no diffuse surface to gather at");

  // The radiance gathered at the hits (emission-only is always compared too).
  PhotonRadianceSource photons;
  std::unique_ptr<HitRadiance> radiance;
  if (a.radiance == "photons") {
    RenderStats stats;
    photons =
        preparePhotonRadiance(scene, embree, lights, scene.settings, threads, a.flags.quiet, stats);
    radiance = std::move(photons.radiance);
  } else if (a.radiance == "direct") {
    radiance = std::make_unique<DirectLightRadiance>(embree, lights);
  }

  GatherComparisonOptions opt;
  opt.radiance = radiance.get();
  opt.seed = scene.settings.seed;
  const GatherComparison c = compareGathers(embree, samples, points, opt);
  printComparison(c, radiance ? a.radiance : "emission only");
  if (!a.imagePath.empty()) renderBoth(scene, embree, lights, a, threads);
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
      ->transform(intSetting(kGatherPoints));
  cmd->add_flag("--pixels", args->pixels, "also gather at every pixel's first diffuse hit");
  cmd->add_option("--json", args->jsonPath, "write the results as JSON");
  cmd->add_option("-o,--output", args->imagePath,
                  "also render the scene with each gather (photon integrator) and write "
                  "FILE-projection, FILE-rays and FILE-diff (.exr and .png); FILE ends in .exr "
                  "or .png");
  cmd->add_option("--radiance", args->radiance,
                  "what the gathers collect besides emission: photons (the photon map's Lo, "
                  "default), direct (light reflected once at the hit) or emission")
      ->check(CLI::IsMember({"photons", "direct", "emission"}));
  addSceneFlags(*cmd, args->flags, /*renderOnly=*/false);
  return {cmd, [args] { return runCompare(*args); }};
}

}  // namespace gspm::app
