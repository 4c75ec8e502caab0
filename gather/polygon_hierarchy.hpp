// A bounding-volume hierarchy over the projection gather's polygons, built
// once per scene: the gather walks it near to far and projects a node's box
// before any of its polygons, so that what cannot be seen at any sample
// costs one box test (DESIGN.md 7.1).
//
// Binary, built top-down by binned SAH on the boxes' centres (median split
// where SAH finds nothing, and below a depth limit), leaves of at most
// kLeafPolygons polygons, flattened depth first: an inner node's first
// child follows it, its second child is at `index`. The polygons are
// reordered so that every leaf's are one range.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/math.hpp"

namespace gspm {

struct HierarchyNode {
  float lo[3], hi[3];  // the box of every polygon below
  uint32_t index;      // inner: the second child; leaf: the first polygon
  uint32_t info;       // inner: the split axis (0-2); leaf: kLeaf | polygon count
  static constexpr uint32_t kLeaf = 0x80000000u;
  bool leaf() const { return (info & kLeaf) != 0u; }
  uint32_t count() const { return info & ~kLeaf; }
};

struct PolygonBox {
  Vec3 lo, hi;
};

class PolygonHierarchy {
 public:
  static constexpr uint32_t kLeafPolygons = 4;

  PolygonHierarchy() = default;
  // Builds over the polygons' boxes. order()[k] is the input index of the
  // k-th polygon in leaf order.
  explicit PolygonHierarchy(const std::vector<PolygonBox>& boxes);

  const std::vector<HierarchyNode>& nodes() const { return nodes_; }
  const std::vector<uint32_t>& order() const { return order_; }
  int depth() const { return depth_; }  // of the deepest leaf (root: 0)
  size_t bytes() const { return nodes_.size() * sizeof(HierarchyNode); }

 private:
  std::vector<HierarchyNode> nodes_;
  std::vector<uint32_t> order_;
  int depth_ = 0;
};

}  // namespace gspm
