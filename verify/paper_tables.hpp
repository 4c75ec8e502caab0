// The paper's two tables, measured by gspm (issue 5, behind `gspm tables`):
//   Table 1  noise of the final gather on the Figure 6 scene (a floor between
//            two emitting walls) for random, Poisson disc, Sillion & Puech and
//            geodesic dome samples: the standard deviation of the intensities
//            in the frame, as the paper reports it, and the error against the
//            exact irradiance from Lambert's formula;
//   Table 2  sampling time per gather point on the Cornell box, projection
//            gather and ray gather over the same samples, in one run.
// Renderer-free: one gather per pixel centre of the scene's camera, frame
// turned by a random angle per point, radiance = emission only.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/scene.hpp"

namespace gspm {

struct PaperTablesOptions {
  std::string scenesDir;  // the repository's scenes/ (paper/figure6.json, paper/cornell-box.json)
  bool table1 = true, table2 = true;
  std::vector<int> table1Counts = {145, 365, 1301, 2113};
  std::vector<int> table2Counts = {145, 685, 1301, 2113};
  int resolution = 128;  // Table 1: resolution^2 pixel centres of figure6.json's camera
  // Table 1's gather: "auto" (the projection, which takes every set),
  // "projection" or "rays". Both see the same triangles, so the figures agree.
  std::string table1Gather = "auto";
  size_t table2Points = 4000;  // Table 2: random Cornell-box surface points
  int table2Repeats = 5;       // timed passes; the fastest counts
  uint64_t seed = 1;           // rotations, points and the random sets' seed
  double domeShape = 0.0;      // the dome's shape a (DESIGN 3.1); 0: the default
  std::string imagesDir;  // if set: Table 1's intensity images as PNG, grey = I / 2 (and a montage)
};

struct PaperTableRow {
  int table = 1;
  std::string scheme;   // random | poisson | sillion-puech | geodesic
  std::string weights;  // pi/N | exact | plain
  int samples = 0;      // the column: the paper's count
  int actualSamples = 0;
  std::string set;     // canonical spec of the set used
  std::string gather;  // projection | rays
  // Table 1, intensities I = 255 E / Emax (Emax: the largest exact E in the frame)
  double stddev = 0.0;          // of I over the frame, as the paper reports
  double stddevResidual = 0.0;  // of I - I_exact: the noise alone
  double rmseAnalytic = 0.0;    // sqrt(mean (I - I_exact)^2)
  double bias = 0.0;            // mean (I - I_exact)
  // Table 2
  double msPerPoint = 0.0;
};

struct PaperTablesReport {
  std::vector<PaperTableRow> rows;
  size_t table1Points = 0, table2Points = 0;
  double table1EMax = 0.0;         // the scale of the intensities
  double table1ExactStddev = 0.0;  // std of I_exact over the frame: the smooth trend alone
  double seconds = 0.0;
};

// Runs the tables on the calling thread (single-threaded, for the timings).
PaperTablesReport runPaperTables(const PaperTablesOptions& options);

// {"table1_points", "table2_points", "emax", "exact_stddev", "seconds",
//  "rows": [{"table", "scheme", "weights", "samples", "stddev", "rmse_analytic",
//            "ms_per_point", "gather", "actual_samples", "set", "stddev_residual",
//            "bias"}]}; figures that do not apply are null.
nlohmann::json toJson(const PaperTablesReport& report);

// Both tables as Markdown, laid out like the paper's (schemes by counts).
std::string formatPaperTablesMarkdown(const PaperTablesReport& report);

}  // namespace gspm
