// The library side of `gspm bench gather`: microseconds per gather point of
// the projection and the ray gather on ONE thread (the calling one), with the
// same frames and sample sets, on the scale scenes (scale_scenes.hpp), for
// visibility alone and followed by the photon map's Lo lookup
// (PhotonMapRadiance), with each gather's work counts (GatherWork).
//
// The machine is shared and its speed swings: repetitions are interleaved
// (each repetition runs every pass of a scene in turn: for each sample set,
// projection then rays, visibility then with the lookup), so that the two
// methods see the same stretches of time; a row's time is the median of its
// repetitions. Times are the timing thread's CPU time (the wall clock's apart).
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace gspm {

struct GatherBenchOptions {
  std::vector<std::string> scenes;   // scale scene names; empty: all
  std::vector<std::string> samples;  // sample-set specs; empty: geodesic 145, 365, 1301, 2113
  std::string cornellPath;           // scenes/cornell-box.json
  size_t points = 200;               // randomSurfacePoints per scene
  int repetitions = 5;
  uint64_t seed = 0;     // of the points, their frames and the lookup's streams
  int setupThreads = 0;  // for the Embree BVH and the photon pass (0: all cores)
  // Progress, one line at a time ("sphere-1m: repetition 2/5, rays geodesic:2113 + lookup");
  // null: quiet.
  std::function<void(const std::string&)> progress;
};

struct GatherBenchRow {
  std::string scene;
  size_t triangles = 0;  // of the whole scene
  std::string samples;   // the set's spec as given, e.g. "geodesic:2113"
  size_t sampleCount = 0;
  std::string method;   // "projection" | "rays"
  bool lookup = false;  // visibility + the photon Lo lookup, or visibility alone
  // Microseconds per gather point of the timing thread's CPU time (the wall
  // clock also counts other processes' turns on a shared machine): the
  // median over repetitions, and each repetition's; and the wall clock's median.
  double usPerPoint = 0.0;
  std::vector<double> repetitionsUs;
  double wallUsPerPoint = 0.0;
  // Per gather point, means over the points (GatherWork; zeros where the method reports none).
  double nodesVisited = 0.0, polygonsProjected = 0.0, samplesWritten = 0.0;
};

struct GatherBenchScene {
  std::string name, description;
  size_t triangles = 0, points = 0;
  // Wall-clock seconds of the setup stages: "scene" (generate + finalize),
  // "embree" (BVH), "photons" (trace, map, irradiance lookup), "gathers"
  // (makeGather for every method and set), "points".
  std::vector<std::pair<std::string, double>> setupSeconds;
  double benchSeconds = 0.0;  // the timed passes (all repetitions)
};

struct GatherBenchReport {
  std::vector<GatherBenchScene> scenes;
  std::vector<GatherBenchRow> rows;  // scene, samples, method, then lookup false / true
  size_t points = 0;
  int repetitions = 0;
  double seconds = 0.0;  // the whole run
  // rays / projection of the medians for (scene, samples), or 0 if a row is missing.
  double ratio(const std::string& scene, const std::string& samples, bool lookup) const;
};

// Runs the benchmark; throws InputError on an unknown scene or sample set or
// an unreadable Cornell box file. Sets flush-to-zero on the calling thread.
GatherBenchReport runGatherBench(const GatherBenchOptions& options);

// The table: one line per (scene, samples, method), the ratio on the rays line.
std::string formatGatherBenchTable(const GatherBenchReport& report);

// {"points", "repetitions", "seconds", "scenes": [{"name", "description", "triangles",
// "setup_seconds": {...}}], "rows": [{"scene", "triangles", "samples", "method",
// "us_per_point", "wall_us_per_point", "lookup", "nodes_visited", "polygons_projected",
// "samples_written", "us_per_point_repetitions"}], "ratios": [{"scene", "triangles", "samples",
// "visibility", "lookup"}]} (ratios are rays / projection).
nlohmann::json toJson(const GatherBenchReport& report);

}  // namespace gspm
