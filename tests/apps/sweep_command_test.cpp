// gspm sweep as a user runs it, on a small case (32x32, 2 spp, 1e3 and 3e3
// photons, one sample set, both gathers, the path tracer at 1 and 2 spp):
// the files and their rows; --resume renders nothing it already has; a run
// that fails is a row with its error and the sweep goes on; the same seed
// gives the same image; bad flags are one line, exit 2, nothing written;
// without matplotlib the rest is still written; the page in headless Chromium
// shows the plot and the table.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "engine/image_io.hpp"
#include "tests/support/run_gspm.hpp"

namespace gspm {
namespace {

namespace fs = std::filesystem;
using test::CommandRun;
using test::lineCount;
using test::slurp;
constexpr auto& gspm = test::runGspm;

const fs::path& root() {
  static const fs::path r =
      fs::temp_directory_path() / ("gspm-sweep-" + std::to_string(::getpid()));
  return r;
}

// A path-traced render of the Cornell box into `file` under root().
std::string renderReference(const std::string& file, int spp, const std::string& size) {
  fs::create_directories(root());
  const std::string path = (root() / file).string();
  const CommandRun r = gspm("render scenes/cornell-box.json --integrator path --spp " +
                            std::to_string(spp) + " --resolution " + size + " -q -o " + path);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return path;
}

// 64 spp at 32x32, made once.
const std::string& reference() {
  static const std::string ref = renderReference("ref.exr", 64, "32x32");
  return ref;
}

// 16 spp at 64x64, for a sweep slow enough to interrupt.
const std::string& reference64() {
  static const std::string ref = renderReference("ref64.exr", 16, "64x64");
  return ref;
}

std::string smallSweep(const std::string& dir, const std::string& extra = "") {
  return "sweep scenes/cornell-box.json --photons 1e3,3e3 --samples geodesic:145 "
         "--gather projection,rays --spp 2 --resolution 32x32 --threads 2 --path-spp 1,2 "
         "--reference " +
         reference() + " -q --out " + dir + " " + extra;
}

nlohmann::json readJson(const fs::path& p) {
  return nlohmann::json::parse(slurp(p));
}

bool hasMatplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") == 0;
}

class SweepCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(root());
    dir_ = (root() / "base").string();
    first_ = gspm(smallSweep(dir_, "--budget 10"));
  }
  static void TearDownTestSuite() { fs::remove_all(root()); }
  // A copy of the first sweep's folder, root()/name, to resume from.
  static fs::path copyOfFirst(const std::string& name) {
    const fs::path d = root() / name;
    fs::remove_all(d);
    fs::create_directories(d);
    fs::copy(dir_, d, fs::copy_options::recursive);
    return d;
  }
  static inline std::string dir_;
  static inline CommandRun first_;
};

