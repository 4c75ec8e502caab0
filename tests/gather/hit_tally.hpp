// Sample-by-sample comparison of two gathers' hits, shared by the gather tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "gather/gather.hpp"

namespace gspm::test {

struct Tally {
  uint64_t same = 0, total = 0, badHeights = 0, nonFinite = 0;
  double fraction() const { return total ? double(same) / double(total) : 1.0; }
};

// Counts samples with the same triangle, and among those heights that differ
// by more than `heightTolerance` (relative); a hit must have a finite positive
// height and a miss an infinite one.
inline void compare(const GatherHits& a, const GatherHits& b, double heightTolerance, Tally& t) {
  ASSERT_EQ(a.triangle.size(), b.triangle.size());
  ASSERT_EQ(a.height.size(), a.triangle.size());
  for (size_t i = 0; i < a.triangle.size(); ++i) {
    ++t.total;
    for (const GatherHits* h : {&a, &b}) {
      if (h->triangle[i] != kNoTriangle && !(std::isfinite(h->height[i]) && h->height[i] > 0.0f))
        ++t.nonFinite;
      if (h->triangle[i] == kNoTriangle && h->height[i] != kInfinity) ++t.nonFinite;
    }
    if (a.triangle[i] != b.triangle[i]) continue;
    ++t.same;
    if (a.triangle[i] == kNoTriangle) continue;
    const double ha = a.height[i], hb = b.height[i];
    if (std::abs(ha - hb) > heightTolerance * std::max(ha, hb)) ++t.badHeights;
  }
}

}  // namespace gspm::test
