// The final gather's settings (scene "render" block, overridden by --gather
// and --samples) and their descriptions (engine/render_settings.hpp's
// machinery). They live in RenderSettings::parts (parts.get<GatherSettings>()).
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "engine/render_settings.hpp"

namespace gspm {

// The final gather: gradient-space projection, Embree rays in the same
// directions, or none (the global map read directly).
enum class GatherMethod { Projection, Rays, None };

template <>
struct EnumNames<GatherMethod> {
  static constexpr std::array<std::string_view, 3> names{"projection", "rays", "none"};
};

struct GatherSettings {
  GatherMethod method = GatherMethod::Projection;  // "gather"
  // The sample-set spec (gather/sample_set_factory.hpp checks it).
  std::string samples = "geodesic:145";
};

// The gather's settings (owner "gather"), in the order of the docs table.
const SettingDescriptions& gatherSettingDescriptions();

}  // namespace gspm
