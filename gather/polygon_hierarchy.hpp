// A bounding-volume hierarchy over the projection gather's polygons, built
// once per scene: the gather walks it near to far and projects a node's box
// before any of its polygons, so that what cannot be seen at any sample
// costs one box test (DESIGN.md 7.1).
//
// Built binary, top-down by binned SAH on the boxes' centres (median split
// where SAH finds nothing, and below a depth limit), with leaves of at most
// kLeafPolygons polygons; then collapsed into nodes of up to kWidth
// children whose boxes are stored side by side (one SIMD lane a child), so
// that one pass projects all the children of a node. The polygons are
// reordered so that every leaf's are one range.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/math.hpp"

namespace gspm {

// A binary node of the build.
struct HierarchyNode {
  float lo[3], hi[3];  // the box of every polygon below
  uint32_t index;      // inner: the second child (the first follows it); leaf: the first polygon
  uint32_t info;       // inner: the split axis (0-2); leaf: kLeaf | polygon count
  static constexpr uint32_t kLeaf = 0x80000000u;
  bool leaf() const { return (info & kLeaf) != 0u; }
  uint32_t count() const { return info & ~kLeaf; }
};

// A node of the walked hierarchy: up to kWidth children, structure of arrays.
struct WideNode {
  static constexpr int kWidth = 8;
  static constexpr uint32_t kLeaf = 0x80000000u;   // in info: a leaf of (info & ~kLeaf) polygons
  static constexpr uint32_t kEmpty = 0u;           // in info: no child in this slot
  static constexpr uint32_t kInner = 0x40000000u;  // in info: an inner node
  // Children's boxes (empty slots: lo = +max, hi = -max).
  alignas(32) float lo[3][kWidth];
  alignas(32) float hi[3][kWidth];
  uint32_t child[kWidth];  // inner: its WideNode index; leaf: its first polygon
  uint32_t info[kWidth];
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

  // The root is nodes()[0]; empty if there were no polygons.
  const std::vector<WideNode>& nodes() const { return nodes_; }
  const std::vector<uint32_t>& order() const { return order_; }
  int depth() const { return depth_; }  // of the deepest leaf in the binary build (root: 0)
  size_t bytes() const { return nodes_.size() * sizeof(WideNode); }

 private:
  std::vector<WideNode> nodes_;
  std::vector<uint32_t> order_;
  int depth_ = 0;
};

}  // namespace gspm
