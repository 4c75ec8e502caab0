// The settings a scene carries under "render" and the command line
// overrides: the machinery that describes one (key, type, range, default,
// help, the part that reads it) and the engine's own knobs. Each part owns
// its knobs and their descriptions next to them (the engine's here,
// gather/gather_settings.hpp, photon/photon_render_settings.hpp); the parts
// above the engine keep their structs in RenderSettings::parts, which the
// engine holds without knowing their types. photon/render_settings_table.hpp
// composes every part's list, from which the scene loader's JSON reader
// (given the list), the flags of apps/scene_flags.cpp, the stats JSON
// ("settings") and docs/settings.md are all made.
#pragma once

#include <any>
#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "engine/setting_ranges.hpp"

namespace gspm {

class JsonObject;

enum class IntegratorKind { Path, Photon };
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

// The settings structs of the parts above the engine (GatherSettings,
// PhotonRenderSettings), one of each type, held without the engine knowing
// them. A part that was never written reads as its defaults. A deque: a
// reference to one part stays good while another is added.
class SettingParts {
 public:
  template <class Part>
  Part& get() {
    for (std::any& p : parts_)
      if (Part* part = std::any_cast<Part>(&p)) return *part;
    return parts_.emplace_back(std::in_place_type<Part>).template emplace<Part>();
  }
  template <class Part>
  const Part& get() const {
    for (const std::any& p : parts_)
      if (const Part* part = std::any_cast<Part>(&p)) return *part;
    static const Part defaults{};
    return defaults;
  }

 private:
  std::deque<std::any> parts_;
};

// The render settings: the engine's own knobs (the render loop's and the
// path tracer's), and each other part's struct in `parts`.
struct RenderSettings {
  IntegratorKind integrator = IntegratorKind::Path;
  int spp = 16;
  uint64_t seed = 0;
  int maxDepth = 64;  // hard cap on path length; Russian roulette ends most paths earlier
  SamplerKind sampler = SamplerKind::Sobol;
  DirectLightMode directLight = DirectLightMode::Light;
  // Final gathers per pixel: the first min(G, spp) samples of a pixel gather,
  // weighted spp / G; 0 gathers at every sample (docs/quality.md).
  int gathersPerPixel = 4;
  SettingParts parts;  // gather/gather_settings.hpp, photon/photon_render_settings.hpp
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

using SettingDescriptions = std::vector<SettingDescription>;

// The field a member pointer names in the render settings: the engine's own
// (a member of RenderSettings) or a part's (a member of that part's struct).
template <class M>
struct MemberPointer;
template <class Part, class T>
struct MemberPointer<T Part::*> {
  using PartType = Part;
  using FieldType = T;
};
// `Settings` is RenderSettings or const RenderSettings.
template <auto Field, class Settings>
auto& settingField(Settings& s) {
  using Part = typename MemberPointer<decltype(Field)>::PartType;
  if constexpr (std::is_same_v<Part, RenderSettings>)
    return s.*Field;
  else
    return s.parts.template get<Part>().*Field;
}

// One description of the field `Field` of any part's struct, its type from
// the field's: an enum is a Choice (its EnumNames), a std::string Text, a
// float a Radius (the one float knob: max_radius), a uint64_t a Seed. An
// integer field takes its range.
template <auto Field>
SettingDescription settingRow(std::string key, std::string owner, std::string help) {
  using T = typename MemberPointer<decltype(Field)>::FieldType;
  SettingDescription d;
  d.key = std::move(key);
  d.owner = std::move(owner);
  d.help = std::move(help);
  if constexpr (std::is_enum_v<T>) {
    d.type = SettingType::Choice;
    d.choices.assign(EnumNames<T>::names.begin(), EnumNames<T>::names.end());
    d.get = [](const RenderSettings& s) -> SettingValue { return nameOf(settingField<Field>(s)); };
    d.set = [](RenderSettings& s, const SettingValue& v) {
      settingField<Field>(s) = *enumFromName<T>(std::get<std::string>(v));
    };
  } else if constexpr (std::is_same_v<T, std::string>) {
    d.type = SettingType::Text;
    d.get = [](const RenderSettings& s) -> SettingValue { return settingField<Field>(s); };
    d.set = [](RenderSettings& s, const SettingValue& v) {
      settingField<Field>(s) = std::get<std::string>(v);
    };
  } else if constexpr (std::is_same_v<T, float>) {
    d.type = SettingType::Radius;
    d.get = [](const RenderSettings& s) -> SettingValue { return double(settingField<Field>(s)); };
    // In float's range: parse() and readJson() keep it there.
    d.set = [](RenderSettings& s, const SettingValue& v) {
      settingField<Field>(s) = float(std::get<double>(v));
    };
  } else {
    static_assert(std::is_same_v<T, uint64_t>, "an integer setting takes its range");
    d.type = SettingType::Seed;
    d.get = [](const RenderSettings& s) -> SettingValue { return settingField<Field>(s); };
    d.set = [](RenderSettings& s, const SettingValue& v) {
      settingField<Field>(s) = std::get<uint64_t>(v);
    };
  }
  return d;
}
template <auto Field>
SettingDescription settingRow(std::string key, std::string owner, IntRange range,
                              std::string help) {
  using T = typename MemberPointer<decltype(Field)>::FieldType;
  static_assert(std::is_integral_v<T> && !std::is_same_v<T, uint64_t>, "a seed has no range");
  SettingDescription d;
  d.key = std::move(key);
  d.owner = std::move(owner);
  d.type = SettingType::Integer;
  d.range = range;
  d.help = std::move(help);
  d.get = [](const RenderSettings& s) -> SettingValue { return int64_t(settingField<Field>(s)); };
  d.set = [](RenderSettings& s, const SettingValue& v) {
    settingField<Field>(s) = T(std::get<int64_t>(v));
  };
  return d;
}

// The engine's own settings (owner "render"), in the order of the docs table.
const SettingDescriptions& engineSettingDescriptions();

}  // namespace gspm
