// The numerical stability suite behind `gspm stability` (issue 6): every case
// of stability_cases.hpp through the float projection gather, the double
// projection gather, the ray gather, a brute-force double-precision ray cast
// of the same directions ("reference": the dome's own quadrature with exact
// visibility) and, where one exists, Lambert's exact answer. One row per case
// and comparison, each with a verdict against the thresholds below.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "verify/stability_cases.hpp"

namespace gspm {

// What "stable" means here (docs/stability.md explains each figure).
struct StabilityThresholds {
  double floatVsDouble = 1e-4;  // max relative irradiance difference, float vs double projection
  double agreement = 0.999;     // projection vs rays: fraction of samples on the same triangle
  double analyticSlack = 1e-4;  // beyond the dome's quadrature error, relative to E
  double sameImage =
      1e-3;  // scaled/translated Cornell box vs the original: mean relative difference
};

struct StabilitySuiteOptions {
  std::string samples = "geodesic:2113";
  StabilityCaseOptions cases;
  StabilityThresholds thresholds;
  // Run only the cases with these names (empty: all); a name that is no
  // case is an InputError naming --case (gspm stability's flag) and listing them.
  std::vector<std::string> only;
};

struct StabilityRow {
  std::string caseName;
  std::string method;  // "projection vs rays", "rays vs analytic", "loader", ...
  double maxRelErr = 0.0, p99RelErr = 0.0, meanRelErr = 0.0;  // over gather points
  double agreement = 1.0;  // fraction of samples on the same triangle (1 where it does not apply)
  uint64_t nonFinite = 0;  // NaN or Inf in any output the row looked at
  bool ok = true;
  std::string note;  // why a row passes on an exemption, or what failed
};

struct StabilityReport {
  std::string samples;
  std::vector<StabilityRow> rows;
  double seconds = 0.0;
  bool allOk() const;
};

// Runs the suite on the calling thread (photon passes may use TBB workers).
StabilityReport runStabilitySuite(const StabilitySuiteOptions& options);

// {"samples", "seconds", "ok", "rows": [{"case", "method", "max_rel_err",
// "p99_rel_err", "agreement", "nonfinite", "ok", "mean_rel_err", "note"}]}
nlohmann::json toJson(const StabilityReport& report);

// The table as text, one row per line, with a header.
std::string formatStabilityTable(const StabilityReport& report);

}  // namespace gspm
