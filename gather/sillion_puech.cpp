#include "gather/sillion_puech.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <glm/glm.hpp>
#include <vector>

#include "engine/error.hpp"
#include "gather/lambert.hpp"

namespace gspm {

SillionPuechParams sillionPuechNearest(int count) {
  SillionPuechParams best;
  best.mu = best.mv = 1;
  for (int m = 1; (2 * m + 1) * (2 * m + 1) <= 4 * count + 64; ++m)
    for (int extra : {0, 1}) {
      SillionPuechParams p{m, m + extra};
      p.weights = best.weights;
      if (std::abs(sillionPuechCount(p) - count) < std::abs(sillionPuechCount(best) - count))
        best = p;
    }
  return best;
}

std::string sillionPuechName(const SillionPuechParams& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "sillion-puech:mu=%d,mv=%d,weights=%s", p.mu, p.mv,
                p.weights == GridWeights::Exact ? "exact" : "plain");
  return buf;
}

namespace {

// Cell boundary k + 1/2 of a family with m lines each side, as a point on
// the gradient axis; infinite for the outermost (k = +-m).
double boundary(int k, int m, double delta) {
  if (k >= m) return INFINITY;
  if (k < -m) return -INFINITY;
  return std::tan((k + 0.5) * delta);
}

// The gradient-space point (u, v) as a direction; points at infinity become
// directions on the horizon (lines of constant v meet at (+-1, 0, 0) as u
// grows without bound, and so on).
glm::dvec3 direction(double u, double v) {
  if (std::isinf(u) || std::isinf(v))
    return glm::dvec3(std::isinf(u) ? std::copysign(1.0, u) : 0.0,
                      std::isinf(v) ? std::copysign(1.0, v) : 0.0, 0.0);
  return glm::dvec3(u, v, 1.0);
}

// Exact cosine-weighted solid angle of the cell [u0, u1] x [v0, v1].
double cellWeight(double u0, double u1, double v0, double v1) {
  const glm::dvec3 corners[4] = {direction(u0, v0), direction(u1, v0), direction(u1, v1),
                                 direction(u0, v1)};
  // Corners at infinity on one side coincide ((u1 = inf, v0) and (u1 = inf,
  // v1) are both (1, 0, 0)): drop repeats so that no edge is degenerate.
  glm::dvec3 poly[4];
  int count = 0;
  for (const glm::dvec3& c : corners)
    if (count == 0 || c != poly[count - 1]) poly[count++] = c;
  if (count > 1 && poly[count - 1] == poly[0]) --count;
  if (count < 3) return 0.0;
  return cosineWeightedSolidAngle(std::span<const glm::dvec3>(poly, size_t(count)));
}

}  // namespace

SampleSet makeSillionPuech(const SillionPuechParams& params) {
  const int mu = params.mu, mv = params.mv;
  GSPM_CHECK(mu >= 1 && mv >= 1 && mu <= kSillionPuechMaxM && mv <= kSillionPuechMaxM);
  const double da = M_PI / (2 * mu + 1), db = M_PI / (2 * mv + 1);

  SampleSet::Desc desc;
  desc.name = sillionPuechName(params);
  std::vector<float> vLines;
  for (int j = -mv; j <= mv; ++j) vLines.push_back(float(std::tan(j * db)));

  std::array<LineFamily, 2> families;
  families[0].warpScale = families[1].warpScale =
      1.0f;  // s = tan/(1 + |tan|) is near even in the angle
  std::vector<double> weights;
  for (int i = -mu; i <= mu; ++i) {
    SampleLine line;
    line.position = float(std::tan(i * da));
    line.first = vLines.front();
    line.step = 0.0f;  // tan(j db): uneven
    line.firstIndex = uint32_t(desc.positions.size());
    line.count = uint32_t(vLines.size());
    const double u0 = boundary(i - 1, mu, da), u1 = boundary(i, mu, da);
    for (int j = -mv; j <= mv; ++j) {
      desc.positions.emplace_back(line.position, vLines[size_t(j + mv)]);
      const double u = line.position, v = vLines[size_t(j + mv)];
      weights.push_back(params.weights == GridWeights::Exact
                            ? cellWeight(u0, u1, boundary(j - 1, mv, db), boundary(j, mv, db))
                            : 1.0 / std::sqrt(1.0 + u * u + v * v));
    }
    families[0].lines.push_back(line);
  }
  // The cells tile the plane (exact weights: rescale away the rounding of
  // the sum only); plain weights are scaled to sum to pi.
  double sum = 0.0;
  for (double w : weights) sum += w;
  if (params.weights == GridWeights::Exact) GSPM_CHECK(std::abs(sum - M_PI) < 1e-9);
  for (double w : weights) desc.weights.push_back(float(w * (M_PI / sum)));
  desc.lines = std::move(families);
  return SampleSet(std::move(desc));
}

}  // namespace gspm
