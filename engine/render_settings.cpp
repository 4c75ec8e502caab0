#include "engine/render_settings.hpp"

#include <type_traits>

#include "engine/error.hpp"
#include "engine/json_reader.hpp"

namespace gspm {

namespace {

template <auto Field>
using FieldType = std::remove_reference_t<decltype(std::declval<RenderSettings&>().*Field)>;

template <auto Field>
SettingDescription integer(std::string key, std::string owner, IntRange range, std::string help) {
  SettingDescription d{std::move(key), std::move(owner), SettingType::Integer, range, {},
                       std::move(help)};
  d.get = [](const RenderSettings& s) -> SettingValue { return int64_t(s.*Field); };
  d.set = [](RenderSettings& s, const SettingValue& v) {
    s.*Field = FieldType<Field>(std::get<int64_t>(v));
  };
  return d;
}

template <auto Field>
SettingDescription choice(std::string key, std::string owner, std::string help) {
  using E = FieldType<Field>;
  SettingDescription d{std::move(key), std::move(owner), SettingType::Choice, {}, {},
                       std::move(help)};
  d.choices.assign(EnumNames<E>::names.begin(), EnumNames<E>::names.end());
  d.get = [](const RenderSettings& s) -> SettingValue { return nameOf(s.*Field); };
  d.set = [](RenderSettings& s, const SettingValue& v) {
    s.*Field = *enumFromName<E>(std::get<std::string>(v));
  };
  return d;
}

std::vector<SettingDescription> makeDescriptions() {
  std::vector<SettingDescription> all;
  SettingDescription integrator = choice<&RenderSettings::integrator>(
      "integrator", "render", "path (reference path tracer) or photon");
  integrator.renderOnly = true;
  all.push_back(integrator);
  all.push_back(
      integer<&RenderSettings::spp>("spp", "render", settings::kSpp, "samples per pixel"));
  {
    SettingDescription d{
        "seed", "render", SettingType::Seed,
        {},     {},       "random seed; the same seed gives the same results for any --threads"};
    d.get = [](const RenderSettings& s) -> SettingValue { return s.seed; };
    d.set = [](RenderSettings& s, const SettingValue& v) { s.seed = std::get<uint64_t>(v); };
    all.push_back(d);
  }
  all.push_back(choice<&RenderSettings::sampler>(
      "sampler", "render",
      "camera-path random numbers: sobol (Owen-scrambled, default), stratified or independent "
      "(docs/quality.md)"));
  all.push_back(choice<&RenderSettings::directLight>(
      "direct_light", "render",
      "direct light: light (light samples, default) or mis (light and BSDF samples, power "
      "heuristic)"));
  all.push_back(integer<&RenderSettings::maxDepth>(
      "max_depth", "render", settings::kMaxDepth,
      "longest path in bounces (Russian roulette ends most paths earlier)"));
  all.push_back(choice<&RenderSettings::indirect>(
      "indirect", "photon",
      "photon integrator's indirect light: photons, single-bounce (gather direct light at the "
      "hits, no photon pass) or none (direct + caustics only)"));
  all.push_back(choice<&RenderSettings::gather>(
      "gather", "gather",
      "final gather: projection (gradient space, default), rays (Embree, same directions) or "
      "none (read the global photon map directly)"));
  {
    SettingDescription d{"samples",
                         "gather",
                         SettingType::Text,
                         {},
                         {},
                         "gather sample set, e.g. geodesic:2113 or geodesic:n=33 (checked by "
                         "the sample-set factory)"};
    d.get = [](const RenderSettings& s) -> SettingValue { return s.samples; };
    d.set = [](RenderSettings& s, const SettingValue& v) { s.samples = std::get<std::string>(v); };
    all.push_back(d);
  }
  all.push_back(integer<&RenderSettings::gathersPerPixel>(
      "gathers_per_pixel", "render", settings::kGathersPerPixel,
      "final gathers per pixel: the first G samples gather, weighted spp/G (0 = every sample; "
      "above spp means spp)"));
  all.push_back(integer<&RenderSettings::photons>("photons", "photon", settings::kPhotons,
                                                  "photons emitted for the global map"));
  all.push_back(integer<&RenderSettings::causticPhotons>(
      "caustic_photons", "photon", settings::kPhotons, "photons emitted for the caustic map"));
  all.push_back(integer<&RenderSettings::k>("k", "photon", settings::kK,
                                            "photons per density estimate (k nearest)"));
  {
    SettingDescription d{"max_radius",
                         "photon",
                         SettingType::Radius,
                         {},
                         {},
                         "largest photon search radius in scene units (0 = 5% of the scene's "
                         "diagonal)"};
    d.get = [](const RenderSettings& s) -> SettingValue { return double(s.maxRadius); };
    // In float's range: parse() and readJson() keep it there.
    d.set = [](RenderSettings& s, const SettingValue& v) {
      s.maxRadius = float(std::get<double>(v));
    };
    all.push_back(d);
  }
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

const std::vector<SettingDescription>& renderSettingDescriptions() {
  static const std::vector<SettingDescription> all = makeDescriptions();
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
      "Generated from `engine/render_settings.cpp` (`renderSettingDescriptions()`); the test\n"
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
