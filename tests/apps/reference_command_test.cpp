// `gspm reference` as a user runs it: bad input gives one line naming the
// file or flag, exit code 2 and nothing written (no cache entry, no -o file);
// the first run renders, the second finds the cached file; -o copies it;
// the image is the path tracer's render; --help explains every flag. GSPM_CACHE_DIR points at a
// scratch folder.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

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

// A scratch folder with out/ and cache/, the gspm runs' GSPM_CACHE_DIR.
class ReferenceCommand : public test::ScratchFolderTest {
 protected:
  ReferenceCommand() : ScratchFolderTest("gspm-reference-cli-") {}
  void SetUp() override {
    ScratchFolderTest::SetUp();
    ::setenv("GSPM_CACHE_DIR", cache().c_str(), 1);
  }
  void TearDown() override {
    ::unsetenv("GSPM_CACHE_DIR");
    ScratchFolderTest::TearDown();
  }
  std::string cache() const { return (root_ / "cache").string(); }
  bool nothingWritten() const {
    return outIsEmpty() && (!fs::exists(cache()) || fs::is_empty(cache()));
  }
};

TEST_F(ReferenceCommand, BadInputIsOneLineNamingItExitTwoNothingWritten) {
  const std::string o = " -q -o " + out("ref.exr");
  const std::pair<std::string, std::string> cases[] = {
      {"reference scenes/missing.json" + o, "missing.json"},
      {"reference tests/data/bad-nan-obj.json" + o, "nan-vertex.obj"},
      {"reference tests/data/bad-misspelled-key.json" + o, "bad-misspelled-key.json"},
      {"reference scenes/cornell-box.json --spp 0" + o, "--spp"},
      {"reference scenes/cornell-box.json --spp abc" + o, "--spp"},
      {"reference scenes/cornell-box.json --resolution 16" + o, "--resolution"},
      {"reference scenes/cornell-box.json --resolution 0x16" + o, "--resolution"},
      {"reference scenes/cornell-box.json --seed -1" + o, "--seed"},
      {"reference scenes/cornell-box.json --threads x" + o, "--threads"},
      {"reference scenes/cornell-box.json -q -o " + out("ref.png"), "-o"},
      {"reference scenes/cornell-box.json -q -o " + out("no/such/dir/ref.exr"), "-o"},
  };
  for (const auto& [args, named] : cases) {
    const CommandRun r = gspm(args);
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << args << " names " << named << ": " << r.err;
    EXPECT_TRUE(nothingWritten()) << args;
  }
}

TEST_F(ReferenceCommand, UnwritableCacheFolderIsAnErrorNamingTheVariable) {
  const fs::path file = root_ / "a-file";
  { std::ofstream(file) << "x"; }
  ::setenv("GSPM_CACHE_DIR", (file / "sub").c_str(), 1);
  const CommandRun r = gspm("reference scenes/cornell-box.json -q --spp 1 --resolution 4x4");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("GSPM_CACHE_DIR"), std::string::npos) << r.err;
}

TEST_F(ReferenceCommand, RendersOnceThenFindsTheCachedFileAndCopiesIt) {
  const std::string args = "reference scenes/cornell-box.json -q --spp 2 --resolution 16x16 -o ";
  const CommandRun first = gspm(args + out("a.exr") + " --threads 2");
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_EQ(first.out.rfind("rendered " + cache() + "/cornell-box-", 0), 0u) << first.out;
  EXPECT_NE(first.out.find("16x16, 2 spp"), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("copied to " + out("a.exr")), std::string::npos) << first.out;

  const CommandRun second = gspm(args + out("b.exr") + " --threads 1");
  ASSERT_EQ(second.exitCode, 0) << second.err;
  EXPECT_EQ(second.out.rfind("cached " + cache() + "/cornell-box-", 0), 0u)
      << "another thread count finds the same file: " << second.out;

  // One cached file; both copies are it, byte for byte.
  std::vector<fs::path> cached;
  for (const auto& e : fs::directory_iterator(cache())) cached.push_back(e.path());
  ASSERT_EQ(cached.size(), 1u);
  const std::string bytes = slurp(cached[0]);
  EXPECT_FALSE(bytes.empty());
  EXPECT_EQ(slurp(out("a.exr")), bytes);
  EXPECT_EQ(slurp(out("b.exr")), bytes);

  // Another spp is another reference.
  const CommandRun third = gspm("reference scenes/cornell-box.json -q --spp 3 --resolution 16x16");
  ASSERT_EQ(third.exitCode, 0) << third.err;
  EXPECT_EQ(third.out.rfind("rendered ", 0), 0u) << third.out;
}

// A reference is what `gspm render --integrator path` renders with the same
// spp, seed and size: the cache adds nothing to the pixels.
TEST_F(ReferenceCommand, IsThePathTracersRender) {
  const std::string size = " -q --spp 3 --seed 7 --resolution 16x12";
  ASSERT_EQ(gspm("reference scenes/cornell-box.json -o " + out("ref.exr") + size).exitCode, 0);
  ASSERT_EQ(
      gspm("render scenes/cornell-box.json --integrator path -o " + out("pt.exr") + size).exitCode,
      0);
  const Image ref = readImage(out("ref.exr")), pt = readImage(out("pt.exr"));
  ASSERT_EQ(ref.width, 16);
  ASSERT_EQ(ref.height, 12);
  ASSERT_EQ(ref.pixels.size(), pt.pixels.size());
  for (size_t i = 0; i < ref.pixels.size(); ++i) ASSERT_EQ(ref.pixels[i], pt.pixels[i]) << i;
}

TEST_F(ReferenceCommand, HelpExplainsEveryFlag) {
  const CommandRun top = gspm("--help");
  EXPECT_NE(top.out.find("reference"), std::string::npos) << top.out;
  const CommandRun r = gspm("reference --help");
  EXPECT_EQ(r.exitCode, 0);
  for (const char* flag : {"--spp", "--resolution", "--seed", "--threads", "--output", "--quiet",
                           "GSPM_CACHE_DIR", "XDG_CACHE_HOME"})
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag << "\n" << r.out;
}

}  // namespace
}  // namespace gspm
