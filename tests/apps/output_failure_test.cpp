// gspm render when its outputs fail: a path that cannot be written is found
// before any work (exit 2, naming the user's file), a full disk replaces no
// old file (exit 1, no "wrote"), and Ctrl-C or SIGTERM leave either complete
// files or none, never a temporary.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/image_io.hpp"
#include "tests/support/run_gspm.hpp"
#include "tests/support/scratch_folder.hpp"
#include "tests/support/spawn_gspm.hpp"

namespace gspm {
namespace {

namespace fs = std::filesystem;
using test::CommandRun;
using test::lineCount;
using test::slurp;

const std::string kScene = std::string(GSPM_SOURCE_DIR) + "/scenes/cornell-box.json";
const std::string kQuick = " --resolution 16x16 --spp 1 --quiet";

fs::path scratch(const std::string& name) {
  return test::freshFolder("gspm-outfail-" + name);
}

std::vector<std::string> namesIn(const fs::path& d) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(d)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// One line naming `file` (the user's, not a temporary), exit 2, no render.
void expectRefusedBeforeWork(const CommandRun& r, const std::string& file) {
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("'" + file + "'"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(".gspm-tmp"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("rendering"), std::string::npos) << "found before the render: " << r.err;
}

TEST(OutputFailure, UnwritableOutputsAreFoundBeforeTheRender) {
  const fs::path d = scratch("early");
  // Not quiet, and a render that would take minutes: the refusal must come first.
  const std::string slow = " --resolution 512x512 --spp 4096 --integrator path";
  expectRefusedBeforeWork(test::runGspm("render " + kScene + slow + " -o /proc/x.exr"),
                          "/proc/x.exr");
  const std::string tooLong = (d / (std::string(300, 'n') + ".exr")).string();
  const CommandRun longName = test::runGspm("render " + kScene + slow + " -o " + tooLong);
  expectRefusedBeforeWork(longName, tooLong);
  EXPECT_NE(longName.err.find("the name is too long"), std::string::npos) << longName.err;
  const std::string folder = (d / "folder.json").string();
  fs::create_directories(folder);
  expectRefusedBeforeWork(test::runGspm("render " + kScene + slow + " -o " +
                                        (d / "x.exr").string() + " --stats " + folder),
                          folder);
  // --stats /dev/full would have been replaced by a file (rename over it).
  expectRefusedBeforeWork(test::runGspm("render " + kScene + slow + " -o " +
                                        (d / "x.exr").string() + " --stats /dev/full"),
                          "/dev/full");
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

// The PNG's name is a folder: the EXR must not be replaced before that is found.
TEST(OutputFailure, PngThatWillFailReplacesNoExr) {
  const fs::path d = scratch("png-dir");
  const CommandRun first =
      test::runGspm("render " + kScene + kQuick + " -o " + (d / "x.exr").string());
  ASSERT_EQ(first.exitCode, 0) << first.err;
  const std::string oldExr = slurp(d / "x.exr");
  fs::remove(d / "x.png");
  fs::create_directories(d / "x.png");
  const CommandRun r =
      test::runGspm("render " + kScene + kQuick + " --seed 5 -o " + (d / "x.exr").string());
  expectRefusedBeforeWork(r, (d / "x.png").string());
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(d / "x.exr"), oldExr);
  EXPECT_EQ(namesIn(d), (std::vector<std::string>{"x.exr", "x.png"}));
}

// gspm compare -o FILE writes FILE-projection, FILE-rays and FILE-diff (.exr
// and .png), not FILE: those six are checked before the run (one that is a
// folder used to fail only after the first render), and none may be --json.
TEST(OutputFailure, CompareChecksTheFilesItWritesBeforeTheRun) {
  const fs::path d = scratch("compare");
  fs::create_directories(d / "x-rays.png");
  const std::string slow = " --points 1000000 --samples geodesic:2113 --spp 64";
  const CommandRun r = test::runGspm("compare " + kScene + slow + " -o " + (d / "x.exr").string());
  expectRefusedBeforeWork(r, (d / "x-rays.png").string());
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
  EXPECT_EQ(namesIn(d), (std::vector<std::string>{"x-rays.png"}));
  const CommandRun same =
      test::runGspm("compare " + kScene + slow + " -o " + (d / "y.png").string() + " --json " +
                    (d / "y-diff.exr").string());
  expectRefusedBeforeWork(same, (d / "y-diff.exr").string());
  EXPECT_NE(same.err.find("is also --json"), std::string::npos) << same.err;
  EXPECT_EQ(namesIn(d), (std::vector<std::string>{"x-rays.png"}));
}

// Root writes into a read-only folder anyway; as nobody it cannot.
TEST(OutputFailure, ReadOnlyFolderIsFoundBeforeTheRender) {
  const fs::path d = scratch("read-only");
  fs::permissions(d, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                         fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  const std::string out = (d / "x.exr").string();
  const std::string user =
      ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
  const fs::path errFile = test::freshFolder("gspm-outfail-ro-log") / "err.txt";
  const std::string cmd = user + GSPM_GSPM_BINARY + " render " + kScene + kQuick + " -o " + out +
                          " 2>" + errFile.string();
  const int status = std::system(cmd.c_str());
  const std::string err = slurp(errFile);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << err;
  EXPECT_NE(err.find("-o: cannot write '" + out + "': cannot create a file in"), std::string::npos)
      << err;
  EXPECT_NE(err.find("Permission denied"), std::string::npos) << err;
  EXPECT_TRUE(fs::is_empty(d));
}

// A full disk, made by a file-size limit (SIGXFSZ ignored, so write() fails
// with EFBIG as it fails with ENOSPC): exit 1, the file named, no "wrote",
// every old file as it was and no temporary left, whichever file fails.
TEST(OutputFailure, FullDiskKeepsTheOldFilesAndExitsOne) {
  const fs::path d = scratch("full");
  const std::string out = (d / "x.exr").string(), stats = (d / "x.json").string();
  const std::string args =
      "render " + kScene + " --resolution 16x16 --spp 1 -o " + out + " --stats " + stats;
  const CommandRun first = test::runGspm(args);
  ASSERT_EQ(first.exitCode, 0) << first.err;
  const std::string oldExr = slurp(out), oldPng = slurp(d / "x.png"), oldStats = slurp(stats);
  const size_t sizes[] = {oldExr.size(), oldPng.size(), oldStats.size()};
  // Limits that stop the first file, and ones that stop only a later one.
  for (const size_t limit : {size_t(10), std::min({sizes[0], sizes[1], sizes[2]}) + 1,
                             std::max({sizes[0], sizes[1], sizes[2]}) - 1}) {
    // stderr through a pipe: a file would be cut at the limit too.
    const std::string errFile = (test::freshFolder("gspm-outfail-full-log") / "err.txt").string();
    const std::string cmd =
        "set -o pipefail; trap '' XFSZ; prlimit --fsize=" + std::to_string(limit) + " " +
        GSPM_GSPM_BINARY + " " + args + " --seed 9 2>&1 >/dev/null </dev/null | cat >" + errFile;
    const int status = std::system(("bash -c \"" + cmd + "\"").c_str());
    const std::string err = slurp(errFile);
    ASSERT_TRUE(WIFEXITED(status)) << err;
    EXPECT_EQ(WEXITSTATUS(status), 1) << "limit " << limit << ": " << err;
    EXPECT_NE(err.find(": cannot write: File too large"), std::string::npos) << err;
    EXPECT_NE(err.find(d.string()), std::string::npos) << "names the file: " << err;
    EXPECT_EQ(err.find("wrote"), std::string::npos) << err;
    EXPECT_EQ(err.find(".gspm-tmp"), std::string::npos) << err;
    EXPECT_EQ(slurp(out), oldExr) << "limit " << limit;
    EXPECT_EQ(slurp(d / "x.png"), oldPng) << "limit " << limit;
    EXPECT_EQ(slurp(stats), oldStats) << "limit " << limit;
    EXPECT_EQ(namesIn(d), (std::vector<std::string>{"x.exr", "x.json", "x.png"}));
  }
}

// SIGTERM (or Ctrl-C) during the photon pass: a message, exit 143, no file.
TEST(OutputFailure, SignalDuringThePhotonPassWritesNothing) {
  const fs::path d = scratch("photon-pass");
  test::SpawnedGspm run({"render", kScene, "--integrator", "photon", "--photons", "100000000",
                         "--resolution", "16x16", "--spp", "1", "-o", (d / "x.exr").string(),
                         "--stats", (d / "x.json").string()});
  ASSERT_TRUE(run.started());
  ASSERT_TRUE(run.waitForLog("pass final_gather")) << run.log();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  run.signal(SIGTERM);
  EXPECT_EQ(run.wait(), 128 + SIGTERM) << run.log();
  EXPECT_NE(run.log().find("gspm: interrupted before the render: nothing written"),
            std::string::npos)
      << run.log();
  EXPECT_TRUE(fs::is_empty(d));
}

// Ctrl-C once the render is done, while its files are encoded and written:
// they are written in full, then exit 130; no temporary is left.
TEST(OutputFailure, CtrlCDuringTheWriteFinishesIt) {
  const fs::path d = scratch("write");
  test::SpawnedGspm run({"render", kScene, "--integrator", "path", "--resolution", "1024x1024",
                         "--spp", "1", "-o", (d / "x.exr").string(), "--stats",
                         (d / "x.json").string()});
  ASSERT_TRUE(run.started());
  ASSERT_TRUE(run.waitForLog("gspm: writing")) << run.log();
  run.signal(SIGINT);
  EXPECT_EQ(run.wait(), 130) << run.log();
  EXPECT_NE(run.log().find("gspm: interrupted after the render: its files were written in full"),
            std::string::npos)
      << run.log();
  EXPECT_EQ(namesIn(d), (std::vector<std::string>{"x.exr", "x.json", "x.png"}));
  const auto stats = nlohmann::json::parse(slurp(d / "x.json"));
  EXPECT_EQ(stats["complete"], true);
  const Image image = readImage((d / "x.exr").string());
  EXPECT_EQ(image.width, 1024);
  EXPECT_EQ(readImageSize((d / "x.png").string()), std::make_pair(1024, 1024));
}

// A 68-byte PNG whose header claims 16000x16000: refused from its header.
TEST(OutputFailure, HugeReferenceHeaderIsRefusedBeforeDecoding) {
  const fs::path d = scratch("reference");
  // Signature, IHDR 16000x16000 RGB 8-bit, a tiny IDAT, IEND (CRCs included).
  const unsigned char png[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
      0x44, 0x52, 0x00, 0x00, 0x3e, 0x80, 0x00, 0x00, 0x3e, 0x80, 0x08, 0x02, 0x00, 0x00,
      0x00, 0xce, 0x1c, 0x48, 0x89, 0x00, 0x00, 0x00, 0x0b, 0x49, 0x44, 0x41, 0x54, 0x78,
      0x9c, 0x63, 0x60, 0x80, 0x01, 0x00, 0x00, 0x0a, 0x00, 0x01, 0x7f, 0x80, 0x74, 0x5e,
      0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  const fs::path ref = d / "huge.png";
  std::ofstream(ref, std::ios::binary).write(reinterpret_cast<const char*>(png), sizeof png);
  const auto start = std::chrono::steady_clock::now();
  const CommandRun r = test::runGspm("render " + kScene + kQuick + " --reference " + ref.string() +
                                     " -o " + (d / "x.exr").string());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("--reference: " + ref.string() + " is 16000x16000, the render is 16x16"),
            std::string::npos)
      << r.err;
  EXPECT_LT(seconds, 10.0) << "decoding it took 38 s and 6 GB";
  EXPECT_EQ(namesIn(d), std::vector<std::string>{"huge.png"});
}

}  // namespace
}  // namespace gspm
