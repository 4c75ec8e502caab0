// The stability suite's bad-input scenes through the gspm binary: `gspm
// render` on a mesh with NaN, Inf or out-of-range coordinates prints one line
// naming the file and exits 2; `gspm stability` exits 0 on a stable case.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/run_gspm.hpp"
#include "tests/support/scratch_folder.hpp"

namespace gspm {
namespace {

namespace fs = std::filesystem;

using test::CommandRun;
using test::lineCount;
using test::slurp;
constexpr auto& gspm = test::runGspm;

class BadMesh : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(BadMesh, RenderGivesOneLineAndExitCodeTwo) {
  const auto [scene, names] = GetParam();
  const fs::path outDir = test::freshFolder("gspm-stability-bad");
  const CommandRun r = gspm(std::string("render scenes/extreme/") + scene + " --quiet -o " +
                            (outDir / "x.exr").string());
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(names), std::string::npos) << "names '" << names << "': " << r.err;
  EXPECT_TRUE(fs::is_empty(outDir)) << "no output on bad input";
}

INSTANTIATE_TEST_SUITE_P(
    Extreme, BadMesh,
    ::testing::Values(
        std::pair{"bad-nan-vertex.json", "nan-vertex.obj:5: vertex 3 has a non-finite coordinate"},
        std::pair{"bad-inf-vertex.json", "inf-vertex.obj:5: vertex 3 has a non-finite coordinate"},
        std::pair{"bad-overflow-vertex.json", "overflow-vertex.obj"},
        std::pair{"bad-transform-overflow.json", "/shapes/0"}),
    test::FileStemName());

TEST(StabilityCommand, StableCaseExitsZeroAndWritesJson) {
  const fs::path json = test::freshFolder("gspm-stability-json") / "stability.json";
  const CommandRun r = gspm(
      "stability --case wall-foot --case bad-nan-vertex --points 2 --samples geodesic:145 --json " +
      json.string());
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("wall-foot"), std::string::npos) << r.out;
  EXPECT_NE(slurp(json).find("\"max_rel_err\""), std::string::npos);
}

TEST(StabilityCommand, BadFlagExitsTwo) {
  EXPECT_EQ(gspm("stability --json /nonexistent-dir/x.json").exitCode, 2);
}

// Issue 14: an unknown --case ran nothing and exited 0 with "0 rows".
TEST(StabilityCommand, UnknownCaseExitsTwoAndListsTheCases) {
  const fs::path json = test::freshFolder("gspm-stability-bad-case") / "stability.json";
  fs::remove(json);
  const CommandRun r =
      gspm("stability --case wall-foot --case nonexistent --points 2 --json " + json.string());
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("gspm: --case: unknown case 'nonexistent' (the cases: "), std::string::npos)
      << r.err;
  for (const char* name : {"wall-foot", "cornell", "bad-nan-vertex"})
    EXPECT_NE(r.err.find(name), std::string::npos) << name << ": " << r.err;
  EXPECT_EQ(r.out.find("rows"), std::string::npos) << "nothing ran: " << r.out;
  EXPECT_FALSE(fs::exists(json));
}

}  // namespace
}  // namespace gspm
