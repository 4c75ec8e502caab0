// Every part's render settings composed (photon/render_settings_table.cpp):
// the docs table is generated from them, the list is the parts' lists, and
// the stats list every setting as read.
#include "photon/render_settings_table.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/scene_loader.hpp"
#include "gather/gather_settings.hpp"
#include "photon/photon_render_settings.hpp"
#include "tests/support/setting_descriptions.hpp"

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
  test::expectWellFormed(renderSettingDescriptions());
  for (const SettingDescription& d : renderSettingDescriptions())
    EXPECT_EQ(findRenderSetting(d.key), &d);
  EXPECT_EQ(findRenderSetting("no_such_setting"), nullptr);
}

TEST(RenderSettings, EachPartsListIsWellFormedAndNamesItsPart) {
  test::expectWellFormed(engineSettingDescriptions(), "render");
  test::expectWellFormed(gatherSettingDescriptions(), "gather");
  test::expectWellFormed(photonSettingDescriptions(), "photon");
}

// Each part's rows, each once, in its own order: the table only interleaves them.
TEST(RenderSettings, TheTableIsEveryPartsRows) {
  const SettingDescriptions* parts[] = {&engineSettingDescriptions(), &gatherSettingDescriptions(),
                                        &photonSettingDescriptions()};
  size_t rows = 0;
  for (const SettingDescriptions* part : parts) {
    size_t last = 0;
    for (const SettingDescription& d : *part) {
      const SettingDescription* inTable = findRenderSetting(d.key);
      ASSERT_NE(inTable, nullptr) << d.key;
      EXPECT_EQ(inTable->owner, d.owner) << d.key;
      const size_t at = size_t(inTable - renderSettingDescriptions().data());
      EXPECT_GE(at, last) << d.key;
      last = at;
    }
    rows += part->size();
  }
  EXPECT_EQ(renderSettingDescriptions().size(), rows);
}

TEST(RenderSettings, StatsHoldEverySettingAsRead) {
  const Scene s = parseScene(R"({"camera": {"position": [0, 1, 5], "look_at": [0, 1, 0]},
      "render": {"integrator": "photon", "gather": "rays", "k": 9, "max_radius": 0.5,
                 "sampler": "stratified", "direct_light": "mis", "gathers_per_pixel": 2}})",
                             "inline.json", GSPM_SOURCE_DIR, renderSettingDescriptions());
  EXPECT_EQ(s.settings.integrator, IntegratorKind::Photon);
  EXPECT_EQ(s.settings.parts.get<GatherSettings>().method, GatherMethod::Rays);
  EXPECT_EQ(s.settings.parts.get<PhotonRenderSettings>().k, 9);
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

}  // namespace
}  // namespace gspm
