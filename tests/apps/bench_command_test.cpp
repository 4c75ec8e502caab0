// `gspm bench gather` as a user runs it, kept small (two scenes, one sample
// set, five points, one repetition): the JSON has a row per scene, method and
// lookup with a positive time, and the ratios; --write-scenes writes files
// that gspm compare reads; --help explains every flag.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "tests/support/run_gspm.hpp"
#include "tests/support/scratch_folder.hpp"

namespace gspm {
namespace {

namespace fs = std::filesystem;

using test::CommandRun;
using test::slurp;
constexpr auto& gspm = test::runGspm;

fs::path scratch(const std::string& name) {
  return test::freshFolder("gspm-bench-" + name);
}

TEST(BenchGather, QuickRunWritesRowsWithPositiveTimes) {
  const fs::path d = scratch("json");
  const fs::path json = d / "bench.json";
  const CommandRun r = gspm(
      "bench gather --scenes cornell,sphere-1k --samples geodesic:145 --points 5 "
      "--repetitions 1 --quiet --json " +
      json.string());
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_TRUE(r.err.empty()) << "--quiet: " << r.err;
  EXPECT_NE(r.out.find("sphere-1k"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  ASSERT_EQ(j.at("rows").size(), 8u) << "2 scenes x 1 set x 2 methods x (visibility, lookup)";
  std::set<std::tuple<std::string, std::string, bool>> seen;
  for (const nlohmann::json& row : j.at("rows")) {
    for (const char* key : {"scene", "triangles", "samples", "method", "us_per_point", "lookup",
                            "nodes_visited", "polygons_projected", "samples_written"})
      EXPECT_TRUE(row.contains(key)) << key << " in " << row.dump();
    EXPECT_GT(row.at("us_per_point").get<double>(), 0.0) << row.dump();
    EXPECT_EQ(row.at("samples"), "geodesic:145");
    seen.insert({row.at("scene").get<std::string>(), row.at("method").get<std::string>(),
                 row.at("lookup").get<bool>()});
    if (row.at("scene") == "sphere-1k") {
      EXPECT_EQ(row.at("triangles"), 38 + 960);
    }
    if (row.at("scene") == "cornell") {
      EXPECT_EQ(row.at("triangles"), 38);
    }
  }
  EXPECT_EQ(seen.size(), 8u) << "each scene, method and lookup once";
  ASSERT_EQ(j.at("ratios").size(), 2u);
  for (const nlohmann::json& ratio : j.at("ratios")) {
    EXPECT_GT(ratio.at("visibility").get<double>(), 0.0) << ratio.dump();
    EXPECT_GT(ratio.at("lookup").get<double>(), 0.0) << ratio.dump();
  }
}

TEST(BenchGather, WrittenScenesLoadInCompare) {
  const fs::path d = scratch("scenes");
  const CommandRun w = gspm("bench gather --scenes sphere-1k --quiet --write-scenes " + d.string());
  ASSERT_EQ(w.exitCode, 0) << w.err;
  ASSERT_TRUE(fs::exists(d / "sphere-1k.json"));
  ASSERT_TRUE(fs::exists(d / "sphere-1k.obj"));
  const CommandRun c = gspm("compare " + (d / "sphere-1k.json").string() +
                            " --points 5 --samples geodesic:145 --radiance emission --quiet");
  EXPECT_EQ(c.exitCode, 0) << c.err;
  EXPECT_NE(c.out.find("agreement"), std::string::npos) << c.out;
}

TEST(BenchGather, BadInputExitsTwo) {
  EXPECT_EQ(gspm("bench gather --scenes sphere-2k --quiet").exitCode, 2);
  EXPECT_EQ(gspm("bench gather --samples geodesic:146 --scenes cornell --quiet").exitCode, 2);
  EXPECT_EQ(gspm("bench gather --scenes cornell --json /no/such/dir/x.json --quiet").exitCode, 2);
  EXPECT_EQ(gspm("bench gather --write-scenes /no/such/dir --quiet").exitCode, 2);
  EXPECT_EQ(gspm("bench").exitCode, 2) << "bench needs a subcommand";
}

TEST(BenchGather, HelpExplainsEveryFlag) {
  const CommandRun r = gspm("bench gather --help");
  EXPECT_EQ(r.exitCode, 0);
  for (const char* flag : {"--scenes", "--samples", "--points", "--repetitions", "--json", "--seed",
                           "--threads", "--write-scenes", "--scenes-dir", "--quiet"})
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
  EXPECT_NE(gspm("--help").out.find("bench"), std::string::npos);
}

}  // namespace
}  // namespace gspm
