#include "gather/polygon_hierarchy.hpp"

#include <algorithm>
#include <array>
#include <limits>

#include "engine/error.hpp"

namespace gspm {

namespace {

constexpr int kBins = 16;
// Deeper than this, splits are at the median (so the depth stays bounded
// whatever the geometry: the gather's traversal stack is fixed).
constexpr int kSahDepth = 40;

struct Bounds {
  Vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
  void grow(const Vec3& a, const Vec3& b) {
    lo = glm::min(lo, a);
    hi = glm::max(hi, b);
  }
  void grow(const Bounds& o) { grow(o.lo, o.hi); }
  float area() const {
    const Vec3 d = glm::max(hi - lo, Vec3(0.0f));
    return d.x * d.y + d.y * d.z + d.z * d.x;
  }
};

class Builder {
 public:
  Builder(const std::vector<PolygonBox>& boxes, std::vector<HierarchyNode>& nodes,
          std::vector<uint32_t>& order)
      : boxes_(boxes), nodes_(nodes), order_(order) {
    centre_.reserve(boxes.size());
    for (const PolygonBox& b : boxes) centre_.push_back(0.5f * (b.lo + b.hi));
  }
  int depth = 0;

  // Builds the node for order_[begin, end) at depth d; returns its index.
  uint32_t build(uint32_t begin, uint32_t end, int d) {
    depth = std::max(depth, d);
    const uint32_t self = uint32_t(nodes_.size());
    nodes_.push_back(HierarchyNode{});
    Bounds box, centres;
    for (uint32_t k = begin; k < end; ++k) {
      box.grow(boxes_[order_[k]].lo, boxes_[order_[k]].hi);
      centres.grow(centre_[order_[k]], centre_[order_[k]]);
    }
    HierarchyNode node{};
    for (int a = 0; a < 3; ++a) {
      node.lo[a] = box.lo[a];
      node.hi[a] = box.hi[a];
    }
    const uint32_t n = end - begin;
    if (n <= PolygonHierarchy::kLeafPolygons) {
      node.index = begin;
      node.info = HierarchyNode::kLeaf | n;
      nodes_[self] = node;
      return self;
    }
    const Vec3 extent = centres.hi - centres.lo;
    const int axis =
        extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    uint32_t mid = split(begin, end, axis, centres, d);
    if (mid == begin || mid == end) {  // every centre alike: halve in order
      mid = begin + n / 2;
    }
    node.info = uint32_t(axis);
    build(begin, mid, d + 1);  // right after self
    node.index = build(mid, end, d + 1);
    nodes_[self] = node;
    return self;
  }

 private:
  // Partitions order_[begin, end) along axis; returns the first of the second half.
  uint32_t split(uint32_t begin, uint32_t end, int axis, const Bounds& centres, int d) {
    const float lo = centres.lo[axis], width = centres.hi[axis] - lo;
    auto* first = order_.data() + begin;
    auto* last = order_.data() + end;
    auto byCentre = [&](uint32_t a, uint32_t b) {
      return centre_[a][axis] != centre_[b][axis] ? centre_[a][axis] < centre_[b][axis] : a < b;
    };
    if (!(width > 0.0f) || d >= kSahDepth) {
      auto* m = first + (end - begin) / 2;
      std::nth_element(first, m, last, byCentre);
      return uint32_t(m - order_.data());
    }
    std::array<Bounds, kBins> bin;
    std::array<uint32_t, kBins> count{};
    const float scale = float(kBins) / width;
    auto binOf = [&](uint32_t p) {
      return std::clamp(int((centre_[p][axis] - lo) * scale), 0, kBins - 1);
    };
    for (auto* p = first; p != last; ++p) {
      const int b = binOf(*p);
      bin[size_t(b)].grow(boxes_[*p].lo, boxes_[*p].hi);
      ++count[size_t(b)];
    }
    // Cost of splitting after bin b: area-weighted counts of both sides.
    std::array<float, kBins> rightCost{};
    Bounds acc;
    uint32_t accCount = 0;
    for (int b = kBins - 1; b > 0; --b) {
      acc.grow(bin[size_t(b)]);
      accCount += count[size_t(b)];
      rightCost[size_t(b)] = accCount ? acc.area() * float(accCount) : 0.0f;
    }
    Bounds left;
    uint32_t leftCount = 0;
    float best = std::numeric_limits<float>::max();
    int bestBin = -1;
    for (int b = 0; b < kBins - 1; ++b) {
      left.grow(bin[size_t(b)]);
      leftCount += count[size_t(b)];
      if (leftCount == 0 || leftCount == end - begin) continue;
      const float cost = left.area() * float(leftCount) + rightCost[size_t(b + 1)];
      if (cost < best) {
        best = cost;
        bestBin = b;
      }
    }
    if (bestBin < 0) {
      auto* m = first + (end - begin) / 2;
      std::nth_element(first, m, last, byCentre);
      return uint32_t(m - order_.data());
    }
    auto* m = std::stable_partition(first, last, [&](uint32_t p) { return binOf(p) <= bestBin; });
    return uint32_t(m - order_.data());
  }

