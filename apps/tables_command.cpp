// gspm tables: the paper's Table 1 (noise of each sample set on the Figure 6
// scene, against Lambert's exact irradiance) and Table 2 (sampling time per
// gather point on the Cornell box, projection and rays) as measured by gspm
// (verify/paper_tables.hpp). Prints Markdown; --json writes the rows.
#include <cstdio>
#include <filesystem>

#include "apps/command.hpp"
#include "apps/output_checks.hpp"
#include "apps/scene_flags.hpp"
#include "engine/error.hpp"
#include "engine/image_io.hpp"
#include "gather/geodesic_dome.hpp"
#include "gather/sample_set_factory.hpp"
#include "verify/paper_tables.hpp"
#include "verify/stability_cases.hpp"

namespace gspm::app {

namespace {

struct TablesArgs {
  std::string jsonPath, only;
  PaperTablesOptions tables;
};

int runTables(TablesArgs& a) {
  if (!a.jsonPath.empty()) checkOutputFile(a.jsonPath, "--json");
  if (!std::filesystem::is_directory(a.tables.scenesDir))
    throw InputError("--scenes", "", "'" + a.tables.scenesDir + "' is not a directory");
  if (a.only == "1") a.tables.table2 = false;
  if (a.only == "2") a.tables.table1 = false;
  const PaperTablesReport report = runPaperTables(a.tables);
  std::fputs(formatPaperTablesMarkdown(report).c_str(), stdout);
  std::printf("\n%.1f s\n", report.seconds);
  if (!a.jsonPath.empty()) writeTextAtomically(a.jsonPath, toJson(report).dump(2) + "\n");
  return 0;
}

}  // namespace

Command addTablesCommand(CLI::App& app) {
  auto args = std::make_shared<TablesArgs>();
  args->tables.scenesDir = defaultScenesDir();
  CLI::App* cmd =
      app.add_subcommand("tables",
                         "measure the paper's Table 1 (noise of random, Poisson, Sillion & Puech "
                         "and geodesic samples on the "
                         "Figure 6 scene, with the RMSE against Lambert's exact irradiance) and "
                         "Table 2 (sampling time per "
                         "gather point on the Cornell box, projection and rays); prints Markdown");
  cmd->add_option("--json", args->jsonPath, "write the rows as JSON");
  cmd->add_option("--table", args->only, "run only table 1 or 2")->check(CLI::IsMember({"1", "2"}));
  cmd->add_option("--resolution", args->tables.resolution,
                  "Table 1: gather points per side of the frame (default 128)")
      ->transform(intSetting({4, 4096}));
  cmd->add_option("--gather", args->tables.table1Gather,
                  "Table 1's gather: auto (the projection gather, which takes every set), "
                  "projection or rays")
      ->check(CLI::IsMember({"auto", "projection", "rays"}));
  cmd->add_option("--points", args->tables.table2Points,
                  "Table 2: Cornell-box gather points (default 4000)")
      ->transform(intSetting(kGatherPoints));
  cmd->add_option("--repeats", args->tables.table2Repeats,
                  "Table 2: timed passes, the fastest counts (default 5)")
      ->transform(intSetting({1, 1000}));
  addSettingOption(*cmd, "seed", args->tables.seed,
                   "of the rotations, the points and the random sets; default 1");
  cmd->add_option("--dome-shape", args->tables.domeShape,
                  "the geodesic dome's shape a (DESIGN.md 3.1; default 0.70710678, the "
                  "octahedron): to measure how the dome's rows depend on it")
      ->check(CLI::Validator(
          [](const std::string& text) -> std::string {
            // The sample-set spec's own range for a (geodesic_dome.hpp).
            const std::string range = domeShapeRange();
            double a = 0.0;
            size_t used = 0;
            try {
              a = std::stod(text, &used);
            } catch (const std::exception&) {
              used = 0;
            }
            if (used == 0 || used != text.size())
              return "must be a number in " + range + ", got '" + text + "'";
            if (!(a >= kDomeMinShape) || a > kDomeMaxShape)
              return "must be in " + range + ", got " + text;
            return "";
          },
          "in " + domeShapeRange()));
  cmd->add_option(
      "--images", args->tables.imagesDir,
      "write Table 1's intensity images (PNG, one per scheme and count, and a montage) here");
  cmd->add_option("--scenes", args->tables.scenesDir, "the repository's scenes/ folder")
      ->capture_default_str();
  return {cmd, [args] { return runTables(*args); }};
}

}  // namespace gspm::app
