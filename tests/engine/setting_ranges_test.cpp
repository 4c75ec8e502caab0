// Issue 14: the scene file and the command line take the same range for each
// render setting (engine/setting_ranges.hpp), and refuse the same values with
// the same words: the JSON reader (through parseScene) against the
// command-line parser (parseIntSetting and friends, which apps/scene_flags.cpp
// runs on every flag's text).
#include "engine/setting_ranges.hpp"

#include <gtest/gtest.h>

#include <string>

#include "engine/error.hpp"
#include "engine/scene_loader.hpp"
#include "photon/render_settings_table.hpp"

namespace gspm {
namespace {

const char* kCamera = R"("camera": {"position": [0, 1, 5], "look_at": [0, 1, 0]})";

// The error of a scene whose "render" block is {key: value}, or "" if it loads.
std::string renderError(const std::string& key, const std::string& value) {
  try {
    parseScene(std::string("{") + kCamera + R"(, "render": {")" + key + "\": " + value + "}}",
               "inline.json", GSPM_SOURCE_DIR, renderSettingDescriptions());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

struct Knob {
  const char* key;
  IntRange range;
};

TEST(SettingRanges, IntegerKnobsAgreeBetweenSceneFileAndFlags) {
  for (const Knob& knob :
       {Knob{"spp", settings::kSpp}, Knob{"k", settings::kK}, Knob{"photons", settings::kPhotons},
        Knob{"caustic_photons", settings::kPhotons}}) {
    const IntRange r = knob.range;
    for (const int64_t ok : {r.lo, r.hi}) {
      int64_t v = -7;
      EXPECT_EQ(parseIntSetting(std::to_string(ok), r, v), "") << knob.key << " " << ok;
      EXPECT_EQ(v, ok);
      EXPECT_EQ(renderError(knob.key, std::to_string(ok)), "") << knob.key << " " << ok;
    }
    for (const int64_t bad : {r.lo - 1, r.hi + 1}) {
      const std::string text = std::to_string(bad);
      const std::string words = "must be in " + r.text() + ", got " + text;
      int64_t v = 0;
      EXPECT_EQ(parseIntSetting(text, r, v), words) << knob.key;
      const std::string json = renderError(knob.key, text);
      EXPECT_NE(json.find("/render/" + std::string(knob.key) + ": " + knob.key + " " + words),
                std::string::npos)
          << json;
    }
  }
  // The ranges the issue found apart: k was 1..INT_MAX in the file, 1..100000 on the line.
  EXPECT_NE(renderError("k", "2147483647").find("k must be in 1..100000"), std::string::npos);
  EXPECT_NE(renderError("photons", "1e18").find("photons must be in 0..17179869184"),
            std::string::npos);
  // Integral numbers such as 2e5 are integers in both.
  int64_t v = 0;
  EXPECT_EQ(parseIntSetting("2e5", settings::kPhotons, v), "");
  EXPECT_EQ(v, 200000);
  EXPECT_EQ(renderError("photons", "2e5"), "");
}

TEST(SettingRanges, FlagTextThatIsNoIntegerSaysSo) {
  int64_t v = 0;
  for (const char* text : {"abc", "", "1.5", " 5", "5 ", "0x10", "nan", "inf"})
    EXPECT_EQ(parseIntSetting(text, settings::kSpp, v),
              std::string("must be an integer in 1..1048576, got '") + text + "'")
        << text;
  EXPECT_EQ(parseIntSetting("99999999999999999999", settings::kSpp, v),
            "must be in 1..1048576, got 99999999999999999999");
}

TEST(SettingRanges, SeedIsAnyUint64InBoth) {
  uint64_t s = 0;
  EXPECT_EQ(parseSeedSetting("18446744073709551615", s), "");
  EXPECT_EQ(s, 18446744073709551615ull);
  EXPECT_EQ(renderError("seed", "18446744073709551615"), "");
  // -1 and 2^64 became 2^64-1 on the command line.
  EXPECT_EQ(parseSeedSetting("-1", s), "must be in 0..18446744073709551615, got -1");
  EXPECT_EQ(parseSeedSetting("18446744073709551616", s),
            "must be in 0..18446744073709551615, got 18446744073709551616");
  EXPECT_EQ(parseSeedSetting("x", s), "must be an integer in 0..18446744073709551615, got 'x'");
  EXPECT_NE(renderError("seed", "-1").find("/render/seed: seed must be in 0..18446744073709551615"),
            std::string::npos);
  EXPECT_NE(renderError("seed", "18446744073709551616")
                .find("/render/seed: seed must be in 0..18446744073709551615"),
            std::string::npos);
}

TEST(SettingRanges, MaxRadiusIsZeroOrAPositiveFloatInBoth) {
  const std::string range = "0 (automatic) or in [1.17549435e-38, 3.40282347e+38]";
  double r = 0.0;
  for (const char* ok : {"0", "1e-37", "0.25", "3e38"}) {
    EXPECT_EQ(parseMaxRadiusSetting(ok, r), "") << ok;
    EXPECT_EQ(renderError("max_radius", ok), "") << ok;
  }
  // nan, 1e-46 (0 in float) and 1e-300 became the automatic radius.
  EXPECT_EQ(parseMaxRadiusSetting("nan", r), "must be a number, " + range + ", got 'nan'");
  for (const char* bad : {"1e-46", "1e-300", "1e-400", "-1", "1e39"}) {
    EXPECT_EQ(parseMaxRadiusSetting(bad, r), "must be " + range + ", got " + bad) << bad;
  }
  for (const char* bad : {"1e-46", "1e-300", "-1", "1e+39"}) {
    const std::string e = renderError("max_radius", bad);
    EXPECT_NE(e.find("/render/max_radius: max_radius must be " + range + ", got " + bad),
              std::string::npos)
        << e;
  }
}

}  // namespace
}  // namespace gspm