TEST_F(SweepCommand, WritesEveryFileWithOneRowPerRun) {
  ASSERT_EQ(first_.exitCode, 0) << first_.err;
  const fs::path d = dir_;
  for (const char* f : {"sweep.csv", "sweep.json", "index.html", "reference.png"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  const auto j = readJson(d / "sweep.json");
  ASSERT_EQ(j["runs"].size(), 6u) << "2 photon counts x 2 gathers + the path tracer at 1 and 2 spp";
  for (const auto& run : j["runs"]) {
    EXPECT_TRUE(run["ok"].get<bool>()) << run.dump();
    const std::string id = run["id"];
    for (const std::string suffix : {".exr", ".png", "-diff.png"})
      EXPECT_TRUE(fs::exists(d / "runs" / (id + suffix))) << id << suffix;
    EXPECT_GT(run["seconds"]["total"].get<double>(), 0.0);
    EXPECT_GT(run["metrics"]["masked"]["rmse"].get<double>(), 0.0);
    EXPECT_GT(run["metrics"]["masked_pixels"].get<int>(), 0) << "the light is left out";
    if (run["setting"]["integrator"] == "photon") {
      EXPECT_GT(run["seconds"]["photon_trace"].get<double>(), 0.0);
      EXPECT_GT(run["seconds"]["kd_build"].get<double>(), 0.0);
      EXPECT_GT(run["seconds"]["precompute"].get<double>(), 0.0);
    }
  }
  EXPECT_EQ(lineCount(slurp(d / "sweep.csv")), 7) << "header + 6 runs";
  EXPECT_FALSE(j["pareto_front"].empty());
  ASSERT_TRUE(j.contains("recommendation"));
  EXPECT_TRUE(j["recommendation"]["found"].get<bool>()) << "every run fits 10 s";
  EXPECT_NE(first_.out.find("recommendation (budget 10 s): lowest masked_rmse on the Pareto front"),
            std::string::npos)
      << first_.out;
  if (hasMatplotlib()) {
    EXPECT_TRUE(fs::exists(d / "error-vs-time.png"));
    EXPECT_TRUE(fs::exists(d / "error-vs-time.svg"));
  }
}

TEST_F(SweepCommand, ResumeRendersOnlyWhatIsMissing) {
  ASSERT_EQ(first_.exitCode, 0) << first_.err;
  const fs::path d = copyOfFirst("resume");
  const fs::path exr = d / "runs" / "photon-1000-geodesic_145-rays-2spp-seed1.exr";
  const auto before = fs::last_write_time(exr);
  CommandRun r = gspm(smallSweep(d.string(), "--resume"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("0 runs rendered, 6 kept from before"), std::string::npos) << r.out;
  EXPECT_EQ(fs::last_write_time(exr), before);
  // One more photon count: only its two runs are rendered.
  r = gspm(smallSweep(d.string(), "--resume --photons 1e3,3e3,2e3"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("2 runs rendered, 6 kept from before"), std::string::npos) << r.out;
  EXPECT_EQ(readJson(d / "sweep.json")["runs"].size(), 8u);
  EXPECT_EQ(fs::last_write_time(exr), before);
  // Without --resume an existing sweep is not overwritten.
  r = gspm(smallSweep(d.string()));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
}

// A sweep of nine runs slow enough to interrupt, into root()/name, sent
// `signal` (kill's name for it) once its first run is in the tables: its
// arguments, folder, exit code as the shell echoed it, and stderr.
struct InterruptedSweep {
  std::string args;
  fs::path dir;
  std::string exitCode, err;
};
InterruptedSweep interruptSweep(const std::string& name, const std::string& signal) {
  InterruptedSweep s;
  s.dir = root() / name;
  fs::remove_all(s.dir);
  s.args =
      "sweep scenes/cornell-box.json --photons 1e3,2e3,3e3,4e3,5e3,6e3,7e3,8e3 "
      "--samples geodesic:2113 --gather rays --spp 4 --resolution 64x64 --threads 1 "
      "--path-spp 1 -q --reference " +
      reference64() + " --out " + s.dir.string();
  const fs::path rc = root() / (name + ".rc"), err = root() / (name + ".err");
  std::ostringstream sh;
  sh << "cd " << GSPM_SOURCE_DIR << " && { " << GSPM_GSPM_BINARY << " " << s.args
     << " >/dev/null 2>" << err.string() << " & p=$!; while [ ! -s "
     << (s.dir / "sweep.json").string() << " ]; do sleep 0.02; done; kill -" << signal
     << " $p; wait $p; echo $? >" << rc.string() << "; }";
  EXPECT_EQ(std::system(sh.str().c_str()), 0) << sh.str();
  s.exitCode = slurp(rc);
  s.err = slurp(err);
  return s;
}

// Ctrl-C once the first run is in the tables: the sweep stops (exit 130),
// keeps what it finished, and --resume renders only the rest.
TEST_F(SweepCommand, InterruptKeepsFinishedRunsAndResumeFinishes) {
  const InterruptedSweep s = interruptSweep("interrupted", "INT");
  const fs::path& d = s.dir;
  EXPECT_EQ(s.exitCode, "130\n");
  const size_t kept = readJson(d / "sweep.json")["runs"].size();
  EXPECT_GE(kept, 1u);
  EXPECT_LT(kept, 9u);
  const CommandRun r = gspm(s.args + " --resume");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find(std::to_string(9 - kept) + " runs rendered, " + std::to_string(kept) +
                       " kept from before"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(readJson(d / "sweep.json")["runs"].size(), 9u);
}

// SIGTERM as Ctrl-C (it used to end the sweep at once, with no message and
// the temporaries of the write in progress left behind): exit 143, the
// finished runs kept, the tables whole, no temporary file anywhere in --out.
TEST_F(SweepCommand, TermKeepsFinishedRunsAndLeavesNoTemporaries) {
  const InterruptedSweep s = interruptSweep("terminated", "TERM");
  const fs::path& d = s.dir;
  EXPECT_EQ(s.exitCode, "143\n");
  EXPECT_NE(s.err.find("interrupted"), std::string::npos) << s.err;
  const size_t kept = readJson(d / "sweep.json")["runs"].size();
  EXPECT_GE(kept, 1u);
  EXPECT_LT(kept, 9u);
  for (const auto& e : fs::recursive_directory_iterator(d))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST_F(SweepCommand, ResumeAgainstAnotherReferenceRendersAgain) {
  ASSERT_EQ(first_.exitCode, 0) << first_.err;
  const fs::path d = copyOfFirst("other-ref");
  Image ref = readImage(reference());
  ref.at(0, 0) = ref.at(0, 0) + Color(0.5f);
  const std::string other = (root() / "other-ref.exr").string();
  writeExr(other, ref, {});
  const std::string args =
      "sweep scenes/cornell-box.json --photons 1e3 --samples geodesic:145 "
      "--gather rays --spp 2 --resolution 32x32 --threads 2 --path-spp 1 "
      "-q --resume --reference " +
      other + " --out " + d.string();
  const CommandRun r = gspm(args);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("2 runs rendered, 0 kept"), std::string::npos) << r.out;
}

TEST_F(SweepCommand, AFailingRunIsReportedAndTheSweepGoesOn) {
  const fs::path d = root() / "failing";
  fs::remove_all(d);
  // A folder where the run's image goes: its write fails.
  const std::string id = "photon-1000-geodesic_145-projection-2spp-seed1";
  fs::create_directories(d / "runs" / (id + ".exr"));
  const CommandRun r = gspm(smallSweep(d.string()));
  EXPECT_EQ(r.exitCode, 1) << "a failed run is a failure of the sweep, after the others";
  EXPECT_NE(r.out.find("1 failed"), std::string::npos) << r.out;
  const auto j = readJson(d / "sweep.json");
  ASSERT_EQ(j["runs"].size(), 6u);
  int ok = 0;
  for (const auto& run : j["runs"]) {
    if (run["id"] == id) {
      EXPECT_FALSE(run["ok"].get<bool>());
      EXPECT_FALSE(run["error"].get<std::string>().empty());
    } else {
      ok += run["ok"].get<bool>();
    }
  }
  EXPECT_EQ(ok, 5);
  const std::string csv = slurp(d / "sweep.csv");
  EXPECT_NE(csv.find("run," + id + ",photon,1000,geodesic:145,projection,2,1,1,0,"),
            std::string::npos)
      << csv;
  EXPECT_NE(slurp(d / "index.html").find("class=\"failed\""), std::string::npos);
}

TEST_F(SweepCommand, TheSameSeedGivesTheSameImage) {
  ASSERT_EQ(first_.exitCode, 0) << first_.err;
  const fs::path d = root() / "again";
  fs::remove_all(d);
  const CommandRun r =
      gspm(smallSweep(d.string(), "--threads 1 --photons 3e3 --gather projection"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string name = "photon-3000-geodesic_145-projection-2spp-seed1.exr";
  const Image a = readImage((fs::path(dir_) / "runs" / name).string());
  const Image b = readImage((d / "runs" / name).string());
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  for (size_t i = 0; i < a.pixels.size(); ++i)
    ASSERT_EQ(a.pixels[i], b.pixels[i]) << "pixel " << i << " (2 threads then 1)";
}

TEST_F(SweepCommand, SeveralSeedsAddBiasAndVariance) {
  const fs::path d = root() / "seeds";
  fs::remove_all(d);
  const CommandRun r = gspm(
      "sweep scenes/cornell-box.json --photons 1e3 --samples geodesic:145 --gather projection "
      "--spp 1 --resolution 32x32 --threads 2 --path-spp 1 --seeds 2 -q --reference " +
      reference() + " --target-error 1 --out " + d.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = readJson(d / "sweep.json");
  EXPECT_EQ(j["runs"].size(), 4u);
  ASSERT_EQ(j["aggregates"].size(), 2u);
  for (const auto& a : j["aggregates"]) {
    EXPECT_EQ(a["runs"], 2);
    EXPECT_GT(a["bias_variance"]["variance"].get<double>(), 0.0);
    EXPECT_GE(a["bias_variance"]["bias2"].get<double>(), 0.0);
  }
  EXPECT_EQ(lineCount(slurp(d / "sweep.csv")), 1 + 4 + 2);
  EXPECT_NE(r.out.find("recommendation (target masked_rmse 1): fastest point"), std::string::npos)
      << r.out;
}

TEST_F(SweepCommand, WithoutMatplotlibEverythingElseIsWritten) {
  const fs::path d = root() / "no-plot";
  fs::remove_all(d);
  const CommandRun r =
      gspm(smallSweep(d.string(), "--photons 1e3 --gather rays --python /nonexistent/python3"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("apt-get install python3-matplotlib"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(d / "sweep.json"));
  EXPECT_TRUE(fs::exists(d / "index.html"));
  EXPECT_FALSE(fs::exists(d / "error-vs-time.png"));
}

TEST(SweepFlags, BadFlagsAreOneLineExit2AndNothingWritten) {
  const fs::path d = fs::temp_directory_path() / ("gspm-sweep-bad-" + std::to_string(::getpid()));
  fs::remove_all(d);
  const std::string base = "sweep scenes/cornell-box.json --resolution 8x8 -q --reference x.exr ";
  const std::pair<std::string, std::string> cases[] = {
      {"--photons ''", "gspm: --photons: expected a comma-separated list"},
      {"--photons 1e3,,3e3", "gspm: --photons: expected a comma-separated list"},
      {"--photons 1e3,abc", "gspm: --photons: must be an integer"},
      {"--photons 0", "gspm: --photons: must be in 1.."},
      {"--photons 1e40", "gspm: --photons: must be in 1.."},
      {"--gather projection,cones", "gspm: --gather: unknown gather 'cones'"},
      {"--samples geodesic:7", "gspm: --samples: "},
      {"--spp 0", "gspm: --spp: must be in 1.."},
      {"--metric psnr", "gspm: --metric: unknown metric 'psnr'"},
      {"--budget -1", "gspm: --budget: must be a positive number"},
      {"--seeds 0", "gspm: --seeds: must be in 1..1000"},
      {"--reference /nonexistent.exr --photons 1e3", "gspm: --reference: "},
  };
  for (const auto& [flags, message] : cases) {
    const CommandRun r = gspm(base + flags + " --out " + d.string());
    EXPECT_EQ(r.exitCode, 2) << flags << "\n" << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << flags << "\n" << r.err;
    EXPECT_EQ(r.err.rfind(message, 0), 0u) << flags << "\n" << r.err;
    EXPECT_FALSE(fs::exists(d)) << flags << ": nothing written";
  }
  const CommandRun both = gspm(base + "--budget 1 --target-error 1 --out " + d.string());
  EXPECT_EQ(both.exitCode, 2);
  EXPECT_FALSE(fs::exists(d));
}

// Where `part` stands, pixel for pixel, in `whole`; nullopt when nowhere.
std::optional<std::pair<int, int>> findPicture(const Image& whole, const Image& part) {
  const int row = part.height / 2;  // the search row; a match is then checked whole
  const auto sameRow = [&](int x, int y, int partRow) {
    for (int i = 0; i < part.width; ++i)
      if (!(whole.at(x + i, y) == part.at(i, partRow))) return false;
    return true;
  };
  for (int y = row; y + part.height - row <= whole.height; ++y)
    for (int x = 0; x + part.width <= whole.width; ++x) {
      if (!sameRow(x, y, row)) continue;
      bool all = true;
      for (int r = 0; r < part.height && all; ++r) all = sameRow(x, y - row + r, r);
      if (all) return std::pair{x, y - row};
    }
  return std::nullopt;
}

// An 8-bit sRGB colour of the page (readImage decodes PNGs to linear) is in it.
bool hasColour(const Image& page, int r, int g, int b) {
  const auto srgb8 = [](float c) {
    const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
    return int(std::lround(s * 255.0f));
  };
  for (const Color& c : page.pixels)
    if (srgb8(c.r) == r && srgb8(c.g) == g && srgb8(c.b) == b) return true;
  return false;
}

// The page in headless Chromium: it loads the local files (no network) and
// shows the plot, the PNG pixel for pixel, and the table: its header's grey
// and the Pareto front's green rows. The screenshot is kept beside the sweep.
TEST_F(SweepCommand, PageRendersInHeadlessChromium) {
  ASSERT_EQ(first_.exitCode, 0) << first_.err;
  if (std::system("command -v chromium >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "chromium is not installed (apt-get install chromium)";
  const fs::path shot = fs::path(dir_) / "page.png";
  const std::string cmd =
      "chromium --headless --no-sandbox --disable-gpu --screenshot=" + shot.string() +
      " --window-size=1400,2000 file://" + (fs::path(dir_) / "index.html").string() +
      " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  ASSERT_TRUE(fs::exists(shot));
  const Image page = readImage(shot.string());
  EXPECT_EQ(page.width, 1400);
  EXPECT_TRUE(hasColour(page, 0xee, 0xee, 0xee)) << "the table's header (th background #eee)";
  EXPECT_TRUE(hasColour(page, 0xdd, 0xff, 0xdd)) << "a Pareto-front row (tr.front #dfd)";
  if (hasMatplotlib()) {
    const Image plot = readImage((fs::path(dir_) / "error-vs-time.png").string());
    ASSERT_LT(plot.width, page.width) << "shown at its own size, not scaled";
    EXPECT_TRUE(findPicture(page, plot)) << "the plot is on the page: " << shot;
  }
}

}  // namespace
}  // namespace gspm
