// gspm bench gather: microseconds per gather point of the projection and the
// ray gather on one thread, on the Cornell box, the box with a tessellated
// sphere of 1k to 1M triangles and a heavily occluded box of boxes, at four
// geodesic sample counts, visibility alone and with the photon lookup
// (verify/gather_bench.hpp). --write-scenes writes those scenes as files
// instead (verify/scale_scenes.hpp).
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "apps/command.hpp"
#include "apps/scene_flags.hpp"
#include "engine/error.hpp"
#include "engine/image_io.hpp"
#include "verify/gather_bench.hpp"
#include "verify/scale_scenes.hpp"
#include "verify/stability_cases.hpp"

namespace gspm::app {

namespace {

struct BenchGatherArgs {
  std::string jsonPath, writeScenesDir, scenesDir;
  std::vector<std::string> scenes, samples;
  GatherBenchOptions bench;
  bool quiet = false;
};

void requireDirectoryOf(const char* flag, const std::string& path) {
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (!path.empty() && !dir.empty() && !std::filesystem::is_directory(dir))
    throw InputError(flag, "", "directory of '" + path + "' does not exist");
}

int runBenchGather(BenchGatherArgs& a) {
  const std::string cornell = (std::filesystem::path(a.scenesDir) / "cornell-box.json").string();
  if (!std::filesystem::is_regular_file(cornell))
    throw InputError("--scenes-dir", "", "'" + cornell + "' does not exist");
  std::vector<const ScaleSceneSpec*> specs;
  for (const std::string& name : a.scenes) specs.push_back(&scaleSceneSpec(name));
  if (specs.empty())
    for (const ScaleSceneSpec& s : scaleSceneSpecs()) specs.push_back(&s);

  if (!a.writeScenesDir.empty()) {
    if (!std::filesystem::is_directory(a.writeScenesDir))
      throw InputError("--write-scenes", "", "'" + a.writeScenesDir + "' is not a directory");
    for (const ScaleSceneSpec* spec : specs) {
      if (!a.quiet) std::fprintf(stderr, "writing %s\n", spec->name.c_str());
      for (const std::string& path : writeScaleScene(*spec, cornell, a.writeScenesDir))
        std::printf("%s\n", path.c_str());
    }
    return 0;
  }

  requireDirectoryOf("--json", a.jsonPath);
  a.bench.cornellPath = cornell;
  a.bench.scenes = a.scenes;
  a.bench.samples = a.samples;
  const bool terminal = ::isatty(STDERR_FILENO);
  if (!a.quiet)
    a.bench.progress = [terminal](const std::string& line) {
      // On a terminal one line rewritten in place; in a log one line each.
      if (terminal)
        std::fprintf(stderr, "\r\033[K%s", line.c_str());
      else
        std::fprintf(stderr, "%s\n", line.c_str());
    };
  const GatherBenchReport report = runGatherBench(a.bench);
  if (!a.quiet && terminal) std::fputs("\r\033[K", stderr);
  std::fputs(formatGatherBenchTable(report).c_str(), stdout);
  std::printf("\n%zu rows, %.1f s\n", report.rows.size(), report.seconds);
  if (!a.jsonPath.empty()) writeTextAtomically(a.jsonPath, toJson(report).dump(2) + "\n");
  return 0;
}

}  // namespace

Command addBenchCommand(CLI::App& app) {
  auto args = std::make_shared<BenchGatherArgs>();
  args->scenesDir = defaultScenesDir();
  CLI::App* bench = app.add_subcommand("bench", "benchmarks run from the command line");
  bench->require_subcommand(1);
  CLI::App* cmd = bench->add_subcommand(
      "gather",
      "time the projection and the ray gather per gather point on one thread (the thread's CPU "
      "time; same frames and sample sets), visibility alone and with the photon radiance "
      "lookup, on generated scenes of 38 to 1M triangles; medians of interleaved repetitions; "
      "prints a table");
  cmd->add_option("--scenes", args->scenes,
                  "comma-separated scenes to run (default all): " + scaleSceneNames())
      ->delimiter(',');
  cmd->add_option("--samples", args->samples,
                  "comma-separated sample sets (default "
                  "geodesic:145,geodesic:365,geodesic:1301,geodesic:2113)")
      ->delimiter(',');
  cmd->add_option("--points", args->bench.points,
                  "random surface gather points per scene (area-weighted; default 200)")
      ->transform(intSetting(kGatherPoints));
  cmd->add_option("--repetitions", args->bench.repetitions,
                  "timed repetitions, interleaved: each runs every pass of a scene in turn; "
                  "rows are their medians (default 5)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--json", args->jsonPath,
                  "also write the rows (one per scene, samples, method and lookup) and the "
                  "rays / projection ratios as JSON");
  addSettingOption(*cmd, "seed", args->bench.seed,
                   "of the gather points and their frames' rotations; default 0");
  addThreadsOption(*cmd, args->bench.setupThreads,
                   "for the setup (Embree BVH, photon pass); the timing is always on one thread");
  cmd->add_option("--write-scenes", args->writeScenesDir,
                  "write the selected scenes to this existing directory as NAME.json (+ NAME.obj) "
                  "for gspm compare / render, and exit without timing")
      ->type_name("DIR");
  cmd->add_option("--scenes-dir", args->scenesDir,
                  "the repository's scenes/ folder, where cornell-box.json is")
      ->capture_default_str();
  addQuietFlag(*cmd, args->quiet);
  return {bench, [args, cmd] { return cmd->parsed() ? runBenchGather(*args) : 1; }};
}

}  // namespace gspm::app
