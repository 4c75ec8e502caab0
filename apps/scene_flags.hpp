// Flags that override a scene's "render" settings, shared by every command
// that loads a scene, and the checks that turn bad values into input errors.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <optional>
#include <string>

#include "engine/scene.hpp"
#include "engine/setting_ranges.hpp"

namespace gspm::app {

struct SceneFlags {
  // The render settings given on the command line, by key (render_settings.hpp),
  // as text already checked against the setting's range.
  std::map<std::string, std::optional<std::string>> settings;
  std::optional<std::string> resolution;
  int threads = 0;
  bool quiet = false;
};

// CLI11 checks from a range the scene file uses too (engine/setting_ranges.hpp),
// e.g. "--threads: must be an integer in 0..1024, got 'abc'"; they rewrite an
// integral number such as 2e5 to 200000, as the scene file reads it.
CLI::Validator intSetting(const IntRange& range);
CLI::Validator seedSetting();

// Adds one flag per render setting (renderSettingDescriptions(), checked by
// the setting's own parse(), e.g. "--spp: must be in 1..1048576, got 0"),
// --resolution, --threads and --quiet; `renderOnly` adds the settings marked
// so (--integrator: commands that choose their own leave it out).
void addSceneFlags(CLI::App& cmd, SceneFlags& flags, bool renderOnly);
// Loads the scene and applies the flags over its settings (throws InputError).
Scene loadSceneWithFlags(const std::string& path, const SceneFlags& flags);
// Resolution from the scene's camera, or the --resolution flag.
std::pair<int, int> imageSize(const Scene& scene, const SceneFlags& flags);
// "WxH" as --resolution takes it; throws InputError naming --resolution.
std::pair<int, int> parseResolution(const std::string& text);
// The number of threads that will actually run (resolves 0 to the core count).
int effectiveThreads(int requested);

}  // namespace gspm::app
