// gspm sweep: error against run time over photon counts, gather sample sets,
// gather methods, spp and seeds, with the path tracer at equal times as a
// baseline. Loads the scene and builds Embree once; every run is a full
// photon pass + precompute + render timed per stage (a shared photon map
// would hide the cost that the photon count buys). After every run the
// tables and the page are rewritten (atomically), so Ctrl-C or a crash keeps
// every finished run and --resume continues. verify/sweep_report.hpp holds
// the rows, the Pareto front, the recommendation and the file formats.
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>

#include "apps/command.hpp"
#include "apps/integrators.hpp"
#include "apps/interrupt.hpp"
#include "apps/scene_flags.hpp"
#include "engine/error.hpp"
#include "engine/image_io.hpp"
#include "engine/progress.hpp"
#include "engine/renderer.hpp"
#include "gather/gather_settings.hpp"
#include "gather/sample_set_factory.hpp"
#include "photon/photon_render_settings.hpp"
#include "photon/render_settings_table.hpp"
#include "verify/difference_image.hpp"
#include "verify/emitter_mask.hpp"
#include "verify/image_inputs.hpp"
#include "verify/image_metrics.hpp"
#include "verify/reference_cache.hpp"
#include "verify/sweep_report.hpp"

extern char** environ;

namespace gspm::app {

namespace {

namespace fs = std::filesystem;

// Debian's python: the pyenv python3 first on PATH here has no matplotlib.
constexpr const char* kPython = "/usr/bin/python3";
// Path-tracer spp levels at most, spread over the photon runs' times.
constexpr int kPathLevels = 6;
constexpr int kMaxPathSpp = 1 << 16;

struct SweepArgs {
  std::string scene, out, reference, metric = "masked_rmse";
  std::string photons = "1e4,3e4,1e5,3e5,1e6";
  std::string samples = "geodesic:145,geodesic:365,geodesic:1301,geodesic:2113";
  std::string gather = "projection,rays";
  std::string spp = "4";
  std::string pathSpp;  // empty: chosen from the photon runs' times
  std::string plotScript = std::string(GSPM_SOURCE_DIR) + "/verify/plot_sweep.py";
  std::string python = kPython;
  std::optional<std::string> resolution;
  std::optional<uint64_t> seed;
  int seeds = 1;
  int threads = 0;
  bool resume = false, quiet = false;
  std::optional<double> budget, targetError;
};

std::vector<std::string> splitList(const std::string& text, const std::string& flag) {
  std::vector<std::string> items;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? comma : comma - start);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (item.empty())
      throw InputError(flag, "",
                       "expected a comma-separated list with no empty item, got '" + text + "'");
    items.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return items;
}

std::vector<int64_t> intList(const std::string& text, const std::string& flag,
                             const IntRange& range) {
  std::vector<int64_t> values;
  for (std::string item : splitList(text, flag)) {
    int64_t v = 0;
    const std::string error = parseIntSetting(item, range, v);
    if (!error.empty()) throw InputError(flag, "", error);
    if (std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
  }
  return values;
}

// The sweep's plan: every flag checked before anything is written.
struct Plan {
  std::vector<SweepSetting> photonSettings;
  std::vector<int64_t> pathSpp;  // empty: chosen after the photon runs
  std::vector<uint64_t> seeds;
  int width = 0, height = 0;
};

Plan makePlan(const SweepArgs& a, const Scene& scene) {
  Plan p;
  // The settings' ranges (a sweep of no photons is no sweep: from 1).
  const IntRange sppRange = findRenderSetting("spp")->range;
  const auto photons = intList(a.photons, "--photons", {1, findRenderSetting("photons")->range.hi});
  const auto spp = intList(a.spp, "--spp", sppRange);
  std::vector<std::string> samples;
  for (const std::string& s : splitList(a.samples, "--samples")) {
    try {
      checkSampleSetSpec(s);
    } catch (const InputError& e) {
      throw InputError("--samples", "", e.what());
    }
    samples.push_back(s);
  }
  std::vector<std::string> gathers;
  for (const std::string& g : splitList(a.gather, "--gather")) {
    if (g != "projection" && g != "rays")
      throw InputError("--gather", "", "unknown gather '" + g + "' (available: projection, rays)");
    gathers.push_back(g);
  }
  if (!a.pathSpp.empty()) p.pathSpp = intList(a.pathSpp, "--path-spp", sppRange);
  // Photons outermost and ascending: the cheap runs first, so an early
  // Ctrl-C still leaves a curve of every gather and sample count.
  for (int64_t n : photons)
    for (const std::string& g : gathers)
      for (const std::string& s : samples)
        for (int64_t k : spp) {
          SweepSetting st;
          st.photons = n;
          st.gather = g;
          st.samples = s;
          st.spp = int(k);
          p.photonSettings.push_back(st);
        }
  // Not seed 0 by default: references are rendered with seed 0 (gspm
  // reference), and a path run with the reference's seed repeats its first
  // samples, so its error would look smaller than it is.
  const uint64_t first = a.seed ? *a.seed : 1;
  for (int i = 0; i < a.seeds; ++i) p.seeds.push_back(first + uint64_t(i));
  SceneFlags sizeFlags;
  sizeFlags.resolution = a.resolution;
  std::tie(p.width, p.height) = imageSize(scene, sizeFlags);
  return p;
}

// What stays the same for every run of the sweep.
struct Context {
  const SweepArgs& args;
  Scene& scene;
  const EmbreeScene& embree;
  const LightSampler& lights;
  const Image& reference;
  const PixelMask& seesLight;
  fs::path dir;
  int width, height, threads;
  const std::atomic<bool>* cancel;  // InterruptGuard's flag: Ctrl-C or SIGTERM came
};

// Renders and scores one run; an exception (a bad setting found late, a file
// that cannot be written) is the run's error, not the sweep's. Returns
// nothing when Ctrl-C stopped the render: a partial image is not a run.
std::optional<SweepRun> runOne(Context& c, const SweepSetting& st, uint64_t seed) {
  SweepRun run;
  run.setting = st;
  run.seed = seed;
  try {
    RenderSettings& s = c.scene.settings;
    // The names were checked when the plan was made (makePlan).
    s.integrator = *enumFromName<IntegratorKind>(st.integrator);
    if (s.integrator == IntegratorKind::Photon) {
      s.parts.get<PhotonRenderSettings>().photons = st.photons;
      s.parts.get<GatherSettings>().samples = st.samples;
      s.parts.get<GatherSettings>().method = *enumFromName<GatherMethod>(st.gather);
    }
    s.spp = st.spp;
    s.seed = seed;
    RenderStats stats;
    const auto t0 = std::chrono::steady_clock::now();
    auto integrator = makeIntegrator(c.scene, c.embree, c.lights, /*quiet=*/true);
    runWithThreads(c.threads, [&] { integrator->prepare(stats); });
    RenderOptions opt = renderOptionsFrom(s);  // s.spp and s.seed: this run's (above)
    opt.threads = c.threads;
    opt.quiet = true;  // the sweep's own bar is the one on screen
    opt.cancel = c.cancel;
    RenderResult result;
    {
      StageTimer t(stats, "render");
      result = renderImage(Camera(c.scene, c.width, c.height), *integrator, opt);
    }
    const double total =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (result.cancelled) return std::nullopt;
    integrator->report(stats);
    run.seconds = {
        stats.time("photon_trace"), stats.time("photon_build"), stats.time("irradiance_precompute"),
        stats.time("render"),       stats.time("gather_cpu"),   total};
    run.metrics = measureError(result.image, c.reference, &c.seesLight, {run.id(), "reference"});
    run.exr = "runs/" + run.id() + ".exr";
    run.png = "runs/" + run.id() + ".png";
    run.diffPng = "runs/" + run.id() + "-diff.png";
    writeExrAndPng((c.dir / run.exr).string(), result.image,
                   {{"scene", c.args.scene},
                    {"sweep_run", run.id()},
                    {"seed", std::to_string(seed)},
                    {"total_time_s", std::to_string(total)}});
    // One scale for every run (1e-4 .. 1 of radiance), so the pictures compare.
    DifferenceImageOptions diff;
    diff.high = 1.0;
    writeDifferencePng((c.dir / run.diffPng).string(),
                       makeDifferenceImage(result.image, c.reference, diff));
    run.ok = true;
  } catch (const std::exception& e) {
    run.ok = false;
    run.error = e.what();
  }
  return run;
}

// The runs of a previous sweep in the same folder that --resume may keep:
// same scene, size and reference, finished, their image still there.
std::map<std::string, SweepRun> previousRuns(const fs::path& dir, const SweepReport& now) {
  std::map<std::string, SweepRun> kept;
  const fs::path json = dir / "sweep.json";
  if (!fs::exists(json)) return kept;
  nlohmann::json j;
  try {
    std::ifstream f(json);
    j = nlohmann::json::parse(f);
    if (j.at("reference_id") != now.referenceId || j.at("scene") != now.scene ||
        j.at("resolution") != nlohmann::json({now.width, now.height}))
      return kept;
    for (const auto& row : j.at("runs")) {
      SweepRun run = runFromJson(row);
      if (run.ok && fs::exists(dir / run.exr)) kept[run.id()] = run;
    }
  } catch (const std::exception& e) {
    throw InputError((dir / "sweep.json").string(), "",
                     std::string("--resume cannot read it: ") + e.what());
  }
  return kept;
}

// Seed means, bias^2 and variance of each setting with more than one
// finished run; the splits read the runs' EXRs once and are remembered.
void aggregate(SweepReport& r, const Context& c, std::map<std::string, BiasVariance>& splits,
               size_t seeds) {
  r.aggregates.clear();
  if (seeds < 2) return;
  std::vector<std::string> order;
  std::map<std::string, std::vector<const SweepRun*>> bySetting;
  for (const SweepRun& run : r.runs) {
    if (!run.ok) continue;
    const std::string id = run.setting.id();
    if (!bySetting.count(id)) order.push_back(id);
    bySetting[id].push_back(&run);
  }
  for (const std::string& id : order) {
    const auto& runs = bySetting[id];
    SweepAggregate a;
    a.setting = runs.front()->setting;
    a.runs = int(runs.size());
    for (const SweepRun* run : runs) {
      a.meanTotal += run->seconds.total / a.runs;
      a.meanMetric += metricValue(run->metrics, r.metric) / a.runs;
    }
    if (runs.size() == seeds) {
      const std::string key = id + "/" + std::to_string(runs.size());
      if (!splits.count(key)) {
        std::vector<Image> images;
        for (const SweepRun* run : runs) images.push_back(readImage((c.dir / run->exr).string()));
        const bool masked = r.metric.rfind("masked_", 0) == 0;
        splits[key] = splitBiasVariance(images, c.reference, masked ? &c.seesLight : nullptr);
      }
      a.split = splits[key];
    }
    r.aggregates.push_back(a);
  }
}

void refresh(SweepReport& r, const Context& c, std::map<std::string, BiasVariance>& splits,
             size_t seeds) {
  aggregate(r, c, splits, seeds);
  r.points.clear();
  if (seeds > 1) {
    for (const SweepAggregate& a : r.aggregates)
      r.points.push_back({a.setting, a.meanTotal, a.meanMetric});
  } else {
    for (const SweepRun& run : r.runs)
      if (run.ok)
        r.points.push_back({run.setting, run.seconds.total, metricValue(run.metrics, r.metric)});
  }
  r.front = paretoFront(r.points);
  const SweepArgs& a = c.args;
  if (a.budget) r.recommendation = recommendForBudget(r.points, *a.budget, r.metric);
  if (a.targetError) r.recommendation = recommendForTarget(r.points, *a.targetError, r.metric);
}

void writeTables(const SweepReport& r, const fs::path& dir) {
  writeTextAtomically((dir / "sweep.csv").string(), sweepCsv(r));
  writeTextAtomically((dir / "sweep.json").string(), sweepJson(r).dump(2) + "\n");
  writeTextAtomically((dir / "index.html").string(), sweepHtml(r, "error-vs-time.png"));
}

// Runs the plot script with Debian's python; false (and a line saying how to
// get it) when it could not draw.
bool plot(const SweepArgs& a, const fs::path& dir) {
  if (!fs::exists(a.plotScript)) {
    std::fprintf(stderr, "gspm: no plot: the script %s is missing (--plot-script)\n",
                 a.plotScript.c_str());
    return false;
  }
  const std::string json = (dir / "sweep.json").string();
  const std::string stem = (dir / "error-vs-time").string();
  std::vector<char*> argv = {
      const_cast<char*>(a.python.c_str()), const_cast<char*>(a.plotScript.c_str()),
      const_cast<char*>(json.c_str()), const_cast<char*>(stem.c_str()), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, a.python.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    std::fprintf(stderr,
                 "gspm: no plot: cannot run %s (install Debian's python3 and "
                 "python3-matplotlib: apt-get install python3-matplotlib)\n",
                 a.python.c_str());
    return false;
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 3)
    std::fprintf(stderr,
                 "gspm: no plot: %s has no matplotlib; install it with `apt-get install "
                 "python3-matplotlib`, then draw it with `%s %s %s %s`. Everything else is "
                 "written.\n",
                 a.python.c_str(), a.python.c_str(), a.plotScript.c_str(), json.c_str(),
                 stem.c_str());
  else
    std::fprintf(stderr, "gspm: no plot: %s %s failed; everything else is written\n",
                 a.python.c_str(), a.plotScript.c_str());
  return false;
}

// Path-tracer spp levels whose times span [lo, hi] seconds, given one spp's
// time: powers of two, thinned to at most kPathLevels.
std::vector<int64_t> pathLevels(double secondsPerSpp, double lo, double hi) {
  secondsPerSpp = std::max(secondsPerSpp, 1e-6);
  auto pow2 = [](double x) {
    int64_t p = 1;
    while (p < kMaxPathSpp && double(p) * 2 <= x) p *= 2;
    return p;
  };
  const int64_t first = pow2(lo / secondsPerSpp);
  int64_t last = pow2(hi / secondsPerSpp);
  if (double(last) * secondsPerSpp < hi && last < kMaxPathSpp) last *= 2;
  int64_t step = 2;
  auto count = [&] {
    int n = 0;
    for (int64_t s = first; s <= last; s *= step) ++n;
    return n;
  };
  while (count() > kPathLevels) step *= 2;
  // Stop at the first level that reaches the slowest photon run: a coarse
  // step would otherwise overshoot it by up to `step` times.
  std::vector<int64_t> levels;
  for (int64_t s = first; s <= last * step; s *= step) {
    levels.push_back(s);
    if (double(s) * secondsPerSpp >= hi || s >= kMaxPathSpp) break;
  }
  return levels;
}

std::string logLine(const SweepRun& run, const std::string& metric) {
  char buf[512];
  if (run.ok)
    std::snprintf(buf, sizeof buf, "%s: %.3f s, %s %.5g", run.id().c_str(), run.seconds.total,
                  metric.c_str(), metricValue(run.metrics, metric));
  else
    std::snprintf(buf, sizeof buf, "%s: FAILED: %s", run.id().c_str(), run.error.c_str());
  return buf;
}

int runSweep(const SweepArgs& a) {
  // Every check before the first file: bad flags leave nothing behind.
  if (std::find(sweepMetricNames().begin(), sweepMetricNames().end(), a.metric) ==
      sweepMetricNames().end()) {
    std::string names;
    for (const auto& n : sweepMetricNames()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("--metric", "",
                     "unknown metric '" + a.metric + "' (available: " + names + ")");
  }
  if (a.budget && !(*a.budget > 0.0 && std::isfinite(*a.budget)))
    throw InputError("--budget", "", "must be a positive number of seconds");
  if (a.targetError && !(*a.targetError > 0.0 && std::isfinite(*a.targetError)))
    throw InputError("--target-error", "", "must be a positive number");
  if (a.seeds < 1 || a.seeds > 1000) throw InputError("--seeds", "", "must be in 1..1000");
  const fs::path dir = a.out;
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError("--out", "", a.out + " exists and is not a folder");
  if (fs::exists(dir / "sweep.json") && !a.resume)
    throw InputError("--out", "",
                     a.out +
                         " already holds a sweep: --resume continues it, or choose another "
                         "--out");
  // Ctrl-C or SIGTERM before the first run (loading, the reference): one
  // line and exit 128 + the signal at once; from the runs on, the current
  // run stops, the finished ones stay in the tables, and the exit code is
  // the same (130 or 143).
  InterruptGuard interrupt("before the sweep's first run");
  SceneFlags sceneFlags;
  sceneFlags.quiet = true;
  Scene scene = loadSceneWithFlags(a.scene, sceneFlags);
  const Plan plan = makePlan(a, scene);
  const int threads = effectiveThreads(a.threads);
  // Without --reference: gspm reference's cached image of this scene and
  // size (rendered first, once, when the cache has none).
  std::string referencePath = a.reference;
  Image reference;
  if (a.reference.empty()) {
    ReferenceSettings rs;
    rs.width = plan.width;
    rs.height = plan.height;
    ReferenceOptions ro;
    ro.quiet = a.quiet;
    Reference cached = loadOrRenderReference(a.scene, rs, threads, ro);
    referencePath = cached.path;
    reference = std::move(cached.image);
    if (!a.quiet)
      std::fprintf(stderr, "gspm: reference %s (%s, %.1f s)\n", referencePath.c_str(),
                   cached.cached ? "from the cache" : "rendered", cached.seconds);
  } else {
    reference = readReferenceImage(a.reference, "--reference", plan.width, plan.height,
                                   "the sweep renders " + std::to_string(plan.width) + "x" +
                                       std::to_string(plan.height) + " (--resolution)");
  }

  // Everything written from here on is written in full or not at all.
  interrupt.keepResults();
  fs::create_directories(dir / "runs");
  EmbreeScene embree(scene, threads);
  LightSampler lights(scene);
  const PixelMask seesLight = emitterMask(scene, embree, plan.width, plan.height);
  writePng((dir / "reference.png").string(), reference, {{"reference", referencePath}});

  SweepReport report;
  report.scene = a.scene;
  report.width = plan.width;
  report.height = plan.height;
  report.threads = threads;
  report.reference = referencePath;
  report.referenceId = imageId(reference);
  report.referencePng = "reference.png";
  report.metric = a.metric;
  if (a.budget) report.recommendationAsked = "budget " + formatNumber(*a.budget) + " s";
  if (a.targetError)
    report.recommendationAsked = "target " + a.metric + " " + formatNumber(*a.targetError);
  std::map<std::string, SweepRun> previous;
  if (a.resume) previous = previousRuns(dir, report);

  Context c{a,   scene,      embree,      lights,  reference,       seesLight,
            dir, plan.width, plan.height, threads, interrupt.flag()};
  std::map<std::string, BiasVariance> splits;
  const size_t nSeeds = plan.seeds.size();
  const size_t pathRunsPlanned =
      (plan.pathSpp.empty() ? size_t(kPathLevels) : plan.pathSpp.size()) * nSeeds;
  int resumed = 0, rendered = 0, failed = 0;
  bool interrupted = false;
  {
    ProgressBar bar("sweep", int64_t(plan.photonSettings.size() * nSeeds + pathRunsPlanned),
                    a.quiet);
    const auto say = [&](const std::string& line) {
      if (a.quiet) return;
      // Over the bar's line, which the painter redraws below it.
      std::fprintf(stderr, "%s%s\n", bar.visible() ? "\r\033[K" : "", line.c_str());
    };
    // Runs one setting for every seed; false once Ctrl-C stopped the sweep.
    const auto runSetting = [&](const SweepSetting& st) {
      for (uint64_t seed : plan.seeds) {
        if (interrupt.signal() != 0) return false;
        SweepRun probe;
        probe.setting = st;
        probe.seed = seed;
        if (auto it = previous.find(probe.id()); it != previous.end()) {
          report.runs.push_back(it->second);
          ++resumed;
          say("gspm: kept " + probe.id() + " (--resume)");
        } else {
          std::optional<SweepRun> run = runOne(c, st, seed);
          if (!run) return false;
          report.runs.push_back(*run);
          ++rendered;
          failed += !run->ok;
          say("gspm: " + logLine(*run, a.metric));
        }
        refresh(report, c, splits, nSeeds);
        writeTables(report, dir);
        bar.advance();
      }
      return true;
    };
    bool going = true;
    for (const SweepSetting& st : plan.photonSettings)
      if (!(going = runSetting(st))) break;

    // The baseline: the path tracer at spp levels whose times span the photon runs'.
    if (going) {
      std::vector<int64_t> levels = plan.pathSpp;
      if (levels.empty()) {
        SweepSetting one;
        one.integrator = "path";
        one.spp = 1;
        going = runSetting(one);
        double lo = INFINITY, hi = 0.0, perSpp = 0.0;
        for (const SweepRun& run : report.runs) {
          if (!run.ok) continue;
          if (run.setting.integrator == "photon") {
            lo = std::min(lo, run.seconds.total);
            hi = std::max(hi, run.seconds.total);
          } else if (run.setting == one) {
            perSpp = run.seconds.total;
          }
        }
        if (going && perSpp > 0.0 && hi > 0.0) {
          for (int64_t spp : pathLevels(perSpp, lo, hi))
            if (spp != 1) levels.push_back(spp);
        }
        bar.advance(int64_t(nSeeds));  // the probe took the place of a planned level
      }
      int64_t levelsRun = 0;
      for (int64_t spp : levels) {
        if (!going) break;
        SweepSetting st;
        st.integrator = "path";
        st.spp = int(spp);
        going = runSetting(st);
        ++levelsRun;
      }
      const int64_t planned = int64_t(pathRunsPlanned / nSeeds) - (plan.pathSpp.empty() ? 1 : 0);
      if (going && planned > levelsRun) bar.advance((planned - levelsRun) * int64_t(nSeeds));
    }
    interrupted = !going;
  }
  // Tables once more even when nothing ran (a --resume of a finished sweep).
  refresh(report, c, splits, nSeeds);
  writeTables(report, dir);
  const bool plotted = plot(a, dir);

  std::printf(
      "gspm sweep: %d runs rendered, %d kept from before, %d failed; wrote %s/sweep.csv, "
      "sweep.json, index.html%s\n",
      rendered, resumed, failed, a.out.c_str(),
      plotted ? ", error-vs-time.png and .svg" : " (no plot)");
  std::printf("Pareto front (%s against total seconds):\n", a.metric.c_str());
  for (size_t i : report.front) {
    const SweepPoint& p = report.points[i];
    std::printf("  %-48s %9.3f s  %.5g\n", p.setting.id().c_str(), p.seconds, p.error);
  }
  if (report.recommendation)
    std::printf("recommendation (%s): %s\n", report.recommendationAsked.c_str(),
                report.recommendation->why.c_str());
  if (interrupted || interrupt.signal() != 0) {
    std::fprintf(stderr,
                 "gspm: interrupted: %zu finished runs are kept in %s; run the same command with "
                 "--resume to continue\n",
                 report.runs.size(), a.out.c_str());
    return interrupt.exitCode();
  }
  return failed > 0 ? 1 : 0;
}

}  // namespace

Command addSweepCommand(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "error against run time over photon counts, gather samples, gather methods, spp and "
      "seeds; the path tracer at equal times as a baseline; tables, a plot, a page, the "
      "Pareto front and a recommended setting");
  cmd->add_option("scene", a->scene, "scene file (JSON), e.g. scenes/cornell-box.json")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out,
                  "folder for sweep.csv, sweep.json, error-vs-time.png/.svg, index.html and "
                  "runs/ (created if missing)")
      ->required();
  cmd->add_option("--photons", a->photons,
                  "comma-separated photon counts of the global map, e.g. 1e4,3e4,1e5")
      ->capture_default_str();
  cmd->add_option("--samples", a->samples,
                  "comma-separated gather sample sets; " + sampleSetSpecHelp())
      ->capture_default_str();
  cmd->add_option("--gather", a->gather, "comma-separated gather methods: projection, rays")
      ->capture_default_str();
  cmd->add_option("--spp", a->spp, "comma-separated samples per pixel of the photon runs")
      ->capture_default_str();
  cmd->add_option("--seeds", a->seeds,
                  "runs of every setting with seeds S, S+1, ...; 2 or more adds one row a "
                  "setting with mean time, mean error and bias^2/variance")
      ->capture_default_str();
  addSettingOption(*cmd, "seed", a->seed,
                   "the first run's; default 1: references use seed 0, and a run that shares "
                   "the reference's random numbers scores too well");
  addResolutionOption(*cmd, a->resolution);
  addThreadsOption(*cmd, a->threads);
  cmd->add_option("--reference", a->reference,
                  "converged reference EXR of the sweep's size to score against (default: gspm "
                  "reference's cached image of the scene at this size, rendered once if missing)");
  cmd->add_option("--path-spp", a->pathSpp,
                  "comma-separated spp of the path-tracer baseline (default: powers of two "
                  "whose times span the photon runs' times, from a 1-spp probe)");
  cmd->add_flag("--resume", a->resume,
                "keep the finished runs already in --out (same scene, size and reference) "
                "and render only the rest");
  auto* budget = cmd->add_option(
      "--budget", a->budget,
      "seconds a run may take: prints the lowest-error setting on the Pareto front within it");
  auto* target = cmd->add_option(
      "--target-error", a->targetError,
      "error to reach (in --metric): prints the fastest setting on the Pareto front that does");
  budget->excludes(target);
  // A list given twice: the last one counts (a script can append to a default command line).
  for (const char* list :
       {"--photons", "--samples", "--gather", "--spp", "--path-spp", "--threads"})
    cmd->get_option(list)->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  cmd->add_option("--metric", a->metric,
                  "error the plot, the front and the recommendation use: rmse, rel_mse, mae, "
                  "max_error, or masked_<one of them> (without the pixels that see a light, "
                  "whose anti-aliased edges dominate the full image's error)")
      ->capture_default_str();
  cmd->add_option("--plot-script", a->plotScript, "the plotting script")->capture_default_str();
  cmd->add_option("--python", a->python,
                  "python with matplotlib that runs the script (Debian's python3-matplotlib)")
      ->capture_default_str();
  addQuietFlag(*cmd, a->quiet);
  return {cmd, [a] { return runSweep(*a); }};
}

}  // namespace gspm::app
