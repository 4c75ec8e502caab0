#include "apps/scene_flags.hpp"

#include <tbb/info.h>

#include <cstdio>
#include <regex>

#include "engine/error.hpp"
#include "engine/scene_loader.hpp"
#include "gather/sample_set_factory.hpp"

namespace gspm::app {

void addSceneFlags(CLI::App& cmd, SceneFlags& f, bool renderOnly) {
  if (renderOnly)
    cmd.add_option("--integrator", f.integrator, "path (reference path tracer) or photon")
        ->check(CLI::IsMember({"path", "photon"}));
  {
    cmd.add_option("--spp", f.spp, "samples per pixel (overrides the scene's render.spp)")
        ->check(CLI::Range(1, 1 << 20));
    cmd.add_option("--resolution", f.resolution,
                   "image size WxH, e.g. 512x512 (overrides the camera)");
  }
  cmd.add_option("--seed", f.seed,
                 "random seed; the same seed gives the same image for any --threads");
  cmd.add_option("--threads", f.threads, "worker threads (0 = all cores)")
      ->check(CLI::Range(0, 1024));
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
  cmd.add_option("--photons", f.photons, "photons emitted for the global map")
      ->check(CLI::Range(int64_t(0), int64_t(1) << 34));
  cmd.add_option("--caustic-photons", f.causticPhotons, "photons emitted for the caustic map")
      ->check(CLI::Range(int64_t(0), int64_t(1) << 34));
  cmd.add_option("--k", f.k, "photons per density estimate (k nearest)")
      ->check(CLI::Range(1, 100000));
  cmd.add_option("--max-radius", f.maxRadius,
                 "largest photon search radius in scene units (0 = relative to the scene size)")
      ->check(CLI::Range(0.0f, 3.4e38f));
}

Scene loadSceneWithFlags(const std::string& path, const SceneFlags& f) {
  Scene scene = loadScene(path);
  RenderSettings& s = scene.settings;
  if (f.integrator) s.integrator = *f.integrator;
  if (f.indirect) s.indirect = *f.indirect;
  if (f.gather) s.gather = *f.gather;
  if (f.samples) s.samples = *f.samples;
  if (f.spp) s.spp = *f.spp;
  if (f.k) s.k = *f.k;
  if (f.seed) s.seed = *f.seed;
  if (f.photons) s.photons = *f.photons;
  if (f.causticPhotons) s.causticPhotons = *f.causticPhotons;
  if (f.maxRadius) s.maxRadius = *f.maxRadius;
  return scene;
}

std::pair<int, int> imageSize(const Scene& scene, const SceneFlags& f) {
  if (f.resolution) {
    static const std::regex wxh(R"(^\s*(\d{1,5})\s*[xX]\s*(\d{1,5})\s*$)");
    std::smatch m;
    if (!std::regex_match(*f.resolution, m, wxh))
      throw InputError("--resolution", "",
                       "expected WxH such as 512x512, got '" + *f.resolution + "'");
    const int w = std::stoi(m[1]), h = std::stoi(m[2]);
    if (w < 1 || h < 1 || w > 16384 || h > 16384)
      throw InputError("--resolution", "", "width and height must be in 1..16384");
    return {w, h};
  }
  return {scene.camera->width, scene.camera->height};
}

int effectiveThreads(int requested) {
  return requested > 0 ? requested : tbb::info::default_concurrency();
}

}  // namespace gspm::app
