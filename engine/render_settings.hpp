// The settings a scene carries under "render" and the command line
// overrides, and one description of each (name, type, range, default, help,
// the part that reads it). The scene loader's JSON reader, the flags of
// apps/scene_flags.cpp, the stats JSON ("settings") and docs/settings.md are
// all made from renderSettingDescriptions(): adding a knob is one field
// here and one row in render_settings.cpp.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/setting_ranges.hpp"

namespace gspm {

class JsonObject;

enum class IntegratorKind { Path, Photon };
// What the photon integrator's indirect term reads: the photon map, the
// direct light at the gather's hits (no photon pass), or nothing.
enum class IndirectMode { Photons, SingleBounce, None };
// The final gather: gradient-space projection, Embree rays in the same
// directions, or none (the global map read directly).
enum class GatherMethod { Projection, Rays, None };
// Where the camera paths' random numbers come from (engine/sampler.hpp):
// independent streams, jittered strata, or padded Owen-scrambled Sobol'.
enum class SamplerKind { Independent, Stratified, Sobol };
// Direct light at diffuse vertices: light samples only, or multiple
// importance sampling of light and BSDF samples (power heuristic).
enum class DirectLightMode { Light, Mis };

// The names of an enum's values, in the order of the values.
template <class E>
struct EnumNames;
template <>
struct EnumNames<IntegratorKind> {
  static constexpr std::array<std::string_view, 2> names{"path", "photon"};
};
template <>
struct EnumNames<IndirectMode> {
  static constexpr std::array<std::string_view, 3> names{"photons", "single-bounce", "none"};
};
template <>
struct EnumNames<GatherMethod> {
  static constexpr std::array<std::string_view, 3> names{"projection", "rays", "none"};
};

template <>
struct EnumNames<SamplerKind> {
  static constexpr std::array<std::string_view, 3> names{"independent", "stratified", "sobol"};
};
template <>
struct EnumNames<DirectLightMode> {
  static constexpr std::array<std::string_view, 2> names{"light", "mis"};
};

template <class E>
std::string nameOf(E value) {
  return std::string(EnumNames<E>::names[size_t(value)]);
}
template <class E>
std::optional<E> enumFromName(std::string_view name) {
  for (size_t i = 0; i < EnumNames<E>::names.size(); ++i)
    if (EnumNames<E>::names[i] == name) return E(i);
  return std::nullopt;
}

struct RenderSettings {
  // render (engine, apps)
  IntegratorKind integrator = IntegratorKind::Path;
  int spp = 16;
  uint64_t seed = 0;
  int maxDepth = 64;  // hard cap on path length; Russian roulette ends most paths earlier
  SamplerKind sampler = SamplerKind::Sobol;
  DirectLightMode directLight = DirectLightMode::Light;
  // photon integrator (photon/)
  IndirectMode indirect = IndirectMode::Photons;
  int64_t photons = 200000;
  int64_t causticPhotons = 100000;
  int k = 64;
  float maxRadius = 0.0f;  // world units; 0: relative to scene size (photon map decides)
  // final gather (gather/)
  GatherMethod gather = GatherMethod::Projection;
  std::string samples = "geodesic:145";
  // Final gathers per pixel: the first min(G, spp) samples of a pixel gather,
  // weighted spp / G; 0 gathers at every sample (docs/quality.md).
  int gathersPerPixel = 4;
};

enum class SettingType {
  Integer,  // int64 in `range`
  Seed,     // any uint64
  Radius,   // 0 or a positive normal float (settings::maxRadiusAllowed)
  Choice,   // one of `choices` (an enum's names)
  Text,     // a non-empty string, checked by its owner (the sample-set spec)
};

// A setting's value in the type the description says: int64_t (Integer),
// uint64_t (Seed), double (Radius), std::string (Choice, Text).
using SettingValue = std::variant<int64_t, uint64_t, double, std::string>;

struct SettingDescription {
  std::string key;    // in the scene's "render" block, e.g. "caustic_photons"
  std::string owner;  // the part that reads it: "render", "photon" or "gather"
  SettingType type = SettingType::Integer;
  IntRange range{};                       // Integer only
  std::vector<std::string_view> choices;  // Choice only
  std::string help;
  bool renderOnly = false;  // a flag of gspm render only (other commands choose it themselves)
  std::function<SettingValue(const RenderSettings&)> get;
  std::function<void(RenderSettings&, const SettingValue&)> set;

  std::string flag() const;  // "--caustic-photons"
  // "0..17179869184", "one of projection, rays, none", ...
  std::string rangeText() const;
  std::string text(const SettingValue& v) const;  // as the command line writes it
  nlohmann::json toJson(const SettingValue& v) const;
  // The command line's text read into a value: "" when it is one in range,
  // else what is wrong ("must be in 1..100000, got 0"); Text is only
  // checked for being non-empty (its owner checks the rest at load).
  std::string parse(const std::string& text, SettingValue& out) const;
  // Reads the key from the "render" object if present (errors name the file
  // and the JSON path, as the reader's do).
  void readJson(JsonObject& render, RenderSettings& s) const;
};

// Every render setting, in the order of the docs table and of --help.
const std::vector<SettingDescription>& renderSettingDescriptions();
const SettingDescription* findRenderSetting(std::string_view key);

// {"spp": 16, "gather": "projection", ...}: the settings a run used, for the stats.
nlohmann::json renderSettingsJson(const RenderSettings& s);
// docs/settings.md, generated from the descriptions.
std::string renderSettingsMarkdown();

}  // namespace gspm
