// Flags that override a scene's "render" settings, shared by every command
// that loads a scene, and the checks that turn bad values into input errors.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "engine/scene.hpp"
#include "engine/setting_ranges.hpp"

namespace gspm::app {

struct SceneFlags {
  // The render settings given on the command line, by key (every part's:
  // photon/render_settings_table.hpp), as text already checked against the
  // setting's range.
  std::map<std::string, std::optional<std::string>> settings;
  std::optional<std::string> resolution;
  int threads = 0;
  bool quiet = false;
};

// A CLI11 check of a command's own integer option (--points, --repeats ...)
// from its range, e.g. "--points: must be an integer in 1..100000, got
// 'abc'"; it rewrites an integral number such as 2e5 to 200000, as the scene
// file reads it.
CLI::Validator intSetting(const IntRange& range);

// A render setting as one command's own option, bound to `value`: gspm
// reference's --spp, the --seed of tables, stability, sweep and bench. Its
// flag, range, check and help come from the setting's description
// (renderSettingDescriptions()), as the flags of addSceneFlags do, so a knob
// takes the same values under every command; `use` says what it sets in
// this command and its default ("of the random points; default 1").
CLI::Option* addSettingOption(CLI::App& cmd, std::string_view key, int& value,
                              const std::string& use);
CLI::Option* addSettingOption(CLI::App& cmd, std::string_view key, uint64_t& value,
                              const std::string& use);
CLI::Option* addSettingOption(CLI::App& cmd, std::string_view key, std::optional<uint64_t>& value,
                              const std::string& use);

// The options every command that renders or measures on threads shares:
// --threads (0 = all cores, up to kThreads.hi), with `note` after its help;
// --resolution WxH (read by imageSize / parseResolution); --quiet, -q.
inline constexpr IntRange kThreads{0, 1024};
// --points of every command that gathers at random surface points (compare,
// tables, stability, bench gather): one range for all.
inline constexpr IntRange kGatherPoints{1, 10000000};
CLI::Option* addThreadsOption(CLI::App& cmd, int& threads, const std::string& note = "");
CLI::Option* addResolutionOption(CLI::App& cmd, std::optional<std::string>& resolution);
CLI::Option* addQuietFlag(CLI::App& cmd, bool& quiet);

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
