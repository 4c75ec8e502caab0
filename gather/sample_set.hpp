// Sample sets on the gradient space: where the final gather looks ((u, v),
// direction d = normalize(u, v, 1) in the gather frame), with which quadrature
// weight (sum = pi), and in which order. Every kind of set (geodesic dome,
// Sillion & Puech grid, random, Poisson disc) is one of these; the kinds
// differ only in how they are built (see sample_set_factory.hpp).
//
// Order structure (DESIGN.md 3.1): a line-ordered set puts every sample on
// exactly one line of one of two families, vertical lines (u = const) and
// horizontal lines (v = const), and gives each line a contiguous index range.
// The projection gather then samples a polygon line by line. A set without
// lines is sampled through a 2D bin grid instead.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/math.hpp"

namespace gspm {

enum class LineAxis { Vertical = 0, Horizontal = 1 };  // u = const | v = const

// One line: constant `position` across it (u of a vertical line, v of a
// horizontal one), samples at increasing coordinate along it (v, resp. u).
// Its samples are the indices [firstIndex, firstIndex + count) of the set.
struct SampleLine {
  float position = 0.0f;
  float first = 0.0f;  // along-coordinate of sample firstIndex
  // Spacing of an evenly spaced line (sample i at first + i * step). 0 means
  // uneven: the along-coordinates are read from the set's positions (sorted).
  // Ignored for a line of one sample.
  float step = 0.0f;
  uint32_t firstIndex = 0;
  uint32_t count = 0;
};

// The lines of one axis, sorted by increasing position. warpScale k is chosen
// so that s(p) = p / (k + |p|) is close to evenly spaced over the lines
// (exactly so for the dome with k = a); the gather finds a position's line in
// O(1) through a table over s.
struct LineFamily {
  std::vector<SampleLine> lines;
  float warpScale = 1.0f;
};

class SampleSet {
 public:
  struct Desc {
    std::string name;             // canonical spec, e.g. "geodesic:n=9,a=0.707107,weights=exact"
    std::vector<Vec2> positions;  // (u, v) per sample
    std::vector<float> weights;   // per sample, summing to pi
    // Line structure, indexed by LineAxis. Absent for sets without order.
    std::optional<std::array<LineFamily, 2>> lines;
  };

  // Validates the description (finite positions, positive weights summing to
  // pi, lines sorted and covering every index exactly once, each sample on
  // its line) and throws InternalError if it is wrong.
  explicit SampleSet(Desc desc);

  const std::string& name() const { return desc_.name; }
  size_t size() const { return desc_.positions.size(); }
  const std::vector<Vec2>& positions() const { return desc_.positions; }
  const std::vector<float>& weights() const { return desc_.weights; }
  // Unit directions in the gather frame (z = normal): normalize(u, v, 1).
  const std::vector<Vec3>& directions() const { return directions_; }
  // Half-width W of the sample window: every |u|, |v| <= W (DESIGN.md 2.1).
  float window() const { return window_; }

  bool lineOrdered() const { return desc_.lines.has_value(); }
  const LineFamily& lines(LineAxis axis) const { return (*desc_.lines)[static_cast<int>(axis)]; }

 private:
  Desc desc_;
  std::vector<Vec3> directions_;
  float window_ = 0.0f;
};

}  // namespace gspm
