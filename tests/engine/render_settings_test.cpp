// The render settings' descriptions (engine/render_settings.cpp): the docs
// table is generated from them, the defaults a scene without "render" gets
// are RenderSettings', and the stats list every setting.
#include "engine/render_settings.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/scene_loader.hpp"

namespace gspm {
namespace {

const std::string kDocs = std::string(GSPM_SOURCE_DIR) + "/docs/settings.md";

// GSPM_UPDATE_DOCS=1 rewrites docs/settings.md from the descriptions.
TEST(RenderSettings, DocsTableIsTheDescriptions) {
  const std::string expected = renderSettingsMarkdown();
  if (const char* update = std::getenv("GSPM_UPDATE_DOCS"); update && std::string(update) == "1")
    std::ofstream(kDocs) << expected;
  std::ifstream in(kDocs);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), expected)
      << "docs/settings.md differs from the descriptions; GSPM_UPDATE_DOCS=1 on this test "
         "rewrites it";
}

TEST(RenderSettings, EveryKeyOnceAndItsDefaultWithinItsRange) {
  const RenderSettings defaults;
  std::set<std::string> keys;
  for (const SettingDescription& d : renderSettingDescriptions()) {
    EXPECT_TRUE(keys.insert(d.key).second) << d.key;
    EXPECT_EQ(findRenderSetting(d.key), &d);
    SettingValue v;
    const std::string text = d.text(d.get(defaults));
    EXPECT_EQ(d.parse(text, v), "") << d.key << " default " << text;
    EXPECT_EQ(v, d.get(defaults)) << d.key;
    EXPECT_FALSE(d.help.empty()) << d.key;
  }
  EXPECT_EQ(findRenderSetting("no_such_setting"), nullptr);
}

TEST(RenderSettings, StatsHoldEverySettingAsRead) {
  const Scene s = parseScene(R"({"camera": {"position": [0, 1, 5], "look_at": [0, 1, 0]},
      "render": {"integrator": "photon", "gather": "rays", "k": 9, "max_radius": 0.5,
                 "sampler": "stratified", "direct_light": "mis", "gathers_per_pixel": 2}})",
                             "inline.json", GSPM_SOURCE_DIR);
  EXPECT_EQ(s.settings.integrator, IntegratorKind::Photon);
  EXPECT_EQ(s.settings.gather, GatherMethod::Rays);
  EXPECT_EQ(s.settings.sampler, SamplerKind::Stratified);
  EXPECT_EQ(s.settings.directLight, DirectLightMode::Mis);
  EXPECT_EQ(s.settings.gathersPerPixel, 2);
  const nlohmann::json j = renderSettingsJson(s.settings);
  EXPECT_EQ(j.size(), renderSettingDescriptions().size());
  EXPECT_EQ(j["integrator"], "photon");
  EXPECT_EQ(j["gather"], "rays");
  EXPECT_EQ(j["indirect"], "photons");
  EXPECT_EQ(j["k"], 9);
  EXPECT_EQ(j["max_radius"], 0.5);
  EXPECT_EQ(j["samples"], "geodesic:145");
  EXPECT_EQ(j["sampler"], "stratified");
  EXPECT_EQ(j["direct_light"], "mis");
  EXPECT_EQ(j["gathers_per_pixel"], 2);
}

TEST(RenderSettings, EnumNamesRoundTrip) {
  for (const GatherMethod g : {GatherMethod::Projection, GatherMethod::Rays, GatherMethod::None})
    EXPECT_EQ(enumFromName<GatherMethod>(nameOf(g)), g);
  EXPECT_EQ(enumFromName<IndirectMode>("single-bounce"), IndirectMode::SingleBounce);
  EXPECT_EQ(enumFromName<IntegratorKind>("bogus"), std::nullopt);
  for (const SamplerKind k :
       {SamplerKind::Independent, SamplerKind::Stratified, SamplerKind::Sobol})
    EXPECT_EQ(enumFromName<SamplerKind>(nameOf(k)), k);
  EXPECT_EQ(enumFromName<DirectLightMode>("mis"), DirectLightMode::Mis);
  EXPECT_EQ(nameOf(DirectLightMode::Light), "light");
}

}  // namespace
}  // namespace gspm
