// The final gather by gradient-space projection (DESIGN.md 2, 3, 7): the
// polygons are visited through a hierarchy of boxes, near to far (7.1); a
// node whose box lies below o's horizon, or whose projected rectangle holds
// no sample that is not already nearer, is skipped with all it holds. Every
// polygon reached is transformed into the gather frame, culled if it lies
// entirely below o's horizon, clipped in 3D to the frustum of the sample
// window, projected to the gradient plane and rasterised into a per-sample
// z-buffer of w = 1/h (affine in u, v) and triangle id: line by line for a
// line-ordered set (3.1, line_tables.hpp), through a 2D bin grid for a set
// without order (3.3, bin_grid.hpp), small polygons through the coverage
// grid (sample_coverage.hpp).
// Culling only removes work: the hits are those of projecting everything.
//
// The polygons are the scene's triangles, with each of the scene's quads
// (Scene::coplanarPartner: two coplanar triangles forming a convex quad,
// whatever their shapes and materials) as one polygon (polygon_soup.hpp: a mesh of quads
// costs half as many polygons). A sample inside a quad gets the triangle on its side of the shared
// diagonal: in gradient space the diagonal is a line, so that is one sign test per covered sample,
// and the ids are those of the triangles except at float noise on the diagonal. Visibility stays
// two-sided: nothing is culled for facing away. Templated on the scalar type so a double run can
// check the float one.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <vector>

#include "engine/scene.hpp"
#include "gather/bin_grid.hpp"
#include "gather/cpu_isa.hpp"
#include "gather/gather.hpp"
#include "gather/line_tables.hpp"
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
  int lineCount(int family) const { return lines_.lineCount(family); }
  // The hierarchy walked (empty where the scene is too small to gain from one).
  const PolygonHierarchy& hierarchy() const { return hierarchy_; }
  // Closed convex solids found among the polygons (their back faces are culled).
  size_t solidCount() const { return solidLo_.size(); }
  // Bytes of the polygons and the hierarchy (not of the per-thread scratch).
  size_t bytes() const;
  // The kernels gather() runs: activeIsa() unless set (tests compare them).
  Isa isa() const { return isa_; }
  void setIsa(Isa isa) { isa_ = isa; }

 private:
  using V3 = glm::vec<3, Real>;
  using Int = std::conditional_t<sizeof(Real) == 4, int32_t, int64_t>;

  // A SoupPolygon in Real; its vertices are in vx_, vy_, vz_ (4 a polygon).
  struct Polygon {
    V3 normal;             // of triangle A, as Embree forms it
    uint32_t planeVertex;  // triangle A's first vertex: the plane offset is normal . (it - o)
    uint32_t id[2];        // scene triangles A and B (B = A for a triangle)
    uint32_t count;        // 3 or 4
    int32_t solid;         // the closed convex solid it bounds (convex_solids.hpp), or -1
  };
  struct View;  // one gather point's frame and buffers
  struct Plane {
    Real aU, aV, aC;  // w = aU u + aV v + aC
    V3 diag;          // a quad's diagonal plane (0, 0, 1 for a triangle)
    bool ok;          // false: the plane passes through o (edge-on)
  };
  // gather() with everything it calls in this file inlined, once compiled
  // for the baseline and once for x86-64-v3 (cpu_isa.hpp).
  [[gnu::flatten]] void gatherBaseline(const GatherFrame& frame, GatherContext& ctx) const;
  [[gnu::flatten]] GSPM_TARGET_V3 void gatherV3(const GatherFrame& frame, GatherContext& ctx) const;
  [[gnu::always_inline]] inline void gatherWith(const GatherFrame& frame, GatherContext& ctx,
                                                Isa isa) const;
  [[gnu::always_inline]] Plane planeOf(size_t k, const V3* p, const View& view) const;
  // Polygons [first, first + count)'s vertices in the frame, into x, y, z
  // (4 a polygon; kBlock at a time, so room for kBlock - 1 more).
  void toFrame(size_t first, size_t count, const View& view, Real* x, Real* y, Real* z) const;

  // Projects and rasterises polygon k, whose vertices in the frame are
  // (x, y, z)[0..count); false if nothing of it reached the sample
  // rasterisation (below the horizon, outside the window, edge-on).
  [[gnu::always_inline]] bool project(size_t k, const Real* x, const Real* y, const Real* z,
                                      View& view) const;
  // Copies the z-buffer into the coverage grid where View::stale says.
  void refreshStale(View& view) const;
  // Of polygons [first, first + count), those facing away from o on a
  // closed convex solid that o lies outside of (bit k: polygon first + k):
  // never seen.
  unsigned hiddenBackFaces(size_t first, uint32_t count, const View& view) const;
  // Walks the hierarchy near to far, projecting the leaves that may be seen
  // (lists: room for the nodes' sample lists).
  void walk(View& view, std::vector<int32_t>& lists) const;
  std::vector<Polygon> polygons_;   // in the hierarchy's leaf order
  std::vector<Real> vx_, vy_, vz_;  // their vertices, 4 a polygon (padded to whole blocks)
  PolygonHierarchy hierarchy_;
  std::vector<Vec3> solidLo_, solidHi_;  // the closed convex solids' boxes
  // Of the z-buffer, in the gather's sample order (with a hierarchy only).
  std::unique_ptr<SampleCoverage<Real>> coverage_;
  LineTables<Real> lines_;  // line-ordered sets
  BinGrid<Real> bins_;      // sets without order
  // The set's index -> the gather's own sample order (padded); empty if they
  // are the same (line-ordered sets, unless regrouped into one family).
  std::vector<int32_t> inverse_;
  bool ordered_ = true;
  bool cull_ = false;  // walk the hierarchy with its tests (else every leaf, in the same order)
  Isa isa_ = activeIsa();
  Real wide_ = 0;  // W' = W (1 + 1e-5)
};

extern template class GradientSpaceGather<float>;
extern template class GradientSpaceGather<double>;

}  // namespace gspm
