// Closed convex solids among the projection gather's polygons (a box of six
// quads, a coarse sphere): seen from a point outside such a solid, a
// polygon of it that faces away can never be seen, since every direction
// that reaches it enters the solid through a polygon of the solid nearer to
// o. The walk skips those polygons (docs/gather.md, "Back faces of closed
// solids"); found once per scene.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/math.hpp"
#include "gather/polygon_soup.hpp"

namespace gspm {

struct ConvexSolids {
  static constexpr int32_t kNone = -1;
  // Per polygon of the soup: the solid it bounds, or kNone.
  std::vector<int32_t> solidOf;
  // Per solid: the box of its vertices (exact: min / max of the floats).
  std::vector<Vec3> lo, hi;
};

// A solid is a set of polygons joined by shared vertices (equal positions)
// where every edge is shared by exactly two polygons that run it in
// opposite directions (closed, consistently wound) and every vertex lies
// behind or within a rounding of every polygon's plane (convex, normals
// outward). That last test is O(polygons x vertices): sets above
// kMaxSolidWork pairs are not tested and count as no solid.
ConvexSolids findConvexSolids(const std::vector<SoupPolygon>& soup);

constexpr uint64_t kMaxSolidWork = uint64_t(1) << 22;

}  // namespace gspm
