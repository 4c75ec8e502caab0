#include "gather/random_sets.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/error.hpp"
#include "engine/rng.hpp"

namespace gspm {

std::string unorderedSetName(const UnorderedSetParams& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s:n=%d,seed=%llu",
                p.kind == UnorderedKind::Random ? "random" : "poisson", p.count,
                static_cast<unsigned long long>(p.seed));
  return buf;
}

double poissonMinDistance(int count) {
  // Hexagonal packing of `count` points on area pi: pi / count = (sqrt 3 / 2) d^2.
  return 0.7 * std::sqrt(2.0 * M_PI / (std::sqrt(3.0) * count));
}

namespace {

// A point uniform on the unit disk, strictly inside it (r^2 = xi < 1).
// z = sqrt(1 - r^2) from r^2 itself, so that it never rounds to 0.
struct DiskPoint {
  double x, y, z;
};
DiskPoint uniformDisk(Rng& rng) {
  const double r2 = rng.uniformDouble(), phi = 2.0 * M_PI * rng.uniformDouble();
  const double r = std::sqrt(r2);
  return {r * std::cos(phi), r * std::sin(phi), std::sqrt(1.0 - r2)};
}

// Dart throwing on the disk of radius R = 1 + 2d around the unit disk, with
// a uniform grid of cell size >= d (a candidate looks at the 3x3 cells
// around it), until the unit disk holds `count` points. The points in the
// outer ring only block: a process confined to the unit disk would have a
// wall at the horizon, and dart throwing piles up against walls (measured:
// 13% too many points in the outer tenth of the disk's area at 2113,
// every cos^k lobe 1-4% low).
std::vector<DiskPoint> poissonDisk(int count, double d, Rng& rng) {
  const double R = 1.0 + 2.0 * d;
  const int cells = std::max(1, int(std::floor(2.0 * R / d)));
  const double cellSize = 2.0 * R / cells;
  std::vector<std::vector<DiskPoint>> grid(size_t(cells) * size_t(cells));
  auto cellOf = [&](double c) { return std::clamp(int((c + R) / cellSize), 0, cells - 1); };
  std::vector<DiskPoint> points;
  const uint64_t budget = 20000ull * uint64_t(count) + 100000ull;
  const double d2 = d * d;
  for (uint64_t attempt = 0; int(points.size()) < count; ++attempt) {
    if (attempt >= budget)
      throw InternalError("poisson set of " + std::to_string(count) +
                          " points: dart throwing stalled at " + std::to_string(points.size()));
    DiskPoint p = uniformDisk(rng);  // on the unit disk, then scaled to radius R
    const double r2 = (p.x * p.x + p.y * p.y) * R * R;
    p.x *= R;
    p.y *= R;
    const int cx = cellOf(p.x), cy = cellOf(p.y);
    bool free = true;
    for (int y = std::max(0, cy - 1); free && y <= std::min(cells - 1, cy + 1); ++y)
      for (int x = std::max(0, cx - 1); free && x <= std::min(cells - 1, cx + 1); ++x)
        for (const DiskPoint& b : grid[size_t(y) * size_t(cells) + size_t(x)]) {
          const double dx = b.x - p.x, dy = b.y - p.y;
          if (dx * dx + dy * dy < d2) {
            free = false;
            break;
          }
        }
    if (!free) continue;
    grid[size_t(cy) * size_t(cells) + size_t(cx)].push_back(p);
    if (r2 < 1.0) {
      p.z = std::sqrt(1.0 - r2);
      points.push_back(p);
    }
  }
  return points;
}

}  // namespace

SampleSet makeUnorderedSet(const UnorderedSetParams& params) {
  GSPM_CHECK(params.count >= 1 && params.count <= kUnorderedMaxCount);
  // One stream per kind and count; the index space is far from the gather
  // points' (which are numbered from 0).
  const uint64_t index =
      (uint64_t(params.kind == UnorderedKind::Random ? 1 : 2) << 48) | uint64_t(params.count);
  Rng rng(params.seed, RngDomain::GatherPoints, index);

  std::vector<DiskPoint> disk;
  if (params.kind == UnorderedKind::Random) {
    for (int i = 0; i < params.count; ++i) disk.push_back(uniformDisk(rng));
  } else {
    disk = poissonDisk(params.count, poissonMinDistance(params.count), rng);
  }

  SampleSet::Desc desc;
  desc.name = unorderedSetName(params);
  for (const DiskPoint& p : disk) {
    desc.positions.emplace_back(float(p.x / p.z), float(p.y / p.z));
  }
  desc.weights.assign(disk.size(), float(M_PI / double(params.count)));
  return SampleSet(std::move(desc));
}

}  // namespace gspm
