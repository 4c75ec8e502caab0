// The pure parts of `gspm sweep`: one row per run (its settings, its stage
// times, its error against the reference), the rows of one setting over
// several seeds folded into one, the Pareto front of error against time, the
// recommended setting for a time budget or a target error, and the files that
// hold them (sweep.csv, sweep.json, index.html). Nothing here renders: the
// orchestration is apps/sweep_command.cpp.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "verify/image_metrics.hpp"

namespace gspm {

// What one curve point is rendered with. The path tracer's baseline has
// integrator "path" and no photons, samples or gather.
struct SweepSetting {
  std::string integrator = "photon";  // "photon" or "path"
  int64_t photons = 0;
  std::string samples;  // e.g. "geodesic:145"
  std::string gather;   // "projection" or "rays"
  int spp = 1;

  // "photon-1e+05-geodesic_145-projection-4spp", "path-64spp": file-name safe.
  std::string id() const;
  // The curve it belongs to: "projection geodesic:145", "path tracer".
  std::string curve() const;
  bool operator==(const SweepSetting&) const = default;
};

// Seconds of each stage of one run (RenderStats' stage names in comments).
struct StageSeconds {
  double photonTrace = 0.0;  // photon_trace
  double kdBuild = 0.0;      // photon_build: the kd-trees
  double precompute = 0.0;   // irradiance_precompute
  double render = 0.0;       // render: the image, gathers included
  double gatherCpu = 0.0;    // gather_cpu: CPU seconds inside gathers, summed over threads
  double total = 0.0;        // prepare + render (not the scoring or the writing of files)
};

struct SweepRun {
  SweepSetting setting;
  uint64_t seed = 0;
  bool ok = false;
  std::string error;  // why it failed (ok == false)
  StageSeconds seconds;
  ImageMetrics metrics;
  // The run's files relative to the sweep folder: runs/<id>.exr|.png, runs/<id>-diff.png.
  std::string exr, png, diffPng;

  std::string id() const;  // setting.id() + "-seed<seed>"
};

// One setting over its seeds: means of time and error, and (with two or
// more seeds) the split of the error into bias^2 and variance.
struct SweepAggregate {
  SweepSetting setting;
  int runs = 0;  // finished runs averaged
  double meanTotal = 0.0;
  double meanMetric = 0.0;  // of the sweep's chosen metric
  std::optional<BiasVariance> split;
};

// The metrics a sweep can rank by: "rmse", "rel_mse", "mae", "max_error" and
// the same with "masked_" in front (without the pixels that see a light).
const std::vector<std::string>& sweepMetricNames();
// Throws std::invalid_argument for a name not in sweepMetricNames().
double metricValue(const ImageMetrics& m, const std::string& metric);

// A point of the error-against-time plane: the rows the front and the
// recommendation are chosen from (one per run, or one per setting).
struct SweepPoint {
  SweepSetting setting;
  double seconds = 0.0;
  double error = 0.0;
};

// Indices of the points no other point beats in both time and error (equal
// in one and better in the other counts as beaten), sorted by time. Points
// with a time or an error that is not finite are left out.
std::vector<size_t> paretoFront(const std::vector<SweepPoint>& points);

struct Recommendation {
  bool found = false;
  size_t point = 0;  // index into the points
  std::string why;   // one sentence: the curve, the point, the numbers
};

// The front's lowest-error point that takes at most `budget` seconds.
Recommendation recommendForBudget(const std::vector<SweepPoint>& points, double budget,
                                  const std::string& metric);
// The front's fastest point whose error is at most `target`.
Recommendation recommendForTarget(const std::vector<SweepPoint>& points, double target,
                                  const std::string& metric);

// Everything a sweep's files say.
struct SweepReport {
  std::string scene;
  int width = 0, height = 0;
  int threads = 0;
  std::string reference;     // the reference EXR
  std::string referenceId;   // hash of its pixels: --resume keeps only runs against the same one
  std::string referencePng;  // relative to the sweep folder
  std::string metric = "masked_rmse";
  std::vector<SweepRun> runs;
  std::vector<SweepAggregate> aggregates;  // with --seeds > 1
  std::vector<SweepPoint> points;          // what the front is drawn over
  std::vector<size_t> front;
  std::optional<Recommendation> recommendation;
  std::string recommendationAsked;  // "budget 2 s" / "target error 0.01"
};

// sweep.csv: a header, then one line per run and one per aggregate (the
// "kind" column says which); the columns are sweepCsvColumns().
const std::vector<std::string>& sweepCsvColumns();
std::string sweepCsv(const SweepReport& report);
// sweep.json: {"scene", "resolution", "threads", "reference", "reference_id",
// "metric", "runs": [...], "aggregates": [...], "pareto_front": [...],
// "recommendation"}; each run {"id", "setting": {...}, "seed", "ok",
// "error", "seconds": {...}, "metrics": toJson(ImageMetrics), "files"}.
nlohmann::json sweepJson(const SweepReport& report);
nlohmann::json toJson(const SweepSetting& s);
SweepSetting settingFromJson(const nlohmann::json& j);
// A run back from sweep.json (for --resume); throws nlohmann's errors on a bad row.
SweepRun runFromJson(const nlohmann::json& j);
// index.html: the plot, the sortable table, each run's image beside the
// reference and the difference image; relative links only, no network.
std::string sweepHtml(const SweepReport& report, const std::string& plotPng);

// Hex FNV-1a 64 of the image's size and float bytes: names a reference.
std::string imageId(const Image& image);

}  // namespace gspm
