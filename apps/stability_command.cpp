// gspm stability: the numerical stability suite (verify/stability_suite.hpp)
// -- every extreme case through the float and double projection gathers, the
// ray gather, a double-precision reference and Lambert's exact answer; prints
// the table, optionally writes it as JSON, exits 1 if any verdict fails.
#include <cstdio>
#include <filesystem>

#include "apps/command.hpp"
#include "apps/output_checks.hpp"
#include "apps/scene_flags.hpp"
#include "engine/error.hpp"
#include "engine/image_io.hpp"
#include "verify/stability_suite.hpp"

namespace gspm::app {

namespace {

struct StabilityArgs {
  std::string jsonPath;
  StabilitySuiteOptions suite;
  bool quiet = false;
};

int runStability(StabilityArgs& a) {
  if (!a.jsonPath.empty()) checkOutputFile(a.jsonPath, "--json");
  if (!std::filesystem::is_directory(a.suite.cases.scenesDir))
    throw InputError("--scenes", "", "'" + a.suite.cases.scenesDir + "' is not a directory");
  const StabilityReport report = runStabilitySuite(a.suite);
  const std::string table = formatStabilityTable(report);
  if (!a.quiet) std::fputs(table.c_str(), stdout);
  size_t failed = 0;
  for (const StabilityRow& r : report.rows) failed += !r.ok;
  std::printf("%s: %zu rows, %zu failed, samples %s, %.1f s\n",
              report.allOk() ? "stable" : "UNSTABLE", report.rows.size(), failed,
              report.samples.c_str(), report.seconds);
  if (a.quiet && failed)
    for (const StabilityRow& r : report.rows)
      if (!r.ok)
        std::printf("FAIL %s / %s: %s\n", r.caseName.c_str(), r.method.c_str(), r.note.c_str());
  if (!a.jsonPath.empty()) writeTextAtomically(a.jsonPath, toJson(report).dump(2) + "\n");
  return report.allOk() ? 0 : 1;
}

}  // namespace

Command addStabilityCommand(CLI::App& app) {
  auto args = std::make_shared<StabilityArgs>();
  args->suite.cases.scenesDir = defaultScenesDir();
  CLI::App* cmd = app.add_subcommand("stability",
                                     "run the numerical stability suite: extreme cases through "
                                     "projection (float, double), rays and "
                                     "Lambert's formula; exit code 1 if any verdict fails");
  cmd->add_option("--json", args->jsonPath, "write the rows as JSON");
  cmd->add_option("--samples", args->suite.samples,
                  "sample set of the gathers (default geodesic:2113)");
  cmd->add_option("--points", args->suite.cases.pointsPerCase,
                  "random points per case, on top of the designed ones (default 48)")
      ->transform(intSetting(kGatherPoints));
  addSettingOption(*cmd, "seed", args->suite.cases.seed, "of the random points; default 1");
  cmd->add_option("--case", args->suite.only, "run only this case (repeatable)");
  cmd->add_option("--scenes", args->suite.cases.scenesDir, "the repository's scenes/ folder")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "print only the summary and the failed rows");
  return {cmd, [args] { return runStability(*args); }};
}

}  // namespace gspm::app
