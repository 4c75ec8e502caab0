// Flags that override a scene's "render" settings, shared by every command
// that loads a scene, and the checks that turn bad values into input errors.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "engine/scene.hpp"

namespace gspm::app {

struct SceneFlags {
  std::optional<std::string> integrator, indirect, gather, samples, resolution;
  std::optional<int> spp, k;
  std::optional<uint64_t> seed;
  std::optional<int64_t> photons, causticPhotons;
  std::optional<float> maxRadius;
  int threads = 0;
  bool quiet = false;
};

// Adds the flags; `renderOnly` adds --integrator (commands that choose their own leave it out).
void addSceneFlags(CLI::App& cmd, SceneFlags& flags, bool renderOnly);
// Loads the scene and applies the flags over its settings (throws InputError).
Scene loadSceneWithFlags(const std::string& path, const SceneFlags& flags);
// Resolution from the scene's camera, or the --resolution flag.
std::pair<int, int> imageSize(const Scene& scene, const SceneFlags& flags);
// The number of threads that will actually run (resolves 0 to the core count).
int effectiveThreads(int requested);

}  // namespace gspm::app
