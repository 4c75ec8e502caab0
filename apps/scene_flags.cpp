#include "apps/scene_flags.hpp"

#include <tbb/info.h>

#include <charconv>
#include <cstdio>
#include <regex>

#include "engine/error.hpp"
#include "engine/scene_loader.hpp"
#include "gather/sample_set_factory.hpp"
#include "photon/render_settings_table.hpp"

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

namespace {

// The setting's own check. As a transform it rewrites an integer or a seed
// into decimal (2e5 to 200000) for CLI11 to read into the option's value; as
// a check it leaves the text, which loadSceneWithFlags reads again.
CLI::Validator settingCheck(const SettingDescription& d) {
  return CLI::Validator(
      [&d](std::string& text) {
        SettingValue v;
        const std::string error = d.parse(text, v);
        if (error.empty() && (d.type == SettingType::Integer || d.type == SettingType::Seed))
          text = d.text(v);
        return error;
      },
      d.rangeText());
}

template <class T>
CLI::Option* addTypedSettingOption(CLI::App& cmd, std::string_view key, T& value,
                                   const std::string& use) {
  const SettingDescription& d = *findRenderSetting(key);
  return cmd.add_option(d.flag(), value, d.help + " (" + use + ")")->transform(settingCheck(d));
}

}  // namespace

CLI::Option* addSettingOption(CLI::App& cmd, std::string_view key, int& value,
                              const std::string& use) {
  return addTypedSettingOption(cmd, key, value, use);
}
CLI::Option* addSettingOption(CLI::App& cmd, std::string_view key, uint64_t& value,
                              const std::string& use) {
  return addTypedSettingOption(cmd, key, value, use);
}
CLI::Option* addSettingOption(CLI::App& cmd, std::string_view key, std::optional<uint64_t>& value,
                              const std::string& use) {
  return addTypedSettingOption(cmd, key, value, use);
}

CLI::Option* addThreadsOption(CLI::App& cmd, int& threads, const std::string& note) {
  return cmd
      .add_option("--threads", threads,
                  "worker threads (0 = all cores)" + (note.empty() ? "" : "; " + note))
      ->transform(intSetting(kThreads));
}

CLI::Option* addResolutionOption(CLI::App& cmd, std::optional<std::string>& resolution) {
  return cmd.add_option("--resolution", resolution,
                        "image size WxH, e.g. 512x512 (default: the scene camera's)");
}

CLI::Option* addQuietFlag(CLI::App& cmd, bool& quiet) {
  return cmd.add_flag("--quiet,-q", quiet, "no progress and no log lines on stderr");
}

void addSceneFlags(CLI::App& cmd, SceneFlags& f, bool renderOnly) {
  for (const SettingDescription& d : renderSettingDescriptions()) {
    if (d.renderOnly && !renderOnly) continue;
    std::string help = d.help + " (overrides render." + d.key + ")";
    if (d.key == "samples") help += "; " + sampleSetSpecHelp();
    CLI::Option* option = cmd.add_option(d.flag(), f.settings[d.key], help);
    // (The value is kept as text until the description reads it; --help
    // names what it must be.)
    option->type_name(d.type == SettingType::Integer || d.type == SettingType::Seed ? "INT"
                      : d.type == SettingType::Radius                               ? "FLOAT"
                                                                                    : "TEXT");
    // The sample set is checked at load, naming the flag (loadSceneWithFlags).
    if (d.type != SettingType::Text) option->check(settingCheck(d));
    if (d.key == "spp") addResolutionOption(cmd, f.resolution);
  }
  addThreadsOption(cmd, f.threads);
  addQuietFlag(cmd, f.quiet);
}

Scene loadSceneWithFlags(const std::string& path, const SceneFlags& f) {
  // The sample-set spec is checked here, at load, like every other setting:
  // the file's at its JSON path, the flag's naming the flag.
  SceneChecks checks;
  checks.samples = checkSampleSetSpec;
  Scene scene = loadScene(path, renderSettingDescriptions(), checks);
  // Like the no-light warning: printed even with --quiet, since it is about the input.
  for (const std::string& w : scene.loadWarnings)
    std::fprintf(stderr, "gspm: warning: %s\n", w.c_str());
  const auto samples = f.settings.find("samples");
  if (samples != f.settings.end() && samples->second) {
    try {
      checkSampleSetSpec(*samples->second);
    } catch (const InputError& e) {
      throw InputError("--samples", "", e.what());
    }
  }
  for (const auto& [key, text] : f.settings) {
    if (!text) continue;
    const SettingDescription& d = *findRenderSetting(key);
    SettingValue v;
    const std::string error = d.parse(*text, v);  // checked by the flag already
    if (!error.empty()) throw InputError(d.flag(), "", error);
    d.set(scene.settings, v);
  }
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
