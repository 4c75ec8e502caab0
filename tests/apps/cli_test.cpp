// The gspm command line as a user meets it: bad input gives one line and exit
// code 2 with no output file; a render writes EXR, PNG and stats; the image
// does not depend on --threads; --help explains every flag.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "engine/film.hpp"
#include "engine/image_io.hpp"
#include "tests/support/run_gspm.hpp"
#include "tests/support/scratch_folder.hpp"
#include "tests/support/spawn_gspm.hpp"
#include "verify/image_metrics.hpp"

namespace gspm {
namespace {

namespace fs = std::filesystem;

using test::CommandRun;
using test::lineCount;
using test::slurp;
constexpr auto& gspm = test::runGspm;

fs::path scratch(const std::string& name) {
  return test::freshFolder("gspm-cli-out-" + name);
}

class BadInput : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(BadInput, OneLineNamingFileAndFieldExitTwoNoOutput) {
  const auto [file, field] = GetParam();
  const fs::path d = scratch("bad");
  const CommandRun r = gspm(std::string("render tests/data/") + file + " --quiet -o " +
                            (d / "x.exr").string() + " --stats " + (d / "s.json").string());
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << "names the file: " << r.err;
  EXPECT_NE(r.err.find(field), std::string::npos) << "names the field '" << field << "': " << r.err;
  EXPECT_TRUE(fs::is_empty(d)) << "no output file on bad input";
}

INSTANTIATE_TEST_SUITE_P(SceneFiles, BadInput,
                         ::testing::Values(std::pair{"bad-syntax.json", "syntax"},
                                           std::pair{"bad-misspelled-key.json", "unknown key"},
                                           std::pair{"bad-missing-mesh.json", "/file"},
                                           std::pair{"bad-nan-obj.json", "nan-vertex.obj"},
                                           std::pair{"bad-inf-number.json", "finite"},
                                           std::pair{"bad-albedo-range.json", "/albedo"},
                                           std::pair{"bad-no-camera.json", "/camera"},
                                           std::pair{"bad-unknown-material.json", "/material"},
                                           std::pair{"bad-enum.json", "one of"},
                                           std::pair{"bad-gltf-missing-bin.json",
                                                     "missing-bin.gltf: cannot read glTF: GLTF: "
                                                     "could not open referenced file "
                                                     "\"no-such.bin\""},
                                           std::pair{"bad-ply-short.json",
                                                     "short.ply: PLY data has 3 lines, the header "
                                                     "declares 4 elements"},
                                           std::pair{"bad-missing-texture.json",
                                                     "no-such-texture.png: texture: cannot read "
                                                     "image"},
                                           std::pair{"bad-duplicate-key.json",
                                                     ":6: /render/spp: duplicate key 'spp' (first "
                                                     "at line 4): a key may appear once per "
                                                     "object"},
                                           std::pair{"bad-max-radius.json",
                                                     ":5: /render/max_radius: max_radius must be 0 "
                                                     "(automatic) or in [1.17549435e-38, "
                                                     "3.40282347e+38], got 1e-300"}),
                         test::FileStemName());

TEST(Cli, BadFlagValuesExitTwo) {
  EXPECT_EQ(gspm("render scenes/cornell-box.json --resolution 12by5 -q").exitCode, 2);
  EXPECT_EQ(gspm("render scenes/cornell-box.json --spp 0 -q").exitCode, 2);
  EXPECT_EQ(gspm("render scenes/cornell-box.json -o /no/such/dir/x.exr -q").exitCode, 2);
  EXPECT_EQ(gspm("render no-such-scene.json -q").exitCode, 2);
  EXPECT_EQ(gspm("render scenes/cornell-box.json --bogus-flag").exitCode, 2);
}

// Issue 14: --samples geodesic:2147483647 hung at 100% CPU; every sample-set
// number is range-checked first, and the message says the range.
TEST(Cli, SampleSetCountOutOfRangeExitsTwoAtOnce) {
  const fs::path d = scratch("samples-range");
  const CommandRun r = gspm(
      "render scenes/cornell-box.json --integrator photon --photons 1000 --resolution 8x8 "
      "--spp 1 -q --samples geodesic:2147483647 -o " +
      (d / "x.exr").string());
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("sample set \"geodesic:2147483647\": sample count must be in 5..1998001"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::is_empty(d)) << "no output file on bad input";
}

// Issue 14: geodesic:n=369 and above (documented as allowed) and `gspm
// tables --dome-shape 100` ended in an internal error, exit 1. They work;
// a shape beyond the real range is refused with it.
TEST(Cli, WholeDomeRangeWorks) {
  const fs::path d = scratch("dome-range");
  const CommandRun r = gspm(
      "render scenes/cornell-box.json --integrator photon --photons 1000 --resolution 8x8 "
      "--spp 1 -q --samples geodesic:n=369 -o " +
      (d / "x.exr").string());
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / "x.exr"));
  const CommandRun t = gspm("tables --dome-shape 100 --table 1 --resolution 4");
  EXPECT_EQ(t.exitCode, 0) << t.err;
  EXPECT_NE(t.out.find("| geodesic | exact |"), std::string::npos) << t.out;
  const CommandRun bad = gspm("tables --dome-shape 0.001 --table 1 --resolution 4");
  EXPECT_EQ(bad.exitCode, 2) << bad.err;
  EXPECT_EQ(lineCount(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find("--dome-shape: must be in [0.01, 100], got 0.001"), std::string::npos)
      << bad.err;
}

// Issue 14: these flag values became the automatic radius or the seed
// 2^64-1 without a word. Each is refused in one line that says the range (the
// scene file's range too: tests/engine/setting_ranges_test.cpp).
class BadFlag : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(BadFlag, OneLineWithTheRangeExitTwoNoOutput) {
  const auto [flag, message] = GetParam();
  const fs::path d = scratch("bad-flag");
  const CommandRun r = gspm(std::string("render scenes/cornell-box.json --resolution 8x8 -q ") +
                            flag + " -o " + (d / "x.exr").string());
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(d)) << "no output file on bad input";
}

