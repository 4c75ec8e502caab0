// Every part's render settings in one list: the engine's own
// (engine/render_settings.hpp), the gather's (gather/gather_settings.hpp) and
// the photon integrator's (photon/photon_render_settings.hpp), in the order
// of the docs table and of --help. Composed here, the lowest library that
// sees all three parts; the scene loader is given this list
// (loadScene(path, renderSettingDescriptions())), the flags of
// apps/scene_flags.cpp, the stats JSON and docs/settings.md are made from it.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "engine/render_settings.hpp"

namespace gspm {

const SettingDescriptions& renderSettingDescriptions();
const SettingDescription* findRenderSetting(std::string_view key);

// {"spp": 16, "gather": "projection", ...}: the settings a run used, for the stats.
nlohmann::json renderSettingsJson(const RenderSettings& s);
// docs/settings.md, generated from the descriptions.
std::string renderSettingsMarkdown();

}  // namespace gspm
