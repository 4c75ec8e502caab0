#include "engine/render_settings.hpp"

#include "engine/error.hpp"
#include "engine/json_reader.hpp"

namespace gspm {

namespace {

SettingDescriptions makeEngineDescriptions() {
  SettingDescriptions all;
  SettingDescription integrator = settingRow<&RenderSettings::integrator>(
      "integrator", "render", "path (reference path tracer) or photon");
  integrator.renderOnly = true;
  all.push_back(integrator);
  all.push_back(
      settingRow<&RenderSettings::spp>("spp", "render", settings::kSpp, "samples per pixel"));
  all.push_back(settingRow<&RenderSettings::seed>(
      "seed", "render", "random seed; the same seed gives the same results for any --threads"));
  all.push_back(settingRow<&RenderSettings::sampler>(
      "sampler", "render",
      "camera-path random numbers: sobol (Owen-scrambled, default), stratified or independent "
      "(docs/quality.md)"));
  all.push_back(settingRow<&RenderSettings::directLight>(
      "direct_light", "render",
      "direct light: light (light samples, default) or mis (light and BSDF samples, power "
      "heuristic)"));
  all.push_back(settingRow<&RenderSettings::maxDepth>(
      "max_depth", "render", settings::kMaxDepth,
      "longest path in bounces (Russian roulette ends most paths earlier)"));
  all.push_back(settingRow<&RenderSettings::gathersPerPixel>(
      "gathers_per_pixel", "render", settings::kGathersPerPixel,
      "final gathers per pixel: the first G samples gather, weighted spp/G (0 = every sample; "
      "above spp means spp)"));
  return all;
}

std::string joined(const std::vector<std::string_view>& names) {
  std::string s;
  for (const std::string_view n : names) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

}  // namespace

std::string SettingDescription::flag() const {
  std::string f = "--" + key;
  for (char& c : f)
    if (c == '_') c = '-';
  return f;
}

std::string SettingDescription::rangeText() const {
  switch (type) {
    case SettingType::Integer:
      return range.text();
    case SettingType::Seed:
      return settings::seedRangeText();
    case SettingType::Radius:
      return settings::maxRadiusRangeText();
    case SettingType::Choice:
      return "one of " + joined(choices);
    case SettingType::Text:
      break;
  }
  return "non-empty";
}

std::string SettingDescription::text(const SettingValue& v) const {
  if (const auto* i = std::get_if<int64_t>(&v)) return std::to_string(*i);
  if (const auto* u = std::get_if<uint64_t>(&v)) return std::to_string(*u);
  if (const auto* d = std::get_if<double>(&v)) return formatNumber(*d);
  return std::get<std::string>(v);
}

nlohmann::json SettingDescription::toJson(const SettingValue& v) const {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}

std::string SettingDescription::parse(const std::string& text, SettingValue& out) const {
  switch (type) {
    case SettingType::Integer: {
      int64_t v = 0;
      std::string error = parseIntSetting(text, range, v);
      out = v;
      return error;
    }
    case SettingType::Seed: {
      uint64_t v = 0;
      std::string error = parseSeedSetting(text, v);
      out = v;
      return error;
    }
    case SettingType::Radius: {
      double v = 0.0;
      std::string error = parseMaxRadiusSetting(text, v);
      out = v;
      return error;
    }
    case SettingType::Choice:
      out = text;
      for (const std::string_view c : choices)
        if (c == text) return "";
      return "must be " + rangeText() + ", got '" + text + "'";
    case SettingType::Text:
      out = text;
      return text.empty() ? "must not be empty" : "";
  }
  return "";
}

void SettingDescription::readJson(JsonObject& render, RenderSettings& s) const {
  const std::optional<JsonValue> v = render.find(key);
  if (!v) return;
  switch (type) {
    case SettingType::Integer:
      set(s, v->asInt(range.lo, range.hi));
      return;
    case SettingType::Seed:
      set(s, v->asUint64());
      return;
    case SettingType::Radius: {
      const double radius = v->asNumber();
      if (!settings::maxRadiusAllowed(radius))
        v->fail(key + " must be " + rangeText() + ", got " + formatNumber(radius));
      set(s, radius);
      return;
    }
    case SettingType::Choice:
      set(s, v->asEnum(choices));
      return;
    case SettingType::Text: {
      const std::string text = v->asString();
      if (text.empty()) v->fail(key + " must not be empty");
      set(s, text);
      return;
    }
  }
}

const SettingDescriptions& engineSettingDescriptions() {
  static const SettingDescriptions all = makeEngineDescriptions();
  return all;
}

}  // namespace gspm
