#include "gather/sample_set.hpp"

#include <cmath>
#include <string>

#include "engine/error.hpp"

namespace gspm {

namespace {

void fail(const std::string& set, const std::string& what) {
  throw InternalError("sample set " + set + ": " + what);
}

}  // namespace

SampleSet::SampleSet(Desc desc) : desc_(std::move(desc)) {
  const std::string& nm = desc_.name;
  const size_t n = desc_.positions.size();
  if (n == 0) fail(nm, "no samples");
  if (desc_.weights.size() != n) fail(nm, "one weight per sample needed");

  double sum = 0.0;
  directions_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec2 p = desc_.positions[i];
    const float w = desc_.weights[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) fail(nm, "position not finite");
    if (!(w > 0.0f) || !std::isfinite(w)) fail(nm, "weights must be positive and finite");
    sum += double(w);
    window_ = std::max(window_, std::max(std::abs(p.x), std::abs(p.y)));
    const double pu = p.x, pv = p.y;
    const double len = std::sqrt(1.0 + pu * pu + pv * pv);
    directions_[i] = Vec3(float(pu / len), float(pv / len), float(1.0 / len));
  }
  if (std::abs(sum - M_PI) > 1e-4 * M_PI)
    fail(nm, "weights sum to " + std::to_string(sum) + ", not pi");

  if (!desc_.lines) return;
  std::vector<int> covered(n, 0);
  for (int axis = 0; axis < 2; ++axis) {
    const LineFamily& fam = (*desc_.lines)[axis];
    if (!(fam.warpScale > 0.0f)) fail(nm, "line warp scale must be positive");
    for (size_t j = 0; j < fam.lines.size(); ++j) {
      const SampleLine& line = fam.lines[j];
      if (j > 0 && !(fam.lines[j - 1].position < line.position))
        fail(nm, "lines not sorted by position");
      if (line.count == 0 || size_t(line.firstIndex) + line.count > n)
        fail(nm, "line index range out of bounds");
      for (uint32_t k = 0; k < line.count; ++k) {
        const uint32_t i = line.firstIndex + k;
        ++covered[i];
        const Vec2 p = desc_.positions[i];
        const float across = axis == 0 ? p.x : p.y;
        const float along = axis == 0 ? p.y : p.x;
        if (across != line.position)
          fail(nm, "sample " + std::to_string(i) + " is not on its line");
        if (k > 0) {
          const Vec2 q = desc_.positions[i - 1];
          if (!((axis == 0 ? q.y : q.x) < along))
            fail(nm, "samples of a line not in increasing order");
        }
        if (line.step > 0.0f && line.count > 1) {
          const float expected = line.first + float(k) * line.step;
          // Relative to the terms, not to the result: near the line's middle
          // first + k * step cancels to about 0 and keeps the terms' rounding.
          const float terms = std::abs(line.first) + float(k) * line.step;
          if (std::abs(expected - along) > 1e-5f * (1.0f + terms))
            fail(nm, "evenly spaced line disagrees with its positions");
        }
      }
      if (std::abs(desc_.positions[line.firstIndex][axis == 0 ? 1 : 0] - line.first) > 0.0f)
        fail(nm, "line's first coordinate is not its first sample's");
    }
  }
  for (size_t i = 0; i < n; ++i)
    if (covered[i] != 1)
      fail(nm, "sample " + std::to_string(i) + " is on " + std::to_string(covered[i]) + " lines");
}

}  // namespace gspm
