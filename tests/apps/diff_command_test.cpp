// gspm diff as a user runs it: the table, the JSON's keys and values on
// images with a known difference, the emitter mask with --scene, the
// difference PNG; bad input is one line naming the file, exit code 2 and no
// output file. Also render --reference, which scores through the same code.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "engine/image_io.hpp"
#include "tests/support/run_gspm.hpp"
#include "tests/support/scratch_folder.hpp"

namespace gspm {
namespace {

namespace fs = std::filesystem;

using test::CommandRun;
using test::lineCount;
using test::slurp;
constexpr auto& gspm = test::runGspm;

// Inputs go in in/, outputs in out/, so "no output" is "out/ is empty".
class DiffCommand : public test::ScratchFolderTest {
 protected:
  DiffCommand() : ScratchFolderTest("gspm-diff-", {"in"}) {}
  std::string in(const std::string& name) const { return (root_ / "in" / name).string(); }
  bool noOutput() const { return outIsEmpty(); }
  std::string writeConstant(const std::string& name, int w, int h, float v) {
    Image img(w, h);
    for (Color& c : img.pixels) c = Color(v);
    writeExr(in(name), img, {});
    return in(name);
  }
};

TEST_F(DiffCommand, ConstantOffsetInTableAndJson) {
  const std::string a = writeConstant("a.exr", 24, 16, 0.75f);
  const std::string b = writeConstant("b.exr", 24, 16, 0.5f);
  const CommandRun r = gspm("diff " + a + " " + b + " --json " + out("m.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("rmse"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.25"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("without pixels that see a light"), std::string::npos)
      << "no masked column without --scene";
  const auto j = nlohmann::json::parse(slurp(out("m.json")));
  for (const char* key : {"rmse", "rel_mse", "rel_mse_epsilon", "mae", "max_error", "max_error_x",
                          "max_error_y", "mean_rel_diff", "pixels", "masked", "masked_pixels",
                          "image", "reference", "width", "height", "mask"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["rmse"], 0.25);
  EXPECT_EQ(j["mae"], 0.25);
  EXPECT_EQ(j["rel_mse_epsilon"], 0.01);
  EXPECT_NEAR(j["rel_mse"].get<double>(), 0.0625 / 0.26, 1e-12);
  EXPECT_EQ(j["pixels"], 24 * 16);
  EXPECT_EQ(j["width"], 24);
  EXPECT_EQ(j["masked_pixels"], 0);
  EXPECT_EQ(j["mask"], "none");
  EXPECT_FALSE(fs::exists(out("m.png"))) << "no image without -o";
}

TEST_F(DiffCommand, SceneMasksTheLightAndOutputWritesThePng) {
  // A 64x64 image wrong only where the Cornell box's light is (top centre).
  Image ref(64, 64), img(64, 64);
  for (Color& c : ref.pixels) c = Color(0.5f);
  img = ref;
  img.at(32, 9) = Color(20.0f);
  img.at(5, 40) = Color(0.625f);
  writeExr(in("a.exr"), img, {});
  writeExr(in("b.exr"), ref, {});
  const CommandRun r =
      gspm("diff " + in("a.exr") + " " + in("b.exr") + " --scene scenes/cornell-box.json -o " +
           out("d.png") + " --json " + out("m.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("without pixels that see a light"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(32, 9)"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(slurp(out("m.json")));
  EXPECT_EQ(j["max_error_x"], 32);
  EXPECT_EQ(j["max_error_y"], 9);
  EXPECT_GT(j["masked_pixels"].get<int>(), 0);
  EXPECT_LT(j["masked_pixels"].get<int>(), 64 * 64 / 20);
  EXPECT_EQ(j["masked"]["max_error_x"], 5) << "the light's pixel is left out";
  EXPECT_EQ(j["masked"]["max_error_y"], 40);
  EXPECT_DOUBLE_EQ(j["masked"]["max_error"].get<double>(), 0.125);
  EXPECT_EQ(j["masked"]["pixels"].get<int>() + j["masked_pixels"].get<int>(), 64 * 64);
  EXPECT_EQ(j["scene"], "scenes/cornell-box.json");
  EXPECT_EQ(j["difference_image"]["scale"], "log");
  EXPECT_EQ(j["difference_image"]["high"].get<double>(), j["max_error"].get<double>());
  const Image png = readImage(out("d.png"));
  EXPECT_EQ(png.width, 64 + 80) << "the picture and the colour bar's strip";
  EXPECT_EQ(png.height, 64);
}

TEST_F(DiffCommand, BadInputIsOneLineNamingTheFileExitTwoNoOutput) {
  const std::string good = writeConstant("good.exr", 8, 8, 0.5f);
  const std::string small = writeConstant("small.exr", 8, 6, 0.5f);
  Image nan(8, 8);
  nan.at(3, 5).r = std::numeric_limits<float>::quiet_NaN();
  writeExr(in("nan.exr"), nan, {});
  std::ofstream(in("text.exr")) << "not an image\n";
  const std::string outputs = " -o " + out("d.png") + " --json " + out("m.json");
  const std::pair<std::string, std::vector<std::string>> cases[] = {
      {"diff " + in("missing.exr") + " " + good + outputs, {"missing.exr"}},
      {"diff " + in("text.exr") + " " + good + outputs, {"text.exr"}},
      {"diff " + good + " " + small + outputs, {"good.exr", "8x8", "small.exr", "8x6"}},
      {"diff " + in("nan.exr") + " " + good + outputs, {"nan.exr", "(3, 5)", "NaN"}},
      {"diff " + good + " " + in("nan.exr") + outputs, {"nan.exr", "(3, 5)"}},
      {"diff " + good + " " + good + " -o " + out("d.jpg"), {"-o", ".png"}},
      {"diff " + good + " " + good + " --json /no/such/dir/m.json", {"--json", "/no/such/dir"}},
      {"diff " + good + " " + good + " --scene tests/data/bad-syntax.json" + outputs,
       {"bad-syntax.json"}},
      {"diff " + good + " " + good + " --scale cubic" + outputs, {"--scale"}},
  };
  for (const auto& [args, parts] : cases) {
    const CommandRun r = gspm(args);
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << args << "\n" << r.err;
    for (const std::string& part : parts)
      EXPECT_NE(r.err.find(part), std::string::npos) << "'" << part << "' in: " << r.err;
    EXPECT_TRUE(r.out.empty()) << args << "\n" << r.out;
    EXPECT_TRUE(noOutput()) << args << ": no output file on bad input";
  }
}

TEST(DiffCommandHelp, ExplainsEveryFlag) {
  const CommandRun r = gspm("diff --help");
  EXPECT_EQ(r.exitCode, 0);
  for (const char* flag : {"--json", "--output", "--scene", "--scale", "--scale-max", "--decades",
                           "reference", "rel_mse_epsilon"})
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
  EXPECT_NE(gspm("--help").out.find("diff"), std::string::npos);
}

// render --reference scores through the same function as gspm diff --scene:
// its "error" has the old keys and the new ones, with diff's values.
TEST_F(DiffCommand, RenderReferenceScoresAsDiffDoes) {
  const std::string common = "render scenes/cornell-box.json --spp 2 --resolution 40x32 -q";
  ASSERT_EQ(gspm(common + " --integrator path -o " + in("ref.exr")).exitCode, 0);
  const CommandRun r = gspm(common + " --integrator photon --photons 20000 -o " + out("pm.exr") +
                            " --reference " + in("ref.exr") + " --stats " + out("s.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto e = nlohmann::json::parse(slurp(out("s.json")))["error"];
  for (const char* key : {"reference", "rmse", "rel_mse", "mean_rel_diff", "rel_mse_epsilon", "mae",
                          "max_error", "max_error_x", "max_error_y", "masked", "masked_pixels"})
    EXPECT_TRUE(e.contains(key)) << key;
  ASSERT_EQ(gspm("diff " + out("pm.exr") + " " + in("ref.exr") +
                 " --scene scenes/cornell-box.json --json " + in("d.json"))
                .exitCode,
            0);
  const auto d = nlohmann::json::parse(slurp(in("d.json")));
  for (const char* key :
       {"rmse", "rel_mse", "mae", "max_error", "max_error_x", "mean_rel_diff", "masked_pixels"})
    EXPECT_EQ(e[key], d[key]) << key;
  EXPECT_EQ(e["masked"], d["masked"]);
  EXPECT_GT(e["masked_pixels"].get<int>(), 0);
  EXPECT_LT(e["masked"]["rmse"].get<double>(), e["rmse"].get<double>())
      << "the light's edges hold the largest errors";
}

TEST_F(DiffCommand, RenderRefusesANonFiniteReferenceBeforeRendering) {
  Image nan(40, 32);
  nan.at(1, 2).g = std::numeric_limits<float>::infinity();
  writeExr(in("ref.exr"), nan, {});
  const CommandRun r = gspm("render scenes/cornell-box.json --spp 1 --resolution 40x32 -q -o " +
                            out("x.exr") + " --reference " + in("ref.exr"));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("(1, 2)"), std::string::npos) << r.err;
  EXPECT_TRUE(noOutput());
}

}  // namespace
}  // namespace gspm
