// The photon integrator's settings (scene "render" block, overridden by
// --indirect, --photons, --caustic-photons, --k, --max-radius) and their
// descriptions (engine/render_settings.hpp's machinery). They live in
// RenderSettings::parts (parts.get<PhotonRenderSettings>());
// PhotonSettings::fromRender resolves them for the
// photon mapper (photon_settings.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "engine/render_settings.hpp"

namespace gspm {

// What the photon integrator's indirect term reads: the photon map, the
// direct light at the gather's hits (no photon pass), or nothing.
enum class IndirectMode { Photons, SingleBounce, None };

template <>
struct EnumNames<IndirectMode> {
  static constexpr std::array<std::string_view, 3> names{"photons", "single-bounce", "none"};
};

struct PhotonRenderSettings {
  IndirectMode indirect = IndirectMode::Photons;
  int64_t photons = 200000;
  int64_t causticPhotons = 100000;
  int k = 64;
  float maxRadius = 0.0f;  // world units; 0: relative to scene size (photon map decides)
};

// The photon integrator's settings (owner "photon"), in the order of the docs table.
const SettingDescriptions& photonSettingDescriptions();

}  // namespace gspm
