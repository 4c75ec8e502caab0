// The paper's geodesic dome on the gradient space (DESIGN.md 3.1): the nodes
// of a subdivided square pyramid, on vertical and horizontal lines, with
// exact cell weights from Lambert's formula or the paper's plain cos weights.
#pragma once

#include <optional>
#include <string>

#include "gather/sample_set.hpp"

namespace gspm {

enum class DomeWeights { Exact, Plain };

// The frequencies and shapes a spec may ask for (sample_set_factory.hpp):
// n = 1000 is 1998001 samples (24 bytes each in the set, more per gather
// thread).
inline constexpr int kDomeMinFrequency = 2;
inline constexpr int kDomeMaxFrequency = 1000;
// a in [kDomeMinShape, kDomeMaxShape]: far below 0.01 the cells' Lambert
// weights round to 0 (a = 1e-30) and the float positions coincide (1e-300).
inline constexpr double kDomeMinShape = 0.01;
inline constexpr double kDomeMaxShape = 100.0;

struct GeodesicDomeParams {
  int frequency = 9;  // n in kDomeMinFrequency..kDomeMaxFrequency
  double shape =
      0.70710678118654752440;  // a: base corners at (+-a, +-a, 0); 1/sqrt(2) = octahedron
  DomeWeights weights = DomeWeights::Exact;
};

// 2n(n-1)+1: 145, 365, 685, 1301, 2113 for n = 9, 14, 19, 26, 33 (fits an
// int for n <= 32768).
inline int geodesicDomeCount(int frequency) {
  return 2 * frequency * (frequency - 1) + 1;
}
// The frequency whose dome has `count` samples, if there is one (any int).
std::optional<int> geodesicDomeFrequency(int count);

// Canonical spec of a dome, e.g. "geodesic:n=9,a=0.707106781,weights=exact".
std::string geodesicDomeName(const GeodesicDomeParams& params);

// Sample order: vertical lines by increasing u (each by increasing v), then
// horizontal lines by increasing v (each by increasing u). Window W = a(n-1).
SampleSet makeGeodesicDome(const GeodesicDomeParams& params);

}  // namespace gspm
