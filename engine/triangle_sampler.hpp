// Triangles of a scene chosen with probability proportional to a weight (an
// emitter's power, a surface's area), and a uniform point on the one chosen:
// the one area sampler of the light sampler, gspm compare's random gather
// points and the radiance lookup's error check.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/math.hpp"
#include "engine/scene.hpp"

namespace gspm {

// Barycentrics (b0, b1, b2) of a uniform point on a triangle from two
// uniform numbers in [0, 1) (the square-root parametrisation: b0 = 1 - sqrt
// u1). Any two of them, for any two vertices, give a uniform point too:
// the light sampler and the lookup's check use (b1, b2), gspm compare's
// random points (b0, b2) (kept so, for their streams of points).
struct Barycentrics {
  float b0, b1, b2;
};
inline Barycentrics uniformTriangleBarycentrics(float u1, float u2) {
  const float su = std::sqrt(u1);
  return {1.0f - su, su * (1.0f - u2), su * u2};
}

// A discrete distribution over indices 0..n-1 with the given weights; its
// cumulative sums normalised and kept as Real (float where a float number
// picks, as the light sampler's), the last one exactly 1.
template <typename Real>
class DiscreteDistribution {
 public:
  DiscreteDistribution() = default;
  explicit DiscreteDistribution(const std::vector<double>& weights) {
    double total = 0.0;
    for (double w : weights) total += w;
    double run = 0.0;
    cdf_.reserve(weights.size());
    pmf_.reserve(weights.size());
    for (double w : weights) {
      run += w;
      cdf_.push_back(static_cast<Real>(run / total));
      pmf_.push_back(static_cast<float>(w / total));
    }
    if (!cdf_.empty()) cdf_.back() = Real(1);
  }
  bool empty() const { return cdf_.empty(); }
  size_t size() const { return cdf_.size(); }
  // The index that u in [0, 1) falls on.
  size_t sample(Real u) const {
    return std::min<size_t>(size_t(std::upper_bound(cdf_.begin(), cdf_.end(), u) - cdf_.begin()),
                            cdf_.size() - 1);
  }
  float pmf(size_t i) const { return pmf_[i]; }

 private:
  std::vector<Real> cdf_;
  std::vector<float> pmf_;
};

// The scene's triangles with weight(t) > 0, picked in proportion to it.
template <typename Real>
class TriangleSampler {
 public:
  TriangleSampler() = default;
  template <typename Weight>
  TriangleSampler(const Scene& scene, Weight weight) {
    std::vector<double> weights;
    for (uint32_t t = 0; t < scene.triangleCount(); ++t) {
      const double w = weight(t);
      if (!(w > 0.0)) continue;
      triangles_.push_back(t);
      weights.push_back(w);
    }
    pick_ = DiscreteDistribution<Real>(weights);
  }
  // By area, among the triangles that pass keep(t).
  template <typename Keep>
  static TriangleSampler byArea(const Scene& scene, Keep keep) {
    return TriangleSampler(scene, [&](uint32_t t) {
      return keep(t) && scene.triangleArea[t] > 0.0f ? double(scene.triangleArea[t]) : 0.0;
    });
  }

  bool empty() const { return triangles_.empty(); }
  const std::vector<uint32_t>& triangles() const { return triangles_; }
  // The k-th of triangles() and the probability of picking it.
  uint32_t triangle(size_t k) const { return triangles_[k]; }
  float pmf(size_t k) const { return pick_.pmf(k); }
  // The k of triangles() that u in [0, 1) picks.
  size_t pick(Real u) const { return pick_.sample(u); }

 private:
  std::vector<uint32_t> triangles_;
  DiscreteDistribution<Real> pick_;
};

}  // namespace gspm
