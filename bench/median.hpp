// The median of a benchmark's repetitions (the machine is shared and noisy:
// quote medians).
#pragma once

#include <algorithm>
#include <vector>

namespace gspm::bench {

inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace gspm::bench
