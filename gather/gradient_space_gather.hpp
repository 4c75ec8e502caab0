// The final gather by gradient-space projection (DESIGN.md 2, 3, 7): the
// polygons are visited through a hierarchy of boxes, near to far (7.1); a
// node whose box lies below o's horizon, or whose projected rectangle holds
// no sample that is not already nearer, is skipped with all it holds. Every
// polygon reached is transformed into the gather frame, culled if it lies
// entirely below o's horizon, clipped in 3D to the frustum of the sample
// window, projected to the gradient plane and rasterised into a per-sample
// z-buffer of w = 1/h (affine in u, v) and triangle id: line by line for a
// line-ordered set (3.1), through a 2D bin grid for a set without order (3.3).
// Culling only removes work: the hits are those of projecting everything.
//
// The polygons are the scene's triangles, with each pair of coplanar
// triangles that share an edge and form a convex quad merged into that quad
// at construction (polygon_soup.hpp: a mesh of quads costs half as many
// polygons). A sample
// inside a quad gets the triangle on its side of the shared diagonal: in
// gradient space the diagonal is a line, so that is one sign test per covered
// sample, and the ids are those of the triangles except at float noise on the
// diagonal. Visibility stays two-sided: nothing is culled for facing away.
// Templated on the scalar type so a double run can check the float one.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <vector>

#include "engine/scene.hpp"
#include "gather/gather.hpp"
#include "gather/polygon_hierarchy.hpp"
#include "gather/polygon_soup.hpp"

namespace gspm {

template <typename Real>
class SampleCoverage;  // sample_coverage.hpp (SIMD: kept out of this header)

template <typename Real>
class GradientSpaceGather final : public Gather {
 public:
  // How the polygons are visited. Auto: through the hierarchy, culled,
  // above kFlatPolygons polygons, every one in scene order below (a walk
  // would remove less than it costs). Culled: through the hierarchy,
  // culled, whatever the size. Unculled: through the hierarchy in the same
  // order as Culled, projecting every polygon (what culling is checked
  // against: the hits must be the same, sample by sample).
  enum class Walk { Auto, Culled, Unculled };
  static constexpr size_t kFlatPolygons = 64;

  // Keeps its own copy of the scene's triangles (merged into quads where it
  // can); takes line-ordered sets and sets without order.
  GradientSpaceGather(const Scene& scene, std::shared_ptr<const SampleSet> samples,
                      Walk walk = Walk::Auto);
  ~GradientSpaceGather() override;

  std::string_view name() const override;
  void gather(const GatherFrame& frame, GatherContext& ctx) const override;

  // Polygons projected per gather point, and how many of them are merged quads.
  size_t polygonCount() const { return polygons_.size(); }
  size_t quadCount() const;
  // Lines of the vertical (0) and horizontal (1) family as rasterised: the
  // set's own, or one regrouped vertical family (and none horizontal).
  int lineCount(int family) const { return families_[family].lines; }
  // The hierarchy walked (empty where the scene is too small to gain from one).
  const PolygonHierarchy& hierarchy() const { return hierarchy_; }
  // Bytes of the polygons and the hierarchy (not of the per-thread scratch).
  size_t bytes() const;

 private:
  using V3 = glm::vec<3, Real>;
  using Int = std::conditional_t<sizeof(Real) == 4, int32_t, int64_t>;