  const std::vector<PolygonBox>& boxes_;
  std::vector<HierarchyNode>& nodes_;
  std::vector<uint32_t>& order_;
  std::vector<Vec3> centre_;
};

float area(const HierarchyNode& n) {
  const float dx = n.hi[0] - n.lo[0], dy = n.hi[1] - n.lo[1], dz = n.hi[2] - n.lo[2];
  return dx * dy + dy * dz + dz * dx;
}

// The wide node over the binary node b's descendants: its children opened,
// largest box first, until kWidth are gathered or all are leaves.
uint32_t collapse(const std::vector<HierarchyNode>& binary, uint32_t b,
                  std::vector<WideNode>& wide) {
  std::vector<uint32_t> kids;
  if (binary[b].leaf())
    kids.push_back(b);
  else
    kids = {b + 1, binary[b].index};
  while (int(kids.size()) < WideNode::kWidth) {
    int open = -1;
    for (int k = 0; k < int(kids.size()); ++k)
      if (!binary[kids[size_t(k)]].leaf() &&
          (open < 0 || area(binary[kids[size_t(k)]]) > area(binary[kids[size_t(open)]])))
        open = k;
    if (open < 0) break;
    const uint32_t n = kids[size_t(open)];
    kids[size_t(open)] = n + 1;
    kids.insert(kids.begin() + open + 1, binary[n].index);
  }
  const uint32_t self = uint32_t(wide.size());
  wide.push_back(WideNode{});
  WideNode node{};
  for (int k = 0; k < WideNode::kWidth; ++k) {
    for (int a = 0; a < 3; ++a) {
      node.lo[a][k] = std::numeric_limits<float>::max();
      node.hi[a][k] = -std::numeric_limits<float>::max();
    }
    node.info[k] = WideNode::kEmpty;
  }
  for (size_t k = 0; k < kids.size(); ++k) {
    const HierarchyNode& c = binary[kids[k]];
    for (int a = 0; a < 3; ++a) {
      node.lo[a][k] = c.lo[a];
      node.hi[a][k] = c.hi[a];
    }
    if (c.leaf()) {
      node.child[k] = c.index;
      node.info[k] = WideNode::kLeaf | c.count();
    } else {
      node.child[k] = collapse(binary, kids[k], wide);
      node.info[k] = WideNode::kInner;
    }
  }
  wide[self] = node;
  return self;
}

}  // namespace

PolygonHierarchy::PolygonHierarchy(const std::vector<PolygonBox>& boxes) {
  order_.resize(boxes.size());
  for (uint32_t k = 0; k < order_.size(); ++k) order_[k] = k;
  if (boxes.empty()) return;
  std::vector<HierarchyNode> binary;
  binary.reserve(2 * boxes.size() / kLeafPolygons + 2);
  Builder builder(boxes, binary, order_);
  builder.build(0, uint32_t(boxes.size()), 0);
  depth_ = builder.depth;
  GSPM_CHECK(depth_ < 120);
  nodes_.reserve(binary.size() / 4 + 1);
  collapse(binary, 0, nodes_);
}

}  // namespace gspm
