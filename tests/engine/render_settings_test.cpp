// The engine's render settings (engine/render_settings.cpp): its own
// descriptions, the parts' structs it holds without knowing them, and a
// loader given only the engine's keys refusing the others. The composed
// table is tested in tests/photon/render_settings_table_test.cpp.
#include "engine/render_settings.hpp"

#include <gtest/gtest.h>

#include <utility>

#include "engine/error.hpp"
#include "engine/scene_loader.hpp"
#include "tests/support/setting_descriptions.hpp"

namespace gspm {
namespace {

TEST(EngineSettings, EveryKeyOnceAndItsDefaultWithinItsRange) {
  test::expectWellFormed(engineSettingDescriptions(), "render");
}

// A part's struct, as gather/ and photon/ keep theirs.
struct ProbePart {
  int knob = 5;
};

TEST(EngineSettings, APartReadsItsDefaultsUntilWrittenAndTravelsWithACopy) {
  RenderSettings s;
  const RenderSettings& unwritten = s;
  EXPECT_EQ(unwritten.parts.get<ProbePart>().knob, 5);
  s.parts.get<ProbePart>().knob = 9;
  const RenderSettings copy = s;
  EXPECT_EQ(copy.parts.get<ProbePart>().knob, 9);
  s.parts.get<ProbePart>().knob = 1;
  EXPECT_EQ(copy.parts.get<ProbePart>().knob, 9);
}

template <int N>
struct NumberedPart {
  int knob = N;
};
template <int... N>
void addParts(RenderSettings& s, std::integer_sequence<int, N...>) {
  (s.parts.get<NumberedPart<N>>(), ...);
}

TEST(EngineSettings, AReferenceToAPartOutlivesAddingOthers) {
  RenderSettings s;
  ProbePart& probe = s.parts.get<ProbePart>();
  addParts(s, std::make_integer_sequence<int, 64>());
  probe.knob = 8;
  EXPECT_EQ(std::as_const(s).parts.get<ProbePart>().knob, 8);
  EXPECT_EQ(std::as_const(s).parts.get<NumberedPart<63>>().knob, 63);
}

TEST(EngineSettings, ARowOfAPartsFieldSetsThatPart) {
  const SettingDescription d =
      settingRow<&ProbePart::knob>("knob", "probe", IntRange{0, 10}, "a probe");
  RenderSettings s;
  EXPECT_EQ(d.get(s), SettingValue(int64_t(5)));
  d.set(s, int64_t(7));
  EXPECT_EQ(s.parts.get<ProbePart>().knob, 7);
  EXPECT_EQ(d.flag(), "--knob");
  EXPECT_EQ(d.rangeText(), "0..10");
}

// The engine knows only its own keys: the others' come with the list the
// caller gives (photon/render_settings_table.hpp composes every part's).
TEST(EngineSettings, TheLoaderRefusesKeysItIsNotGiven) {
  const std::string json = R"({"camera": {"position": [0, 1, 5], "look_at": [0, 1, 0]},
      "render": {"spp": 2, "photons": 10}})";
  try {
    parseScene(json, "inline.json", GSPM_SOURCE_DIR, engineSettingDescriptions());
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("photons"), std::string::npos) << e.what();
  }
  const std::string ok = R"({"camera": {"position": [0, 1, 5], "look_at": [0, 1, 0]},
      "render": {"spp": 2, "sampler": "stratified", "direct_light": "mis"}})";
  const Scene s = parseScene(ok, "inline.json", GSPM_SOURCE_DIR, engineSettingDescriptions());
  EXPECT_EQ(s.settings.spp, 2);
  EXPECT_EQ(s.settings.sampler, SamplerKind::Stratified);
  EXPECT_EQ(s.settings.directLight, DirectLightMode::Mis);
}

TEST(EngineSettings, EnumNamesRoundTrip) {
  EXPECT_EQ(enumFromName<IntegratorKind>("bogus"), std::nullopt);
  for (const SamplerKind k :
       {SamplerKind::Independent, SamplerKind::Stratified, SamplerKind::Sobol})
    EXPECT_EQ(enumFromName<SamplerKind>(nameOf(k)), k);
  EXPECT_EQ(enumFromName<DirectLightMode>("mis"), DirectLightMode::Mis);
  EXPECT_EQ(nameOf(DirectLightMode::Light), "light");
}

}  // namespace
}  // namespace gspm