INSTANTIATE_TEST_SUITE_P(
    RenderSettings, BadFlag,
    ::testing::Values(
        std::pair{"--max-radius nan",
                  "--max-radius: must be a number, 0 (automatic) or in [1.17549435e-38, "
                  "3.40282347e+38], got 'nan'"},
        std::pair{"--max-radius 1e-46",
                  "--max-radius: must be 0 (automatic) or in [1.17549435e-38, 3.40282347e+38], "
                  "got 1e-46"},
        std::pair{"--seed -1", "--seed: must be in 0..18446744073709551615, got -1"},
        std::pair{"--seed 18446744073709551616",
                  "--seed: must be in 0..18446744073709551615, got 18446744073709551616"},
        std::pair{"--k 100001", "--k: must be in 1..100000, got 100001"},
        std::pair{"--photons 17179869185",
                  "--photons: must be in 0..17179869184, got 17179869185"}),
    [](const auto& param) {
      std::string name = param.param.first;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

// Issue 15: the flags several commands share are one definition each, so a
// bad value gets the same answer under every command (bench gather's --seed
// took -1 as 2^64-1 and ran).
TEST(Cli, SharedFlagsTakeTheSameRangeUnderEveryCommand) {
  const fs::path d = scratch("shared-flags");
  const std::string sweep = "sweep scenes/cornell-box.json --out " + (d / "sweep").string();
  const struct {
    const char* flag;
    const char* message;
    std::vector<std::string> commands;
  } cases[] = {
      {"--seed -1",
       "--seed: must be in 0..18446744073709551615, got -1",
       {"render scenes/cornell-box.json", "compare scenes/cornell-box.json",
        "reference scenes/cornell-box.json", sweep, "tables", "stability", "bench gather"}},
      {"--seed 1.5",
       "--seed: must be an integer in 0..18446744073709551615, got '1.5'",
       {"render scenes/cornell-box.json", "reference scenes/cornell-box.json", sweep, "tables",
        "stability", "bench gather"}},
      {"--spp 0",
       "--spp: must be in 1..1048576, got 0",
       {"render scenes/cornell-box.json", "reference scenes/cornell-box.json", sweep}},
      {"--threads 1025",
       "--threads: must be in 0..1024, got 1025",
       {"render scenes/cornell-box.json", "compare scenes/cornell-box.json",
        "reference scenes/cornell-box.json", sweep, "bench gather"}},
      {"--points 0",
       "--points: must be in 1..10000000, got 0",
       {"compare scenes/cornell-box.json", "tables", "stability", "bench gather"}},
      {"--points 10000001",
       "--points: must be in 1..10000000, got 10000001",
       {"compare scenes/cornell-box.json", "tables", "stability", "bench gather"}},
  };
  for (const auto& c : cases)
    for (const std::string& command : c.commands) {
      const CommandRun r = gspm(command + " " + c.flag);
      EXPECT_EQ(r.exitCode, 2) << command << " " << c.flag << ": " << r.err;
      EXPECT_EQ(lineCount(r.err), 1) << command << " " << c.flag << ": " << r.err;
      EXPECT_NE(r.err.find(c.message), std::string::npos)
          << command << " " << c.flag << ": " << r.err;
    }
  EXPECT_TRUE(fs::is_empty(d)) << "nothing written on bad input";
}

// Issue 14: --stats naming the scene, or an image -o writes, and -o naming
// the --reference overwrote them silently. Refused before any work: one
// line, exit 2, the files untouched.
TEST(Cli, OutputsNeverOverwriteInputsOrEachOther) {
  const fs::path d = scratch("no-overwrite");
  const fs::path scene = d / "scene.json";
  fs::copy_file(fs::path(GSPM_SOURCE_DIR) / "scenes/cornell-box.json", scene);
  const auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string before = bytes(scene);
  const std::string render = "render " + scene.string() + " --resolution 8x8 --spp 1 ";
  const CommandRun stats =
      gspm(render + "-o " + (d / "a.png").string() + " --stats " + scene.string());
  EXPECT_EQ(stats.exitCode, 2) << stats.err;
  EXPECT_EQ(lineCount(stats.err), 1) << stats.err;
  EXPECT_NE(stats.err.find("--stats: '" + scene.string() + "' is also the scene"),
            std::string::npos)
      << stats.err;
  EXPECT_EQ(bytes(scene), before);
  const CommandRun image =
      gspm(render + "-o " + (d / "a.png").string() + " --stats " + (d / "a.exr").string());
  EXPECT_EQ(image.exitCode, 2) << image.err;
  EXPECT_NE(image.err.find("is also an image -o writes"), std::string::npos) << image.err;
  // A reference that -o would replace (the render reads it, then writes it).
  ASSERT_EQ(gspm(render + "--integrator path -o " + (d / "ref.exr").string()).exitCode, 0);
  const std::string reference = bytes(d / "ref.exr");
  const CommandRun ref =
      gspm(render + "--reference " + (d / "ref.exr").string() + " -o " + (d / "ref.png").string());
  EXPECT_EQ(ref.exitCode, 2) << ref.err;
  EXPECT_NE(ref.err.find("-o: '" + (d / "ref.exr").string() + "' is also the --reference image"),
            std::string::npos)
      << ref.err;
  EXPECT_EQ(bytes(d / "ref.exr"), reference);
  EXPECT_FALSE(fs::exists(d / "a.png"));
}

// Issue 14: a scene's bad "samples" named neither the file nor the JSON path
// and came after four "pass" log lines; --samples likewise after the passes.
// Both are checked at load: one line (no log before it), exit 2, no output.
TEST(Cli, SampleSetSpecCheckedAtLoad) {
  const fs::path d = scratch("samples-at-load");
  const CommandRun file =
      gspm("render tests/data/bad-samples.json --photons 1000 -o " + (d / "x.exr").string());
  EXPECT_EQ(file.exitCode, 2) << file.err;
  EXPECT_EQ(lineCount(file.err), 1) << file.err;
  EXPECT_EQ(file.err.rfind("gspm: tests/data/bad-samples.json:5: /render/samples: sample set "
                           "\"geodesic:150\": 150 is not a geodesic dome count 2n(n-1)+1; "
                           "nearest are 145 and 181",
                           0),
            0u)
      << file.err;
  const CommandRun flag = gspm(
      "render scenes/cornell-box.json --integrator photon --photons 1000 --resolution 8x8 "
      "--samples geodesic:n=1 -o " +
      (d / "x.exr").string());
  EXPECT_EQ(flag.exitCode, 2) << flag.err;
  EXPECT_EQ(lineCount(flag.err), 1) << flag.err;
  EXPECT_EQ(flag.err.rfind("gspm: --samples: sample set \"geodesic:n=1\": n must be in 2..1000", 0),
            0u)
      << flag.err;
  EXPECT_TRUE(fs::is_empty(d)) << "no output file on bad input";
}

// Issue 14: messages that misled. Each case is now one line that says what
// is wrong (exit 2, nothing written); compare checks -o as render does, with
// the same function and the same words.
TEST(Cli, MessagesSayWhatIsWrong) {
  const fs::path d = scratch("messages");
  const std::string out = (d / "x").string();
  const std::pair<std::string, std::string> cases[] = {
      {"render scenes/cornell-box.json -q --resolution 100000x100000 -o " + out + ".exr",
       "gspm: --resolution: width and height must each be in 1..16384, got 100000x100000\n"},
      {"render scenes/cornell-box.json -q --spp abc -o " + out + ".exr",
       "gspm: --spp: must be an integer in 1..1048576, got 'abc'"},
      {"bogus",
       "gspm: unknown command 'bogus' (commands: render, compare, diff, stability, tables, bench, "
       "reference, sweep; see "
       "gspm --help)\n"},
      {"compare scenes/cornell-box.json -q --points 10 -o " + out + ".jpg",
       "gspm: -o: output must end in .exr or .png (both are written), got '" + out + ".jpg'\n"},
      {"render scenes/cornell-box.json -q -o " + out + ".jpg",
       "gspm: -o: output must end in .exr or .png (both are written), got '" + out + ".jpg'\n"},
  };
  for (const auto& [args, message] : cases) {
    const CommandRun r = gspm(args);
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind(message, 0), 0u) << args << "\n" << r.err;
  }
  EXPECT_TRUE(fs::is_empty(d)) << "no output file on bad input";
}

TEST(Cli, RenderWritesExrPngAndStats) {
  const fs::path d = scratch("render");
  const CommandRun r =
      gspm("render scenes/cornell-box.json --integrator path --spp 2 --resolution 48x32 -q -o " +
           (d / "img.exr").string() + " --stats " + (d / "s.json").string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_TRUE(fs::exists(d / "img.exr"));
  ASSERT_TRUE(fs::exists(d / "img.png"));
  const Image img = readImage((d / "img.exr").string());
  EXPECT_EQ(img.width, 48);
  EXPECT_EQ(img.height, 32);
  double sum = 0;
  for (const Color& c : img.pixels) sum += double(c.r + c.g + c.b);
  EXPECT_GT(sum, 0.0) << "the Cornell box is lit";
  const auto j = nlohmann::json::parse(slurp(d / "s.json"));
  for (const char* key :
       {"scene", "integrator", "resolution", "spp", "threads", "seed", "time_s", "passes"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["resolution"], nlohmann::json({48, 32}));
  EXPECT_EQ(j["spp"], 2);
  EXPECT_TRUE(j["time_s"].contains("total"));
  EXPECT_TRUE(j["time_s"].contains("render"));
  for (const auto& p : j["passes"]) {
    EXPECT_TRUE(p.contains("name") && p.contains("ran") && p.contains("why"));
  }
}

TEST(Cli, ThreadCountDoesNotChangeTheImage) {
  const fs::path d = scratch("threads");
  // The path tracer, and photon mapping with each final gather (photon map,
  // atlas and gather rotations all come from per-index streams).
  for (const std::string integrator :
       {"--integrator path", "--integrator photon --photons 20000 --gather projection",
        "--integrator photon --photons 20000 --gather rays"}) {
    for (int t : {1, 2}) {
      const CommandRun r =
          gspm("render scenes/cornell-box.json " + integrator +
               " --spp 2 --resolution 40x40 -q --threads " + std::to_string(t) + " -o " +
               (d / (std::string("t") + std::to_string(t) + ".exr")).string());
      ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    const Image a = readImage((d / "t1.exr").string()), b = readImage((d / "t2.exr").string());
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    for (size_t i = 0; i < a.pixels.size(); ++i)
      ASSERT_EQ(a.pixels[i], b.pixels[i]) << integrator << ": pixel " << i;
  }
}

// The baseline kernels forced (GSPM_ISA=x86-64, as on a CPU without AVX2)
// render the image of the default ones up to float noise (the x86-64-v3
// kernels fuse multiply-adds), and say so in --stats; a bad GSPM_ISA is one
// line naming it, exit 2, before any work.
TEST(Cli, ForcedBaselineIsaRendersTheSameImage) {
  const fs::path d = scratch("isa");
  const std::string render =
      "render scenes/cornell-box.json --integrator photon --photons 20000 --spp 2 "
      "--resolution 40x40 -q -o ";
  const CommandRun a =
      gspm(render + (d / "auto.exr").string() + " --stats " + (d / "auto.json").string());
  ASSERT_EQ(a.exitCode, 0) << a.err;
  ::setenv("GSPM_ISA", "x86-64", 1);
  const CommandRun b =
      gspm(render + (d / "base.exr").string() + " --stats " + (d / "base.json").string());
  ::setenv("GSPM_ISA", "avx9", 1);
  const CommandRun bad = gspm(render + (d / "bad.exr").string());
  ::unsetenv("GSPM_ISA");
  ASSERT_EQ(b.exitCode, 0) << b.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "base.json"))["isa"], "x86-64");
  EXPECT_TRUE(nlohmann::json::parse(slurp(d / "auto.json")).contains("isa"));
  const Image x = readImage((d / "auto.exr").string()), y = readImage((d / "base.exr").string());
  ASSERT_EQ(x.pixels.size(), y.pixels.size());
  double worst = 0.0;
  for (size_t i = 0; i < x.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c)
      worst = std::max(worst, double(std::abs(x.pixels[i][c] - y.pixels[i][c])) /
                                  (1e-3 + double(std::max(x.pixels[i][c], y.pixels[i][c]))));
  EXPECT_LT(worst, 1e-3) << "largest relative pixel difference";
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_EQ(lineCount(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find("GSPM_ISA=avx9"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(d / "bad.exr"));
}

// The Cornell box scaled by 1e-4 and 1e6 and moved by 1e6 renders the image
// of the original (docs/stability.md): the scene frame keeps float's
// resolution, and nothing the photon passes choose follows the kd-tree's
// float-dependent layout.
TEST(Cli, ScaledAndTranslatedCornellBoxRenderTheSameImage) {
  const fs::path d = scratch("transform");
  const std::string text = slurp(fs::path(GSPM_SOURCE_DIR) / "scenes/cornell-box.json");
  const std::string common = " --integrator photon --photons 20000 --spp 2 --resolution 40x40 -q";
  for (const char* gather : {"projection", "rays"}) {
    const std::string flags = common + " --gather " + gather;
    ASSERT_EQ(
        gspm("render scenes/cornell-box.json" + flags + " -o " + (d / "a.exr").string()).exitCode,
        0);
    const Image original = readImage((d / "a.exr").string());
    for (const char* transform :
         {R"("scale": 1e-4)", R"("scale": 1e6)", R"("translate": [1e6, 1e6, 1e6])"}) {
      std::string json = text;
      json.insert(json.find('{') + 1, std::string("\"transform\": {") + transform + "},");
      std::ofstream(d / "moved.json") << json;
      const CommandRun r =
          gspm("render " + (d / "moved.json").string() + flags + " -o " + (d / "b.exr").string());
      ASSERT_EQ(r.exitCode, 0) << r.err;
      const ErrorMetrics e = measureError(readImage((d / "b.exr").string()), original).full;
      EXPECT_LE(e.meanRelDiff, 1e-3) << gather << " " << transform;
    }
  }
}

TEST(Cli, SceneWithoutLightRendersBlackWithAWarning) {
  const fs::path d = scratch("dark");
  const CommandRun r = gspm("render tests/data/no-emitters.json --spp 1 --resolution 8x8 -o " +
                            (d / "k.exr").string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
  for (const Color& c : readImage((d / "k.exr").string()).pixels) EXPECT_EQ(c, Color(0.0f));
}

TEST(Cli, InterruptWritesFinishedTilesAndExitsNonZero) {
  const fs::path d = scratch("interrupt");
  const std::string out = (d / "part.exr").string(), stats = (d / "s.json").string();
  const std::string scene = std::string(GSPM_SOURCE_DIR) + "/scenes/cornell-box.json";
  std::vector<std::string> args = {"render",       scene,   "--integrator", "path", "--spp", "4096",
                                   "--resolution", "64x64", "--threads",    "1",    "-o",    out,
                                   "--stats",      stats};
  // Interrupt once the render has begun (its log line says so), however
  // long loading takes on a busy machine.
  test::SpawnedGspm run(args);
  ASSERT_TRUE(run.started());
  ASSERT_TRUE(run.waitForLog("gspm: rendering")) << run.log();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  run.signal(SIGINT);
  EXPECT_EQ(run.wait(), 130) << "gspm must exit, not die, on Ctrl-C: " << run.log();
  ASSERT_TRUE(fs::exists(out));
  ASSERT_TRUE(fs::exists(d / "part.png"));
  const auto j = nlohmann::json::parse(slurp(stats));
  EXPECT_EQ(j["complete"], false);
  EXPECT_LT(j["tiles"]["done"].get<int>(), j["tiles"]["total"].get<int>());
  // The finished tiles hold light, the unfinished ones are black.
  const Image img = readImage(out);
  int lit = 0, black = 0;
  for (const Color& c : img.pixels) (c == Color(0.0f) ? black : lit)++;
  EXPECT_GT(lit, 0);
  EXPECT_GT(black, 0);
}

TEST(Cli, HelpExplainsEveryFlag) {
  const CommandRun top = gspm("--help");
  EXPECT_EQ(top.exitCode, 0);
  EXPECT_NE(top.out.find("render"), std::string::npos);
  const CommandRun r = gspm("render --help");
  EXPECT_EQ(r.exitCode, 0);
  for (const char* flag : {"--output", "--spp", "--resolution", "--seed", "--threads", "--stats",
                           "--quiet", "--integrator", "--photons", "--gather", "--samples"})
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
}

}  // namespace
}  // namespace gspm
