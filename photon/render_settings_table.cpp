#include "photon/render_settings_table.hpp"

#include <stdexcept>

#include "gather/gather_settings.hpp"
#include "photon/photon_render_settings.hpp"

namespace gspm {

namespace {

// The docs table's and --help's order, which interleaves the parts (a
// user reads the gather next to the photon integrator's indirect mode).
constexpr std::string_view kOrder[] = {
    "integrator", "spp",       "seed",    "sampler",           "direct_light", "max_depth",
    "indirect",   "gather",    "samples", "gathers_per_pixel", "photons",      "caustic_photons",
    "k",          "max_radius"};

// Each part's rows in kOrder; a row of a part missing from kOrder, or a key
// of kOrder no part has, is a programming error (caught by the first use,
// which every test of the settings makes).
SettingDescriptions compose() {
  const SettingDescriptions* parts[] = {&engineSettingDescriptions(), &gatherSettingDescriptions(),
                                        &photonSettingDescriptions()};
  SettingDescriptions all;
  for (const std::string_view key : kOrder)
    for (const SettingDescriptions* part : parts)
      for (const SettingDescription& d : *part)
        if (d.key == key) all.push_back(d);
  size_t rows = 0;
  for (const SettingDescriptions* part : parts) rows += part->size();
  if (all.size() != rows || all.size() != std::size(kOrder))
    throw std::logic_error("render_settings_table.cpp: kOrder and the parts' settings differ");
  return all;
}

}  // namespace

const SettingDescriptions& renderSettingDescriptions() {
  static const SettingDescriptions all = compose();
  return all;
}

const SettingDescription* findRenderSetting(std::string_view key) {
  for (const SettingDescription& d : renderSettingDescriptions())
    if (d.key == key) return &d;
  return nullptr;
}

nlohmann::json renderSettingsJson(const RenderSettings& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const SettingDescription& d : renderSettingDescriptions()) j[d.key] = d.toJson(d.get(s));
  return j;
}

std::string renderSettingsMarkdown() {
  const RenderSettings defaults;
  std::string md =
      "# Render settings\n\n"
      "Generated from each part's descriptions (`engine/render_settings.cpp`,\n"
      "`gather/gather_settings.cpp`, `photon/photon_render_settings.cpp`), in the order of\n"
      "`photon/render_settings_table.cpp` (`renderSettingDescriptions()`); the test\n"
      "`RenderSettings.DocsTableIsTheDescriptions` fails when this page differs from it, and\n"
      "`GSPM_UPDATE_DOCS=1` on that test rewrites the page. Each setting is the key in a scene's\n"
      "`\"render\"` block and the flag of `gspm render` (and of the other commands that load a\n"
      "scene, except `--integrator`); the flag overrides the file. Both take the same range.\n\n"
      "| key | flag | part | type | range | default | meaning |\n"
      "| --- | --- | --- | --- | --- | --- | --- |\n";
  const char* typeNames[] = {"integer", "integer", "number", "choice", "text"};
  for (const SettingDescription& d : renderSettingDescriptions())
    md += "| `" + d.key + "` | `" + d.flag() + "` | " + d.owner + " | " + typeNames[int(d.type)] +
          " | " + d.rangeText() + " | `" + d.text(d.get(defaults)) + "` | " + d.help + " |\n";
  return md;
}

}  // namespace gspm
