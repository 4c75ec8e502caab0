#include "gather/gradient_space_gather.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <iterator>

#include "gather/convex_solids.hpp"
#include "gather/projected_polygon.hpp"
#include "gather/sample_coverage.hpp"
#include "gather/sample_list_tests.hpp"
#include "gather/sample_window_clip.hpp"
#include "gather/simd_lanes.hpp"

namespace gspm {

namespace {

// Guard on the plane offset c, only against division by zero (DESIGN.md 2.2):
// a polygon whose plane passes within eps of o is still projected.
template <typename Real>
constexpr Real kTinyOffset = Real(1e-30);

using projected::clampTo;
using projected::extent;
using projected::kEdgeSlack;
using projected::widened;
using sample_lists::enteredChildren;
using sample_lists::kDepthMargin;
using sample_lists::keepEntered;
using sample_lists::kListMax;
using sample_lists::mayTakeListed;
using simd::F32;
using simd::I32;
using simd::kBlock;
using simd::laneBits;
using simd::Lanes;
using simd::load;
using simd::mask32;
using simd::store;
using simd::U32;

}  // namespace

template <typename Real>
size_t GradientSpaceGather<Real>::quadCount() const {
  return size_t(std::count_if(polygons_.begin(), polygons_.end(),
                              [](const Polygon& p) { return p.count == 4; }));
}

template <typename Real>
GradientSpaceGather<Real>::GradientSpaceGather(const Scene& scene,
                                               std::shared_ptr<const SampleSet> samplesIn,
                                               Walk walkMode)
    : Gather(std::move(samplesIn)) {
  const SampleSet& set = samples();
  wide_ = widenedWindow(Real(set.window()));
  ordered_ = set.lineOrdered();
  // The gather's sample order -> the set's index; empty if they are the same.
  std::vector<uint32_t> order;

  if (ordered_)
    lines_ = LineTables<Real>(set, order);
  else
    bins_ = BinGrid<Real>(set, order);
  // The set's index -> the gather's, padded with a valid index.
  if (!order.empty()) {
    inverse_.assign(order.size() + kBlock, 0);
    for (size_t j = 0; j < order.size(); ++j) inverse_[order[j]] = int32_t(j);
  }

  // The polygons, in the hierarchy's leaf order where there is one.
  const std::vector<SoupPolygon> soup = buildPolygonSoup(scene);
  if (walkMode != Walk::Auto || soup.size() > kFlatPolygons) {
    std::vector<PolygonBox> boxes(soup.size());
    for (size_t k = 0; k < soup.size(); ++k) {
      boxes[k] = {soup[k].vertex[0], soup[k].vertex[0]};
      for (uint32_t j = 1; j < soup[k].count; ++j) {
        boxes[k].lo = glm::min(boxes[k].lo, soup[k].vertex[j]);
        boxes[k].hi = glm::max(boxes[k].hi, soup[k].vertex[j]);
      }
    }
    hierarchy_ = PolygonHierarchy(boxes);
  }
  cull_ = walkMode != Walk::Unculled && !hierarchy_.nodes().empty();
  ConvexSolids solids;
  if (cull_) {
    solids = findConvexSolids(soup);
    solidLo_ = std::move(solids.lo);
    solidHi_ = std::move(solids.hi);
  }
  polygons_.reserve(soup.size());
  for (size_t k = 0; k < soup.size(); ++k) {
    const size_t from = hierarchy_.nodes().empty() ? k : hierarchy_.order()[k];
    const SoupPolygon& sp = soup[from];
    Polygon poly{};
    for (int j = 0; j < 4; ++j) {
      vx_.push_back(Real(sp.vertex[j].x));
      vy_.push_back(Real(sp.vertex[j].y));
      vz_.push_back(Real(sp.vertex[j].z));
    }
    poly.normal = V3(sp.normal);
    poly.planeVertex = sp.planeVertex;
    poly.id[0] = sp.id[0];
    poly.id[1] = sp.id[1];
    poly.count = sp.count;
    poly.solid = solids.solidOf.empty() ? ConvexSolids::kNone : solids.solidOf[from];
    polygons_.push_back(poly);
  }
  for (std::vector<Real>* c : {&vx_, &vy_, &vz_}) c->resize(c->size() + kBlock, Real(0));

  // What the walk asks of the z-buffer, in the gather's own sample order
  // (also with culling off: small polygons are rasterised through it).
  if (!hierarchy_.nodes().empty()) {
    std::vector<Vec2> own(set.size());
    for (size_t k = 0; k < own.size(); ++k) own[k] = set.positions()[order.empty() ? k : order[k]];
    coverage_ = std::make_unique<SampleCoverage<Real>>(own);
  }
}

template <typename Real>
GradientSpaceGather<Real>::~GradientSpaceGather() = default;

template <typename Real>
size_t GradientSpaceGather<Real>::bytes() const {
  return polygons_.size() * sizeof(Polygon) + 3 * vx_.size() * sizeof(Real) + hierarchy_.bytes() +
         hierarchy_.order().size() * sizeof(uint32_t) + 2 * solidLo_.size() * sizeof(Vec3);
}

template <typename Real>
std::string_view GradientSpaceGather<Real>::name() const {
  return sizeof(Real) == sizeof(float) ? "projection" : "projection-double";
}

// One gather point: its frame, its buffers and what it has done so far.
template <typename Real>
struct GradientSpaceGather<Real>::View {
  V3 o, t, b, n;
  V3 columnSum;  // |t_i| + |b_i| + |n_i|: a world axis' largest reach in the frame
  Real* depth;
  uint32_t* ids;
  Real* coverage;  // SampleCoverage's scratch, or null without one
  // Per cell-ordered sample, 1 / its direction's world x, y, z (three
  // arrays of SampleCoverage::scratchSize()), once keepEntered listed it.
  Real* inverse[3];
  Isa isa;  // of the line and bin rasterisers' kernels
  // The union of the rectangles whose copies in the grid are older than the
  // z-buffer (older copies only cost culling power: w only grows); empty
  // (u0 > u1) when the copies are fresh.
  static constexpr std::array<Real, 4> kNoStale = {
      std::numeric_limits<Real>::max(), -std::numeric_limits<Real>::max(),
      std::numeric_limits<Real>::max(), -std::numeric_limits<Real>::max()};
  std::array<Real, 4> stale = kNoStale;
  // The samples that the leaf being projected may still win (SampleCoverage
  // cell-ordered indices), or null: then the grid is asked.
  const int32_t* list = nullptr;
  int listCount = 0;
  GatherWork work;
};

namespace {

// Node boxes are projected in float from float vertex positions; their
// corners' rounding is below kBoxRounding times the box's reach from o.
// (about 8 roundings of float).
template <typename Real>
constexpr Real kBoxRounding = Real(1.0 / (1 << 20));
// A box with a corner this close to the horizon, relative to its reach, is
// opened rather than projected: its corners' u, v are too uncertain there
// (beyond 89 degrees, past every set's window).
template <typename Real>
constexpr Real kGrazing = Real(64);
// A projected box's rectangle is widened by this much of (1 + |edge|):
// its and the polygons' rounding is below 1e-6 (reach / z) (1 + |u|), so
// below 6.4e-5 (1 + |u|) short of kGrazing.
template <typename Real>
constexpr Real kRectMargin = Real(1.0 / 4096);
// A polygon inside the window whose rectangle touches at most this many
// cells of the coverage grid is rasterised through the grid's few samples
// rather than by lines.
constexpr int kSmallPolygonCells = 16;
// Rectangles of more cells than this are not listed. (32 samples and 8
// cells until the slab test of keepEntered thinned the lists: 48 and 16
// measured 3% faster on the occlusion box at 2113 samples, 1% on the 10k
// sphere.)
constexpr int kListCells = 16;

}  // namespace

// A polygon's plane m . p = c in the frame as w(u, v) = (m . (u, v, 1)) / c
// = aU u + aV v + aC, and for a quad its diagonal P-Q: the plane through o,
// P and Q, oriented to be positive on R_A's side (triangle A).
// A polygon seen from its back (c > 0: o is behind its normal) has its w
// divided by 1 + kCoincidentFaceTolerance, its depth made that much farther:
// the rays' coincident-face rule (engine/embree_scene.hpp), so a front face
// in the same plane wins. It only lowers w, so every depth bound of the
// culling (which assumes a polygon no nearer than its nearest vertex) holds.
template <typename Real>
inline typename GradientSpaceGather<Real>::Plane GradientSpaceGather<Real>::planeOf(
    size_t k, const V3* p, const View& view) const {
  const Polygon& poly = polygons_[k];
  Plane pl;
  const size_t at = 4 * k + poly.planeVertex;
  const V3 d0 = V3(vx_[at], vy_[at], vz_[at]) - view.o;
  const Real c = glm::dot(poly.normal, d0);
  pl.ok = std::abs(c) > kTinyOffset<Real>;
  const Real invC = Real(1) / (c > Real(0) ? c * (Real(1) + Real(kCoincidentFaceTolerance)) : c);
  pl.aU = glm::dot(poly.normal, view.t) * invC;
  pl.aV = glm::dot(poly.normal, view.b) * invC;
  pl.aC = glm::dot(poly.normal, view.n) * invC;
  pl.diag = V3(Real(0), Real(0), Real(1));
  if (poly.count == 4) {
    pl.diag = glm::cross(p[0], p[2]);
    if (glm::dot(pl.diag, p[1]) < Real(0)) pl.diag = -pl.diag;
  }
  return pl;
}

template <typename Real>
void GradientSpaceGather<Real>::toFrame(size_t first, size_t count, const View& view, Real* x,
                                        Real* y, Real* z) const {
  using V = typename Lanes<Real>::V;
  const V3 o = view.o, t = view.t, b = view.b, n = view.n;
  for (size_t i = 4 * first, end = 4 * (first + count), j = 0; i < end; i += kBlock, j += kBlock) {
    const V dx = load<V>(vx_.data() + i) - o.x, dy = load<V>(vy_.data() + i) - o.y,
            dz = load<V>(vz_.data() + i) - o.z;
    store(x + j, dx * t.x + dy * t.y + dz * t.z);
    store(y + j, dx * b.x + dy * b.y + dz * b.z);
    store(z + j, dx * n.x + dy * n.y + dz * n.z);
  }
}

template <typename Real>
inline bool GradientSpaceGather<Real>::project(size_t index, const Real* x, const Real* y,
                                               const Real* z, View& view) const {
  const Polygon& poly = polygons_[index];
  const int count = int(poly.count);
  V3 p[4];
  bool above = false;
  for (int k = 0; k < count; ++k) {
    p[k] = V3(x[k], y[k], z[k]);
    above |= p[k].z > Real(0);
  }
  if (!above) return false;  // below the horizon
  const Real wide = wide_;

  // Outcodes against the four window planes: trivial reject and accept.
  unsigned all = 15u, any = 0u;
  for (int k = 0; k < count; ++k) {
    const Real wz = wide * p[k].z;
    const unsigned code = unsigned(p[k].x > wz) | unsigned(-p[k].x > wz) << 1 |
                          unsigned(p[k].y > wz) << 2 | unsigned(-p[k].y > wz) << 3;
    all &= code;
    any |= code;
  }
  if (all) return false;

  // A small polygon inside the window: its few samples through the grid,
  // or those of the leaf's list.
  enum class Small { No, Grid, List } small = Small::No;
  typename SampleCoverage<Real>::CellRange range{};
  Real su[4], sv[4], wNear = Real(0);
  std::array<Real, 4> sbox{};
  if (any == 0u && view.coverage) {
    bool positive = true;
    for (int k = 0; k < count; ++k) {
      positive &= p[k].z > Real(0);
      const Real invZ = Real(1) / p[k].z;
      su[k] = p[k].x * invZ;
      sv[k] = p[k].y * invZ;
    }
    sbox = widened(extent(su, sv, count));
    if (positive) {
      // Nothing to do unless a sample inside its rectangle is not already
      // nearer than its nearest vertex (every path caps w there).
      Real zmin = p[0].z;
      for (int k = 1; k < count; ++k) zmin = std::min(zmin, p[k].z);
      wNear = (Real(1) + kDepthMargin<Real>) / zmin;
      if (view.list) {
        // Only the leaf's samples can be won, by whichever path; mayTakeListed
        // found that this polygon may take one (rasterizeList's own tests
        // drop the others: outside sbox, or nearer than wNear).
        if (coverage_->cells(sbox[0], sbox[1], sbox[2], sbox[3]).count() <= kSmallPolygonCells)
          small = Small::List;
      } else {
        range = coverage_->cells(sbox[0], sbox[1], sbox[2], sbox[3]);
        if (range.count() <= kSmallPolygonCells) {
          if (!coverage_->mayBeSeen(view.coverage, range, sbox[0], sbox[1], sbox[2], sbox[3],
                                    wNear))
            return true;
          small = Small::Grid;
        }
      }
    }
  }
  // (One call for every path: the same polygon's plane must round the same
  // way whichever path rasterises it.)
  const Plane pl = planeOf(index, p, view);
  if (!pl.ok) return false;
  if (small != Small::No) {
    refreshStale(view);  // (rasterizeSmall and rasterizeList depth-test the copies)
    typename SampleCoverage<Real>::SmallEdges edges;
    if (!edges.set(su, sv, count, kEdgeSlack<Real>)) return true;
    const Real side[3] = {pl.diag.x, pl.diag.y, pl.diag.z};
    view.work.samplesWritten +=
        small == Small::List
            ? coverage_->rasterizeList(view.coverage, view.list, view.listCount, edges, sbox.data(),
                                       pl.aU, pl.aV, pl.aC, wNear, side, poly.id, view.depth,
                                       view.ids)
            : coverage_->rasterizeSmall(view.coverage, range, edges, sbox.data(), pl.aU, pl.aV,
                                        pl.aC, wNear, side, poly.id, view.depth, view.ids);
    return true;
  }
  const Real aU = pl.aU, aV = pl.aV, aC = pl.aC;
  const V3 diag = pl.diag;

  V3 clipped[kMaxClippedPolygonVertices];
  const V3* poly3 = p;
  int nv = count;
  if (any) {
    nv = clipToSampleWindow(p, count, wide, clipped, any);
    if (nv < 3) return false;
    poly3 = clipped;
  }
  // No point of it is nearer than its nearest (clipped) vertex; the plane
  // within the edge slack of a polygon seen edge-on may be (and culling
  // counts on the cap: a node nearer than its nearest corner is never won).
  Real zNear = poly3[0].z;
  for (int k = 1; k < nv; ++k) zNear = std::min(zNear, poly3[k].z);
  const Real wCap =
      zNear > Real(0) ? (Real(1) + kDepthMargin<Real>) / zNear : std::numeric_limits<Real>::max();
  Real u[kMaxClippedPolygonVertices] = {}, v[kMaxClippedPolygonVertices] = {};
  for (int k = 0; k < nv; ++k) {
    // After the clip z > 0 up to rounding; never divide by z <= 0.
    const Real zk = poly3[k].z > std::numeric_limits<Real>::min()
                        ? poly3[k].z
                        : std::numeric_limits<Real>::min();
    const Real invZ = Real(1) / zk;
    u[k] = clampTo(poly3[k].x * invZ, wide);
    v[k] = clampTo(poly3[k].y * invZ, wide);
  }
  const std::array<Real, 4> box = extent(u, v, nv);
  // Hidden everywhere it could write (behind what is already drawn at every
  // sample in its rectangle, at its nearest vertex's depth): not rasterised.
  // On the occlusion box at 145 samples 180 of the 207 polygons that took
  // this path wrote nothing.
  if (view.coverage && zNear > Real(0)) {
    const std::array<Real, 4> reach = widened(box);
    if (view.list) {
      int32_t seen[kListMax];
      if (coverage_->select(view.coverage, view.list, view.listCount, reach.data(), wCap, seen) ==
          0)
        return true;
    } else if (!coverage_->mayBeSeen(view.coverage,
                                     coverage_->cells(reach[0], reach[1], reach[2], reach[3]),
                                     reach[0], reach[1], reach[2], reach[3], wCap)) {
      return true;
    }
  }
  uint64_t& written = view.work.samplesWritten;
  const uint64_t before = written;
  const Affine<Real> depthPlane{aU, aV, aC}, side{diag.x, diag.y, diag.z};
  if (ordered_)
    lines_.rasterize(u, v, nv, box, depthPlane, wCap, side, poly.id, view.depth, view.ids, written,
                     view.isa);
  else
    bins_.rasterize(u, v, nv, depthPlane, wCap, side, poly.id, view.depth, view.ids, written,
                    view.isa);
  // The grid's copies are brought up to date before a small polygon reads
  // them or the leaf ends (View::stale): a leaf's big polygons are often
  // neighbours (a box's faces, the room's walls), one refresh for them all.
  if (view.coverage && written != before) {
    const std::array<Real, 4> wide4 = widened(box);
    view.stale = {std::min(view.stale[0], wide4[0]), std::max(view.stale[1], wide4[1]),
                  std::min(view.stale[2], wide4[2]), std::max(view.stale[3], wide4[3])};
  }
  return true;
}

template <typename Real>
inline void GradientSpaceGather<Real>::refreshStale(View& view) const {
  if (view.stale[0] > view.stale[1]) return;  // (empty)
  coverage_->refresh(view.coverage, view.depth, view.stale[0], view.stale[1], view.stale[2],
                     view.stale[3]);
  view.stale = View::kNoStale;
}

template <typename Real>
unsigned GradientSpaceGather<Real>::hiddenBackFaces(size_t first, uint32_t count,
                                                    const View& view) const {
  unsigned hidden = 0u;
  const V3 o = view.o;
  for (uint32_t k = 0; k < count; ++k) {
    const Polygon& poly = polygons_[first + k];
    if (poly.solid < 0) continue;
    // Outside the solid's box, exactly (the box is the floats' min / max),
    // so outside the solid: from inside every polygon of it faces away.
    const V3 lo(solidLo_[size_t(poly.solid)]), hi(solidHi_[size_t(poly.solid)]);
    if (!(o.x < lo.x || o.x > hi.x || o.y < lo.y || o.y > hi.y || o.z < lo.z || o.z > hi.z))
      continue;
    const size_t at = 4 * (first + k) + poly.planeVertex;
    if (glm::dot(poly.normal, V3(vx_[at], vy_[at], vz_[at]) - o) > Real(0)) hidden |= 1u << k;
  }
  return hidden;
}

template <typename Real>
void GradientSpaceGather<Real>::walk(View& view, std::vector<int32_t>& lists) const {
  using V = typename Lanes<Real>::V;
  using I = typename Lanes<Real>::I;
  static_assert(WideNode::kWidth == kBlock);
  const std::vector<WideNode>& nodes = hierarchy_.nodes();
  const V3 t = view.t, b = view.b, n = view.n, o = view.o;
  const Real wide = wide_;
  const V zero = V{} * Real(0);
  // Children waiting, nearest on top: the node's index and its info, and
  // its list of samples (count < 0: none, ask the grid), which lives in
  // `lists` at [list, list + count), the lists in push order.
  struct Entry {
    uint32_t index, info;
    int32_t list, count;
  };
  constexpr int kStack = WideNode::kWidth * 128;
  Entry stack[kStack];
  lists.resize(size_t(kStack) * kListMax);
  int32_t* const arena = lists.data();
  int top = 0;
  stack[top++] = {0u, WideNode::kInner, 0, -1};
  while (top > 0) {
    const Entry e = stack[--top];
    // Every list above e's belonged to entries already walked.
    const int32_t* list = e.count >= 0 ? arena + e.list : nullptr;
    if (e.info & WideNode::kLeaf) {
      const uint32_t count = e.info & ~WideNode::kLeaf;
      // Back faces of closed solids first (on the occlusion box of 3,371
      // boxes half the polygons projected were), then, with a list, the
      // small polygons that take none of its samples (most of them), all
      // at once before project().
      unsigned take = (1u << count) - 1u;
      if (!solidLo_.empty()) take &= ~hiddenBackFaces(e.index, count, view);
      if (take == 0u) continue;
      Real x[4 * PolygonHierarchy::kLeafPolygons + kBlock], y[std::size(x)], z[std::size(x)];
      toFrame(e.index, count, view, x, y, z);
      view.list = list;
      view.listCount = e.count;
      if (list) take &= mayTakeListed(count, x, y, z, list, e.count, *coverage_, view.coverage);
      for (unsigned bits = take; bits != 0u; bits &= bits - 1u) {
        const uint32_t k = uint32_t(__builtin_ctz(bits));
        project(e.index + k, x + 4 * k, y + 4 * k, z + 4 * k, view);
      }
      refreshStale(view);
      view.list = nullptr;
      view.work.polygonsProjected += uint32_t(__builtin_popcount(take));
      continue;
    }
    const WideNode& node = nodes[e.index];
    // All children at once, one per lane (DESIGN.md 7.1): their boxes' eight
    // corners in the frame, the nearest height, the bounding rectangle of
    // the corners' (u, v) where every corner is well above the horizon.
    const V lx = __builtin_convertvector(load<typename Lanes<float>::V>(node.lo[0]), V),
            ly = __builtin_convertvector(load<typename Lanes<float>::V>(node.lo[1]), V),
            lz = __builtin_convertvector(load<typename Lanes<float>::V>(node.lo[2]), V);
    const V sx = __builtin_convertvector(load<typename Lanes<float>::V>(node.hi[0]), V) - lx,
            sy = __builtin_convertvector(load<typename Lanes<float>::V>(node.hi[1]), V) - ly,
            sz = __builtin_convertvector(load<typename Lanes<float>::V>(node.hi[2]), V) - lz;
    const I valid = sx >= Real(0);  // empty slots have lo > hi
    const V dx = lx - o.x, dy = ly - o.y, dz = lz - o.z;
    const auto absV = [](const V& x) { return x < Real(0) ? -x : x; };
    int32_t childList[WideNode::kWidth][kListMax];
    int childCount[WideNode::kWidth];
    unsigned visit = 0u;
    if (list) {
      // The box's reach from o, bounded without the frame (|frame coordinate
      // sums| <= world coordinates times columnSum); grown by its rounding
      // (16 times the corners') and by the polygons' edge slack at the
      // window's edge, at that reach.
      const V reach = (absV(dx) + sx) * view.columnSum.x + (absV(dy) + sy) * view.columnSum.y +
                      (absV(dz) + sz) * view.columnSum.z;
      const V grow = reach * (Real(16) * kBoxRounding<Real> +
                              Real(8) * kEdgeSlack<Real> * (Real(1) + Real(2) * wide));
      visit = enteredChildren(dx, dy, dz, sx, sy, sz, grow, valid, list, e.count, view.inverse,
                              view.coverage, childList, childCount);
    } else {
      const V cx = dx * t.x + dy * t.y + dz * t.z, cy = dx * b.x + dy * b.y + dz * b.z,
              cz = dx * n.x + dy * n.y + dz * n.z;
      // A world axis' step in the frame, per child.
      const V xx = sx * t.x, xy = sx * b.x, xz = sx * n.x;
      const V yx = sy * t.y, yy = sy * b.y, yz = sy * n.y;
      const V zx = sz * t.z, zy = sz * b.z, zz = sz * n.z;
      const V big = zero + std::numeric_limits<Real>::max();
      V zmin = big, zmax = -big, u0 = big, u1 = -big, v0 = big, v1 = -big;
      V xmin = big, xmax = -big, ymin = big, ymax = -big;
      for (int corner = 0; corner < 8; ++corner) {
        V X = cx, Y = cy, Z = cz;
        if (corner & 1) X += xx, Y += xy, Z += xz;
        if (corner & 2) X += yx, Y += yy, Z += yz;
        if (corner & 4) X += zx, Y += zy, Z += zz;
        zmin = Z < zmin ? Z : zmin;
        zmax = Z > zmax ? Z : zmax;
        xmin = X < xmin ? X : xmin;
        xmax = X > xmax ? X : xmax;
        ymin = Y < ymin ? Y : ymin;
        ymax = Y > ymax ? Y : ymax;
        const V iz = Real(1) / Z;
        const V U = X * iz, W = Y * iz;
        u0 = U < u0 ? U : u0;
        u1 = U > u1 ? U : u1;
        v0 = W < v0 ? W : v0;
        v1 = W > v1 ? W : v1;
      }
      const V reach = absV(cx) + absV(cy) + absV(cz) + sx * view.columnSum.x +
                      sy * view.columnSum.y + sz * view.columnSum.z;
      const V rounding = reach * kBoxRounding<Real>;
      const I above = valid & (zmax > -rounding);
      const I grazing = above & (zmin * kGrazing<Real> <= reach);  // at the horizon, or holding o
      // Such a box is still bounded where it lies off the frame's z axis:
      // inside the window |x|, |y| <= wide z, so its points there have
      // z >= zLow; then it is projected as the box of its corners' frame
      // ranges, x / z over [x0, x1] x [zLow, z1]. Only a box too close to o
      // for that (zLow within the rounding of the horizon) is opened.
      const auto vmin = [](const V& l, const V& r) { return l < r ? l : r; };
      const auto vmax = [](const V& l, const V& r) { return l > r ? l : r; };
      const V gapX = vmax(vmax(xmin, -xmax), zero), gapY = vmax(vmax(ymin, -ymax), zero);
      const V zLow =
          vmax(zmin, (vmax(gapX, gapY) - rounding) * ((Real(1) - kRectMargin<Real>) / wide)) -
          rounding;
      const V zHigh = zmax + rounding;
      const I open = grazing & (zLow * kGrazing<Real> <= reach);
      const I bounded = grazing & ~open;
      I unseen = bounded & (zLow > zHigh);  // no point of it inside the window
      if (laneBits(bounded) != 0u) {
        const V izLow = Real(1) / zLow, izHigh = Real(1) / zHigh;
        u0 = bounded ? vmin(xmin * izLow, xmin * izHigh) : u0;
        u1 = bounded ? vmax(xmax * izLow, xmax * izHigh) : u1;
        v0 = bounded ? vmin(ymin * izLow, ymin * izHigh) : v0;
        v1 = bounded ? vmax(ymax * izLow, ymax * izHigh) : v1;
        zmin = bounded ? zLow + rounding : zmin;  // (wNear takes the rounding off again)
      }
      u0 -= kRectMargin<Real> * (Real(1) + absV(u0));
      u1 += kRectMargin<Real> * (Real(1) + absV(u1));
      v0 -= kRectMargin<Real> * (Real(1) + absV(v0));
      v1 += kRectMargin<Real> * (Real(1) + absV(v1));
      const I inWindow = (u0 <= wide) & (u1 >= -wide) & (v0 <= wide) & (v1 >= -wide) & ~unseen;
      const V wNear = (Real(1) + kDepthMargin<Real>) / (zmin - rounding);
      // How far the slab test grows a box: its rounding, and the rectangle's
      // margin (which holds the polygons' edge slack) at the box's reach.
      const V grow = rounding + reach * (kRectMargin<Real> * (Real(1) + wide));
      // Without culling every child is visited, in the same order. The
      // children that may be seen, and, where their rectangle touches few
      // cells, their lists from the grid.
      visit = laneBits(cull_ ? (open | (above & inWindow)) : valid);
      std::fill(std::begin(childCount), std::end(childCount), -1);
      if (cull_) {
        for (unsigned test = laneBits(above & inWindow & ~open); test != 0u; test &= test - 1u) {
          const int q = __builtin_ctz(test);
          const Real a0 = std::max(u0[q], -wide), a1 = std::min(u1[q], wide),
                     b0 = std::max(v0[q], -wide), b1 = std::min(v1[q], wide);
          const auto range = coverage_->cells(a0, a1, b0, b1);
          // A rectangle of many cells is likely to hold more samples than
          // a list takes: the grid's first one decides.
          if (range.count() > kListCells) {
            if (!coverage_->mayBeSeen(view.coverage, range, a0, a1, b0, b1, wNear[q]))
              visit &= ~(1u << q);
            continue;
          }
          childCount[q] = coverage_->collect(view.coverage, range, a0, a1, b0, b1, wNear[q],
                                             childList[q], kListMax);
          if (childCount[q] > 0)
            childCount[q] =
                keepEntered(dx[q], dy[q], dz[q], sx[q], sy[q], sz[q], grow[q], childList[q],
                            childCount[q], t, b, n, *coverage_, view.coverage, view.inverse);
          if (childCount[q] == 0) visit &= ~(1u << q);
        }
      }
    }
    // Push far to near (by the distance from o to the box's centre), so the
    // nearest is on top.
    const V mx = dx + Real(0.5) * sx, my = dy + Real(0.5) * sy, mz = dz + Real(0.5) * sz;
    // Only the children visited are sorted: a stable sort of a subset keeps
    // their order in the sort of all, so the unculled walk's order is the
    // culled one's with the culled children left out.
    Real distance[WideNode::kWidth];
    store(distance, mx * mx + my * my + mz * mz);
    int order[WideNode::kWidth], count = 0;
    for (unsigned bits = visit; bits != 0u; bits &= bits - 1u) {
      const int q = __builtin_ctz(bits);
      int k = count++;
      for (; k > 0 && distance[order[k - 1]] < distance[q]; --k) order[k] = order[k - 1];
      order[k] = q;
    }
    int32_t at = e.list;  // e's list is spent: its children's go there
    for (int k = 0; k < count; ++k) {
      const int q = order[k];
      const uint32_t child = node.child[q], info = node.info[q];
      stack[top++] = {child, info, at, childCount[q]};
      if (childCount[q] > 0) {
        std::copy(childList[q], childList[q] + childCount[q], arena + at);
        at += childCount[q];
      }
      // What each child will read, asked for now: at 1M triangles the walk
      // waits on memory more than it computes.
      if (info & WideNode::kLeaf) {
        __builtin_prefetch(vx_.data() + 4 * size_t(child));
        __builtin_prefetch(vy_.data() + 4 * size_t(child));
        __builtin_prefetch(vz_.data() + 4 * size_t(child));
        __builtin_prefetch(polygons_.data() + child);
      } else {
        const char* bytes = reinterpret_cast<const char*>(nodes.data() + child);
        for (size_t line = 0; line < sizeof(WideNode); line += 64) __builtin_prefetch(bytes + line);
      }
    }
    ++view.work.nodesVisited;
  }
}

template <typename Real>
void GradientSpaceGather<Real>::gather(const GatherFrame& frame, GatherContext& ctx) const {
#if GSPM_HAVE_V3
  if (isa_ == Isa::X86_64_V3) return gatherV3(frame, ctx);
#endif
  gatherBaseline(frame, ctx);
}

template <typename Real>
void GradientSpaceGather<Real>::gatherBaseline(const GatherFrame& frame, GatherContext& ctx) const {
  gatherWith(frame, ctx, Isa::X86_64);
}

template <typename Real>
GSPM_TARGET_V3 void GradientSpaceGather<Real>::gatherV3(const GatherFrame& frame,
                                                        GatherContext& ctx) const {
  gatherWith(frame, ctx, Isa::X86_64_V3);
}

namespace {

// A thread's buffers for the projection: the z-buffer, the coverage grid's
// copies, permuted ids and the flat path's vertices in one array, and the
// walk's sample lists.
template <typename Real>
struct ProjectionScratch final : GatherScratch {
  std::vector<Real> buffer;
  std::vector<int32_t> sampleLists;
  std::vector<Real> inverse;  // the listed samples' inverse directions (View::inverse)
  size_t bytes() const override {
    return (buffer.capacity() + inverse.capacity()) * sizeof(Real) +
           sampleLists.capacity() * sizeof(int32_t);
  }
};

}  // namespace

#if GSPM_HAVE_V3
namespace {
// Sample i of the set is j = inverse[i] of the gather's order: eight at a
// time with AVX2's gathers; returns how far it got (whole blocks).
GSPM_TARGET_V3 size_t unpermuteV3(size_t n, const int32_t* inverse, const float* depth,
                                  const uint32_t* ids, float* height, uint32_t* out) {
  size_t i = 0;
  for (; i + kBlock <= n; i += kBlock) {
    const __m256i j = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(inverse + i));
    const __m256 w = _mm256_i32gather_ps(depth, j, 4);
    const __m256i id = _mm256_i32gather_epi32(reinterpret_cast<const int*>(ids), j, 4);
    const __m256 seen = _mm256_cmp_ps(w, _mm256_setzero_ps(), _CMP_GT_OQ);
    _mm256_storeu_ps(height + i, _mm256_blendv_ps(_mm256_set1_ps(kInfinity),
                                                  _mm256_div_ps(_mm256_set1_ps(1.0f), w), seen));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + i),
                        _mm256_castps_si256(_mm256_blendv_ps(
                            _mm256_castsi256_ps(_mm256_set1_epi32(int(kNoTriangle))),
                            _mm256_castsi256_ps(id), seen)));
  }
  return i;
}
}  // namespace
#endif

