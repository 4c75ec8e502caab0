// The Sillion & Puech grid extended to the whole gradient plane (DESIGN.md
// 3.2, paper section 4): vertical lines u_i = tan(i da), horizontal lines
// v_j = tan(j db), samples at their crossings, each weighted by the exact
// cosine-weighted solid angle of its cell.
#pragma once

#include <string>

#include "gather/sample_set.hpp"

namespace gspm {

// i = -mu..mu, j = -mv..mv: (2mu+1)(2mv+1) samples. da = pi / (2mu + 1), so
// the cell of sample i spans [tan((i - 1/2) da), tan((i + 1/2) da)] and the
// outermost cells reach the horizon: the cells tile the infinite plane and
// the weights sum to pi exactly (db likewise).
enum class GridWeights { Exact, Plain };

// What a spec may ask for (sample_set_factory.hpp): mu, mv in 1..2000, or
// a count in 9..1000000 (the nearest grid is taken).
inline constexpr int kSillionPuechMaxM = 2000;
inline constexpr int kSillionPuechMinCount = 9;
inline constexpr int kSillionPuechMaxCount = 1000000;

struct SillionPuechParams {
  int mu = 5;
  int mv = 6;
  // Exact: each cell's cosine-weighted solid angle. Plain: cos theta_i scaled
  // to sum to pi -- right only for samples evenly spread over the
  // hemisphere, which these are not (offered to measure what that costs).
  GridWeights weights = GridWeights::Exact;
};

inline int sillionPuechCount(const SillionPuechParams& p) {
  return (2 * p.mu + 1) * (2 * p.mv + 1);
}

// The grid nearest to `count` samples among (2m+1)^2 and (2m+1)(2m+3)
// (the paper's 145, 365, 685, 1301, 2113 give 11x13, 19x19, 25x27, 35x37,
// 45x47 = 143, 361, 675, 1295, 2115).
SillionPuechParams sillionPuechNearest(int count);

// Canonical spec, e.g. "sillion-puech:mu=5,mv=6,weights=exact".
std::string sillionPuechName(const SillionPuechParams& params);

// Line-ordered: every sample on a vertical line (u = u_i, samples by
// increasing v, unevenly spaced: step 0), no horizontal lines. Sample order:
// i = -mu..mu, then j = -mv..mv.
SampleSet makeSillionPuech(const SillionPuechParams& params);

}  // namespace gspm
