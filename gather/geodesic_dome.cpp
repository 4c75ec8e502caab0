#include "gather/geodesic_dome.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "engine/error.hpp"
#include "gather/lambert.hpp"

namespace gspm {

std::optional<int> geodesicDomeFrequency(int count) {
  // In 64 bits: near INT_MAX the count of the next n overflows an int, and
  // the loop would never end.
  for (int64_t n = 2; 2 * n * (n - 1) + 1 <= int64_t(count); ++n)
    if (2 * n * (n - 1) + 1 == int64_t(count)) return int(n);
  return std::nullopt;
}

namespace {

// Pyramid nodes in integer lattice coordinates: the node is the point
// (X a, Y a, Z) / n; Z = k is the level (0 = horizon, n = apex).
using LatticeKey = std::tuple<int, int, int>;

}  // namespace

std::string geodesicDomeName(const GeodesicDomeParams& p) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "geodesic:n=%d,a=%.9g,weights=%s", p.frequency, p.shape,
                p.weights == DomeWeights::Exact ? "exact" : "plain");
  return buf;
}

SampleSet makeGeodesicDome(const GeodesicDomeParams& params) {
  const int n = params.frequency;
  const double a = params.shape;
  GSPM_CHECK(n >= kDomeMinFrequency && n <= kDomeMaxFrequency);
  GSPM_CHECK(a >= kDomeMinShape && a <= kDomeMaxShape);

  SampleSet::Desc desc;
  desc.name = geodesicDomeName(params);
  std::array<LineFamily, 2> families;
  families[0].warpScale = families[1].warpScale = float(a);
  std::map<LatticeKey, uint32_t> indexOf;

  auto addSample = [&](double u, double v, LatticeKey key) {
    indexOf[key] = uint32_t(desc.positions.size());
    desc.positions.emplace_back(float(u), float(v));
  };

  // Vertical lines u = +-a m / k (m = n - k), samples v = a (2i - m) / k for
  // i = 0..m, corner-edge nodes included; sorted by u: m = n-1..1 on the
  // negative side, the apex, then m = 1..n-1.
  auto verticalLine = [&](int m, int sign) {
    const int k = n - m;
    SampleLine line;
    line.position = float(sign * a * m / k);
    line.first = float(-a * m / k);
    line.step = m > 0 ? float(2.0 * a / k) : 0.0f;
    line.firstIndex = uint32_t(desc.positions.size());
    line.count = uint32_t(m + 1);
    for (int i = 0; i <= m; ++i)
      addSample(sign * a * m / k, a * (2 * i - m) / k, {sign * m, 2 * i - m, k});
    families[0].lines.push_back(line);
  };
  for (int m = n - 1; m >= 1; --m) verticalLine(m, -1);
  verticalLine(0, 1);
  for (int m = 1; m <= n - 1; ++m) verticalLine(m, 1);

  // Horizontal lines v = +-a m / k, samples u = a (2i - m) / k for i = 1..m-1
  // (the corner-edge nodes belong to the vertical lines); m >= 2.
  auto horizontalLine = [&](int m, int sign) {
    const int k = n - m;
    SampleLine line;
    line.position = float(sign * a * m / k);
    line.first = float(a * (2 - m) / k);
    line.step = m > 2 ? float(2.0 * a / k) : 0.0f;
    line.firstIndex = uint32_t(desc.positions.size());
    line.count = uint32_t(m - 1);
    for (int i = 1; i <= m - 1; ++i)
      addSample(a * (2 * i - m) / k, sign * a * m / k, {2 * i - m, sign * m, k});
    families[1].lines.push_back(line);
  };
  for (int m = n - 1; m >= 2; --m) horizontalLine(m, -1);
  for (int m = 2; m <= n - 1; ++m) horizontalLine(m, 1);

  const size_t count = desc.positions.size();
  GSPM_CHECK_OP(count, ==, size_t(geodesicDomeCount(n)));

  std::vector<double> weights(count, 0.0);
  if (params.weights == DomeWeights::Exact) {
    // Each small face triangle's cosine-weighted solid angle, shared equally
    // by its corners above the horizon (a third each when none is dropped).
    auto lattice = [&](int face, int k, int i) {
      int x = n - k, y = 2 * i - (n - k);
      for (int f = 0; f < face; ++f) {  // quarter turn about z
        const int t = x;
        x = -y;
        y = t;
      }
      return LatticeKey{x, y, k};
    };
    auto addCell = [&](const LatticeKey(&corner)[3]) {
      glm::dvec3 p[3];
      int kept[3], keptCount = 0;
      for (int c = 0; c < 3; ++c) {
        const auto [x, y, z] = corner[c];
        p[c] = glm::dvec3(x * a, y * a, z);
        if (z > 0) kept[keptCount++] = int(indexOf.at(corner[c]));
      }
      const double cell = cosineWeightedSolidAngle(std::span<const glm::dvec3>(p, 3));
      GSPM_CHECK(keptCount > 0);
      for (int c = 0; c < keptCount; ++c) weights[size_t(kept[c])] += cell / keptCount;
    };
    for (int face = 0; face < 4; ++face)
      for (int k = 0; k < n; ++k)
        for (int i = 0; i < n - k; ++i) {
          addCell({lattice(face, k, i), lattice(face, k, i + 1), lattice(face, k + 1, i)});
          if (i + 1 < n - k)
            addCell(
                {lattice(face, k, i + 1), lattice(face, k + 1, i), lattice(face, k + 1, i + 1)});
        }
  } else {
    // The paper's weights: cos theta_i, scaled to sum to pi.
    double sum = 0.0;
    for (size_t i = 0; i < count; ++i) {
      const Vec2 q = desc.positions[i];
      const double qu = q.x, qv = q.y;
      weights[i] = 1.0 / std::sqrt(1.0 + qu * qu + qv * qv);
      sum += weights[i];
    }
    for (double& w : weights) w *= M_PI / sum;
  }
  desc.weights.assign(weights.begin(), weights.end());
  desc.lines = std::move(families);
  return SampleSet(std::move(desc));
}

}  // namespace gspm