template <typename Real>
inline void GradientSpaceGather<Real>::gatherWith(const GatherFrame& frame, GatherContext& ctx,
                                                  Isa isa) const {
  const size_t n = samples().size();
  const size_t nPad = n + kBlock;  // every array is read and written kBlock at a time
  // A set without order (or with its lines regrouped) is rasterised in the
  // gather's own order, into ids kept in the scratch too, then put in the
  // set's order.
  const bool permuted = !inverse_.empty();
  const size_t idSlots = permuted ? (nPad * sizeof(uint32_t) + sizeof(Real) - 1) / sizeof(Real) : 0;
  const bool covered = !hierarchy_.nodes().empty();
  const size_t coverageSlots = covered ? coverage_->scratchSize() : 0;
  // The flat path's vertices in the frame, at the end.
  const size_t frameSlots = hierarchy_.nodes().empty() ? 3 * (4 * polygons_.size() + kBlock) : 0;
  ProjectionScratch<Real>& own = ctx.gatherScratch<ProjectionScratch<Real>>();
  std::vector<Real>& scratch = own.buffer;
  scratch.resize(nPad + coverageSlots + idSlots + frameSlots);
  ctx.hits.triangle.resize(nPad);
  ctx.hits.height.resize(nPad);
  View view;
  view.isa = isa;
  view.depth = scratch.data();  // w = 1/h; 0 = nothing seen
  view.coverage = covered ? view.depth + nPad : nullptr;
  // (Only ever accessed through memcpy.)
  view.ids = permuted ? reinterpret_cast<uint32_t*>(view.depth + nPad + coverageSlots)
                      : ctx.hits.triangle.data();
  {
    using V = typename Lanes<Real>::V;
    for (size_t i = 0; i < n; i += kBlock)
      store(view.depth + i, V{});  // up to n + kBlock - 1 < nPad
  }
  if (covered) coverage_->clear(view.coverage);
  own.inverse.resize(3 * coverageSlots);
  for (int axis = 0; axis < 3; ++axis)
    view.inverse[axis] = covered ? own.inverse.data() + axis * coverageSlots : nullptr;
  view.o = V3(frame.origin);
  view.t = V3(frame.frame.t);
  view.b = V3(frame.frame.b);
  view.n = V3(frame.frame.n);
  view.columnSum = glm::abs(view.t) + glm::abs(view.b) + glm::abs(view.n);

  if (hierarchy_.nodes().empty()) {
    // Every polygon's vertices into the frame at once, then each projected.
    const size_t slots = 4 * polygons_.size() + kBlock;
    std::vector<Real>& local = own.buffer;
    Real* x = local.data() + (local.size() - 3 * slots);
    Real* y = x + slots;
    Real* z = y + slots;
    toFrame(0, polygons_.size(), view, x, y, z);
    for (size_t k = 0; k < polygons_.size(); ++k) project(k, x + 4 * k, y + 4 * k, z + 4 * k, view);
    view.work.polygonsProjected = polygons_.size();
  } else {
    walk(view, own.sampleLists);
  }
  ctx.work = view.work;
  Real* depth = view.depth;
  uint32_t* ids = view.ids;

  float* height = ctx.hits.height.data();
  if (!permuted) {
    using V = typename Lanes<Real>::V;
    for (size_t i = 0; i < n; i += kBlock) {
      const V w = load<V>(depth + i);
      const I32 seen = mask32(w > Real(0));
      const F32 h = __builtin_convertvector(Real(1) / w, F32);
      store(height + i, seen ? h : F32{} + kInfinity);
      store(ids + i, seen ? load<U32>(ids + i) : U32{} + kNoTriangle);
    }
  } else {
    // From the gather's order (the bin grid's, or regrouped lines') to the
    // set's, through the inverse order: sample i of the set is j = inverse_[i]
    // here (eight at a time with AVX2 gathers).
    uint32_t* out = ctx.hits.triangle.data();
    size_t i = 0;
#if GSPM_HAVE_V3
    if constexpr (sizeof(Real) == sizeof(float))
      if (isa == Isa::X86_64_V3)
        i = unpermuteV3(n, inverse_.data(), reinterpret_cast<const float*>(depth), ids, height,
                        out);
#endif
    for (; i < n; ++i) {
      const size_t j = size_t(inverse_[i]);
      const Real w = depth[j];
      const bool seen = w > Real(0);
      uint32_t id;
      std::memcpy(&id, ids + j, sizeof id);
      height[i] = seen ? float(Real(1) / w) : kInfinity;
      out[i] = seen ? id : kNoTriangle;
    }
  }
  ctx.hits.triangle.resize(n);
  ctx.hits.height.resize(n);
}

template class GradientSpaceGather<float>;
template class GradientSpaceGather<double>;

}  // namespace gspm
