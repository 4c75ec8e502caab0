// Issue 15 item 1: every render setting has one description (beside the
// struct of the part that reads it: engine/render_settings.cpp,
// gather/gather_settings.cpp, photon/photon_render_settings.cpp; all of them
// in photon/render_settings_table.cpp), and the scene file and the command line take
// the same values for it. For each knob the test derives the edge values
// from the description (min - 1, min, max, max + 1; each choice and a wrong
// one) and sets each both ways: through a scene file's "render" block, and
// through gspm's own flags (apps/scene_flags.cpp, parsed by CLI11 as gspm
// parses them) over a scene that does not set it. Both must accept the same
// values, give the same value, and refuse the same ones with one line naming
// the file and the JSON path, or the flag.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cfloat>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "apps/scene_flags.hpp"
#include "engine/error.hpp"
#include "engine/render_settings.hpp"
#include "photon/render_settings_table.hpp"

namespace gspm {
namespace {

namespace fs = std::filesystem;

struct Probe {
  std::string text;  // as on the command line
  bool ok;
};

std::string exact(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// The values at and just outside the description's range.
std::vector<Probe> probes(const SettingDescription& d) {
  switch (d.type) {
    case SettingType::Integer:
      return {{std::to_string(d.range.lo - 1), false},
              {std::to_string(d.range.lo), true},
              {std::to_string(d.range.hi), true},
              {std::to_string(d.range.hi + 1), false}};
    case SettingType::Seed:
      return {{"-1", false},
              {"0", true},
              {"18446744073709551615", true},
              {"18446744073709551616", false}};
    case SettingType::Radius:
      // {0} and [FLT_MIN, FLT_MAX]: below each piece, at its ends, above.
      return {{"-1", false},
              {"0", true},
              {exact(double(FLT_MIN) / 2.0), false},
              {exact(double(FLT_MIN)), true},
              {exact(double(FLT_MAX)), true},
              {exact(double(FLT_MAX) * 1.0000001), false}};
    case SettingType::Choice: {
      std::vector<Probe> out;
      for (const std::string_view c : d.choices) out.push_back({std::string(c), true});
      out.push_back({"bogus", false});
      return out;
    }
    case SettingType::Text:
      // The sample-set spec: the factory's check runs both ways.
      return {{"geodesic:145", true}, {"geodesic:150", false}, {"", false}};
  }
  return {};
}

class SettingsBothWays : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gspm-settings-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A one-quad scene whose "render" block is `render` (JSON text).
  std::string writeScene(const std::string& name, const std::string& render) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << R"({"camera": {"position": [0, 1, 5], "look_at": [0, 1, 0]},
  "render": {)" << render
                     << R"(},
  "materials": {"white": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
  "shapes": [{"type": "quad", "material": "white",
              "vertices": [[-1, 0, -1], [1, 0, -1], [1, 0, 1], [-1, 0, 1]]}]})";
    return p.string();
  }

  fs::path dir_;
};

std::string jsonLiteral(const SettingDescription& d, const std::string& text) {
  return d.type == SettingType::Choice || d.type == SettingType::Text ? "\"" + text + "\"" : text;
}

TEST_F(SettingsBothWays, EveryKnobTakesTheSameRangeFromTheSceneFileAndTheFlags) {
  const std::string plain = writeScene("plain.json", "");
  int checked = 0;
  for (const SettingDescription& d : renderSettingDescriptions()) {
    for (const Probe& probe : probes(d)) {
      SCOPED_TRACE(d.key + " = '" + probe.text + "'");
      // The scene file.
      const std::string file =
          writeScene(d.key + ".json", "\"" + d.key + "\": " + jsonLiteral(d, probe.text));
      std::optional<SettingValue> fromJson;
      try {
        const Scene s = app::loadSceneWithFlags(file, app::SceneFlags{});
        fromJson = d.get(s.settings);
      } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(file), std::string::npos) << what;
        EXPECT_NE(what.find("/render/" + d.key + ": "), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      }
      // The flag, parsed as gspm parses it.
      std::optional<SettingValue> fromFlag;
      {
        CLI::App cli;
        app::SceneFlags flags;
        app::addSceneFlags(cli, flags, /*renderOnly=*/true);
        std::vector<std::string> args = {probe.text, d.flag()};  // CLI11 reads them back to front
        try {
          cli.parse(args);
          const Scene s = app::loadSceneWithFlags(plain, flags);
          fromFlag = d.get(s.settings);
        } catch (const CLI::ParseError& e) {
          const std::string what = e.what();
          EXPECT_EQ(what.rfind(d.flag() + ": ", 0), 0u) << what;
          EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        } catch (const InputError& e) {
          const std::string what = e.what();
          EXPECT_EQ(what.rfind(d.flag() + ": ", 0), 0u) << what;
          EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        }
      }
      EXPECT_EQ(fromJson.has_value(), probe.ok);
      EXPECT_EQ(fromFlag.has_value(), probe.ok);
      if (fromJson && fromFlag) {
        EXPECT_EQ(*fromJson, *fromFlag);
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 3 * int(renderSettingDescriptions().size()));
}

// Every setting has a flag of its own name, and commands that choose their
// own integrator leave --integrator out.
TEST(SettingsFlags, OneFlagPerSettingFromItsDescription) {
  for (const bool renderOnly : {true, false}) {
    CLI::App cli;
    app::SceneFlags flags;
    app::addSceneFlags(cli, flags, renderOnly);
    for (const SettingDescription& d : renderSettingDescriptions()) {
      const bool expected = renderOnly || !d.renderOnly;
      EXPECT_EQ(cli.get_option_no_throw(d.flag()) != nullptr, expected) << d.flag();
    }
  }
}

}  // namespace
}  // namespace gspm