  // A SoupPolygon in Real; its vertices are in vx_, vy_, vz_ (4 a polygon).
  struct Polygon {
    V3 normal;             // of triangle A, as Embree forms it
    uint32_t planeVertex;  // triangle A's first vertex: the plane offset is normal . (it - o)
    uint32_t id[2];        // scene triangles A and B (B = A for a triangle)
    uint32_t count;        // 3 or 4
  };
  struct View;  // one gather point's frame and buffers
  struct Plane {
    Real aU, aV, aC;  // w = aU u + aV v + aC
    V3 diag;          // a quad's diagonal plane (0, 0, 1 for a triangle)
    bool ok;          // false: the plane passes through o (edge-on)
  };
  [[gnu::always_inline]] Plane planeOf(size_t k, const V3* p, const View& view) const;
  // Polygons [first, first + count)'s vertices in the frame, into x, y, z
  // (4 a polygon; kBlock at a time, so room for kBlock - 1 more).
  void toFrame(size_t first, size_t count, const View& view, Real* x, Real* y, Real* z) const;
  // One line family as flat tables, plus an O(1) position -> line lookup
  // through a bin table over s = p / (warp + |p|).
  struct Family {
    // Per line, padded to whole blocks: position, along-coordinate of its
    // first sample, 1/step (0: uneven), count - 1, first sample index.
    std::vector<Real> position, first, invStep, last;
    std::vector<Int> start;
    std::vector<int32_t> binFirst;  // first line with s >= the bin's start
    Real warp = 1, halfBins = 1;
    int lines = 0;
    bool alongWithinPosition = false;  // every sample has |along| <= |position| (the dome)
    bool anyUneven = false;
    bool oneLinePerBin = false;  // then lineAtOrAbove needs one comparison, no loop
    // Lines of at most kShortLine samples: a block of lines is depth-tested
    // as one span of all their samples, each compared with its own line's
    // interval, instead of one run per line (whose fixed cost dominates
    // short runs).
    bool shortLines = false;
    int lineAtOrAbove(Real p) const;  // first line with position >= p
    // The lines [j0, j1) that may hold samples of the polygon with this
    // bounding box (min and max of a, then of b); false if there are none.
    bool linesCrossed(const Real* a, const Real* b, int nv, const std::array<Real, 4>& box, int& j0,
                      int& j1) const;
  };
  // A set without order: the samples sorted into a size x size grid over
  // s = p / (warp + |p|) in u and v, row by row (rows: v), and within a row
  // by column, so that a run of bins of one row is one index range.
  struct BinGrid {
    int size = 0;
    Real warp = 1, halfBins = 1;
    std::vector<int32_t> start;  // size * size + 1: first internal index of each bin
    std::vector<Real> u, v;      // per internal index (padded)
    int binOf(Real p) const;
  };
  struct Edges;    // a projected polygon's edges, in one family's coordinates
  struct Affine {  // value = a * A + b * B + c in a family's (across, along) coordinates
    Real a, b, c;
  };

  // Projects and rasterises polygon k, whose vertices in the frame are
  // (x, y, z)[0..count); false if nothing of it reached the sample
  // rasterisation (below the horizon, outside the window, edge-on).
  [[gnu::always_inline]] bool project(size_t k, const Real* x, const Real* y, const Real* z,
                                      View& view) const;
  // Walks the hierarchy near to far, projecting the leaves that may be seen
  // (lists: room for the nodes' sample lists).
  void walk(View& view, std::vector<int32_t>& lists) const;
  // Samples the family's lines [j0, j1) (from linesCrossed) inside the polygon.
  // Depths are w = depthPlane, at most wCap.
  void rasterize(const Family& fam, const Edges& edges, const std::array<Real, 4>& box, int j0,
                 int j1, const Affine& depthPlane, Real wCap, const Affine& side,
                 const uint32_t* id, Real* depth, uint32_t* ids, uint64_t& written) const;
  void rasterizeBins(const Real* u, const Real* v, int nv, const Affine& depthPlane, Real wCap,
                     const Affine& side, const uint32_t* id, Real* depth, uint32_t* ids,
                     uint64_t& written) const;

  std::vector<Polygon> polygons_;   // in the hierarchy's leaf order
  std::vector<Real> vx_, vy_, vz_;  // their vertices, 4 a polygon (padded to whole blocks)
  PolygonHierarchy hierarchy_;
  // Of the z-buffer, in the gather's sample order (with a hierarchy only).
  std::unique_ptr<SampleCoverage<Real>> coverage_;
  Family families_[2];
  std::vector<Real> along_;      // per sample: its coordinate along its line (v or u), padded
  std::vector<int32_t> lineOf_;  // per sample: its line's index in its family, padded
  BinGrid bins_;                 // sets without order only
  // The set's index -> the gather's own sample order (padded); empty if they
  // are the same (line-ordered sets, unless regrouped into one family).
  std::vector<int32_t> inverse_;
  bool ordered_ = true;
  bool cull_ = false;  // walk the hierarchy with its tests (else every leaf, in the same order)
  Real wide_ = 0;      // W' = W (1 + 1e-5)
};

extern template class GradientSpaceGather<float>;
extern template class GradientSpaceGather<double>;

}  // namespace gspm
