#include "apps/scene_flags.hpp"

#include <tbb/info.h>

#include <charconv>
#include <cstdio>
#include <regex>

#include "engine/error.hpp"
#include "engine/scene_loader.hpp"
#include "gather/sample_set_factory.hpp"

namespace gspm::app {

CLI::Validator intSetting(const IntRange& range) {
  return CLI::Validator(
      [range](std::string& text) {
        int64_t v = 0;
        const std::string error = parseIntSetting(text, range, v);
        if (error.empty()) text = std::to_string(v);
        return error;
      },
      "in " + range.text());
}

CLI::Validator seedSetting() {
  return CLI::Validator(
      [](std::string& text) {
        uint64_t v = 0;
        const std::string error = parseSeedSetting(text, v);
        if (error.empty()) text = std::to_string(v);
        return error;
      },
      "in " + settings::seedRangeText());
}

CLI::Validator maxRadiusSetting() {
  return CLI::Validator(
      [](std::string& text) {
        double v = 0.0;
        return parseMaxRadiusSetting(text, v);
      },
      settings::maxRadiusRangeText());
}

void addSceneFlags(CLI::App& cmd, SceneFlags& f, bool renderOnly) {
  if (renderOnly)
    cmd.add_option("--integrator", f.integrator, "path (reference path tracer) or photon")
        ->check(CLI::IsMember({"path", "photon"}));
  {
    cmd.add_option("--spp", f.spp, "samples per pixel (overrides the scene's render.spp)")
        ->transform(intSetting(settings::kSpp));
    cmd.add_option("--resolution", f.resolution,
                   "image size WxH, e.g. 512x512 (overrides the camera)");
  }
  cmd.add_option("--seed", f.seed,
                 "random seed; the same seed gives the same image for any --threads")
      ->transform(seedSetting());
  cmd.add_option("--sampler", f.sampler,
                 "camera-path random numbers: sobol (Owen-scrambled, default), stratified or "
                 "independent")
      ->check(CLI::IsMember({"independent", "stratified", "sobol"}));
  cmd.add_option(
         "--direct-light", f.directLight,
         "direct light: light (light samples, default) or mis (light and BSDF samples, power "
         "heuristic)")
      ->check(CLI::IsMember({"mis", "light"}));
  cmd.add_option("--threads", f.threads, "worker threads (0 = all cores)")
      ->transform(intSetting({0, 1024}));
  cmd.add_flag("--quiet,-q", f.quiet, "no progress bar and no log lines on stderr");
  cmd.add_option("--indirect", f.indirect,
                 "photon integrator's indirect light: photons, single-bounce (gather direct light "
                 "at the hits, no photon pass) or none (direct + caustics only)")
      ->check(CLI::IsMember({"photons", "single-bounce", "none"}));
  cmd.add_option("--gather", f.gather,
                 "final gather: projection (gradient space, default), rays (Embree, same "
                 "directions) or none (read the global photon map directly)")
      ->check(CLI::IsMember({"projection", "rays", "none"}));
  cmd.add_option("--samples", f.samples,
                 "gather sample set, e.g. geodesic:2113 or geodesic:n=33; " + sampleSetSpecHelp());
  cmd.add_option("--gathers-per-pixel", f.gathersPerPixel,
                 "final gathers per pixel: the first G samples gather, weighted spp/G (0 = every "
                 "sample; above --spp means --spp)")
      ->transform(intSetting(settings::kGathersPerPixel));
  cmd.add_option("--photons", f.photons, "photons emitted for the global map")
      ->transform(intSetting(settings::kPhotons));
  cmd.add_option("--caustic-photons", f.causticPhotons, "photons emitted for the caustic map")
      ->transform(intSetting(settings::kPhotons));
  cmd.add_option("--k", f.k, "photons per density estimate (k nearest)")
      ->transform(intSetting(settings::kK));
  cmd.add_option("--max-radius", f.maxRadius,
                 "largest photon search radius in scene units (0 = 5% of the scene's diagonal)")
      ->transform(maxRadiusSetting());
}

Scene loadSceneWithFlags(const std::string& path, const SceneFlags& f) {
  // The sample-set spec is checked here, at load, like every other setting:
  // the file's at its JSON path, the flag's naming the flag.
  SceneChecks checks;
  checks.samples = checkSampleSetSpec;
  Scene scene = loadScene(path, checks);
  // Like the no-light warning: printed even with --quiet, since it is about the input.
  for (const std::string& w : scene.loadWarnings)
    std::fprintf(stderr, "gspm: warning: %s\n", w.c_str());
  if (f.samples) {
    try {
      checkSampleSetSpec(*f.samples);
    } catch (const InputError& e) {
      throw InputError("--samples", "", e.what());
    }
  }
  RenderSettings& s = scene.settings;
  if (f.integrator) s.integrator = *f.integrator;
  if (f.indirect) s.indirect = *f.indirect;
  if (f.gather) s.gather = *f.gather;
  if (f.samples) s.samples = *f.samples;
  if (f.spp) s.spp = *f.spp;
  if (f.sampler) s.sampler = *f.sampler;
  if (f.directLight) s.directLight = *f.directLight;
  if (f.gathersPerPixel) s.gathersPerPixel = *f.gathersPerPixel;
  if (f.k) s.k = *f.k;
  if (f.seed) s.seed = *f.seed;
  if (f.photons) s.photons = *f.photons;
  if (f.causticPhotons) s.causticPhotons = *f.causticPhotons;
  if (f.maxRadius) s.maxRadius = float(*f.maxRadius);  // in float's range (maxRadiusSetting)
  return scene;
}

std::pair<int, int> parseResolution(const std::string& text) {
  // The form first, then the size: 100000x100000 is WxH, only too large.
  static const std::regex wxh(R"(^\s*(\d+)\s*[xX]\s*(\d+)\s*$)");
  std::smatch m;
  if (!std::regex_match(text, m, wxh))
    throw InputError("--resolution", "", "expected WxH such as 512x512, got '" + text + "'");
  int64_t size[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    const std::string digits = m[i + 1];
    const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), size[i]);
    if (r.ec != std::errc() || !settings::kResolution.contains(size[i]))
      throw InputError(
          "--resolution", "",
          "width and height must each be in " + settings::kResolution.text() + ", got " + text);
  }
  return {int(size[0]), int(size[1])};
}

std::pair<int, int> imageSize(const Scene& scene, const SceneFlags& f) {
  if (f.resolution) return parseResolution(*f.resolution);
  return {scene.camera->width, scene.camera->height};
}

int effectiveThreads(int requested) {
  return requested > 0 ? requested : tbb::info::default_concurrency();
}

}  // namespace gspm::app
