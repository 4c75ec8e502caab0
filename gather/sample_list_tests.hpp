// What the projection walk's sample lists ask (gradient_space_gather.cpp,
// DESIGN.md 7.1): which children's boxes each listed sample's direction
// enters before the depth written there (keepEntered, where the grid made
// the list; enteredChildren, below a list), and which of a leaf's polygons
// may take one of its samples (mayTakeListed). Eight lanes at a time, in
// the gather's one SIMD dialect: included by the gather's .cpp only.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "engine/math.hpp"
#include "gather/polygon_hierarchy.hpp"
#include "gather/projected_polygon.hpp"
#include "gather/sample_coverage.hpp"
#include "gather/simd_lanes.hpp"

namespace gspm::sample_lists {

using projected::kEdgeSlack;
using simd::kBlock;
using simd::laneBits;
using simd::Lanes;
using simd::load;

// A polygon's nearest depth is made nearer by this factor, beyond the
// rounding of its w (every depth test of the culling uses it).
template <typename Real>
constexpr Real kDepthMargin = Real(1.0 / 4096);
// A node whose rectangle holds at most this many samples that it may still
// win carries them as a list to its children and leaves, which then test
// those samples instead of asking the grid.
constexpr int kListMax = 48;

// The test is project()'s for a small polygon with a list (the rectangle
// of its vertices' (u, v), the samples' copies against its nearest
// vertex), wider by a margin, so it never drops a polygon that would take a
// sample: four vertices a polygon, two polygons a register, the rectangles
// then four to a register against two samples at a time. Polygons with a
// vertex at or below the horizon, or far outside the window, are kept.
template <typename Real>
unsigned mayTakeListed(uint32_t count, const Real* x, const Real* y, const Real* z,
                       const int32_t* list, int listCount, const SampleCoverage<Real>& coverage,
                       const Real* copies) {
  using V = typename Lanes<Real>::V;
  using I = typename Lanes<Real>::I;
  static_assert(kBlock == 8 && PolygonHierarchy::kLeafPolygons == 4);
  // Per lane, the min / max over its polygon's four lanes.
  const auto vmin = [](const V& a, const V& b) { return a < b ? a : b; };
  const auto vmax = [](const V& a, const V& b) { return a > b ? a : b; };
  const auto groupMin = [&](const V& a) {
    const V m = vmin(a, __builtin_shufflevector(a, a, 1, 0, 3, 2, 5, 4, 7, 6));
    return vmin(m, __builtin_shufflevector(m, m, 2, 3, 0, 1, 6, 7, 4, 5));
  };
  const auto groupMax = [&](const V& a) {
    const V m = vmax(a, __builtin_shufflevector(a, a, 1, 0, 3, 2, 5, 4, 7, 6));
    return vmax(m, __builtin_shufflevector(m, m, 2, 3, 0, 1, 6, 7, 4, 5));
  };
  const auto absV = [](const V& a) { return a < Real(0) ? -a : a; };
  // Four times project()'s widening, and a nearest depth a hair nearer.
  const Real pad = Real(8) * kEdgeSlack<Real>;
  const Real far = Real(1) / (Real(16) * std::numeric_limits<Real>::epsilon());
  // Per half (polygons 2 half and 2 half + 1, four lanes each), the edge
  // functions e = ea u + eb v + ec of vertex k to k + 1 (a triangle's
  // repeated last vertex gives one edge of zero, true everywhere), and the
  // rectangle and nearest depth of each polygon in all four of its lanes.
  V ea[2] = {}, eb[2] = {}, ec[2] = {}, tol[2] = {}, ru0[2] = {}, ru1[2] = {}, rv0[2] = {},
    rv1[2] = {}, rw[2] = {};
  unsigned kept = 0u;  // not tested: kept whatever the samples
  for (uint32_t half = 0; half < 2; ++half) {
    if (2 * half >= count) {  // (polygons 2 and 3 absent: never taken)
      ea[1] = ea[0], eb[1] = eb[0], ec[1] = ec[0], tol[1] = tol[0];
      ru0[1] = ru0[0], ru1[1] = ru1[0], rv0[1] = rv0[0], rv1[1] = rv1[0], rw[1] = rw[0];
      break;
    }
    const V X = load<V>(x + kBlock * half), Y = load<V>(y + kBlock * half),
            Z = load<V>(z + kBlock * half);
    const V zmin = groupMin(Z), iz = Real(1) / Z;
    const V U = X * iz, W = Y * iz;
    const V Un = __builtin_shufflevector(U, U, 1, 2, 3, 0, 5, 6, 7, 4),
            Wn = __builtin_shufflevector(W, W, 1, 2, 3, 0, 5, 6, 7, 4);
    ea[half] = W - Wn;
    eb[half] = Un - U;
    ec[half] = -(ea[half] * U + eb[half] * W);
    // SmallEdges' tolerance, 16 times: rasterizeList's own test, of
    // either winding, and the line rasteriser's slack (a polygon of the
    // leaf that takes the lines' path) are inside this one whatever the
    // rounding; still a millionth of a sample spacing.
    tol[half] = (Real(16) * kEdgeSlack<Real>)*(absV(ea[half]) + absV(eb[half])) *
                (Real(1) + absV(U) + absV(W));
    V u0 = groupMin(U), u1 = groupMax(U), v0 = groupMin(W), v1 = groupMax(W);
    const I tested = (zmin > Real(0)) & (absV(u0) < far) & (absV(u1) < far) & (absV(v0) < far) &
                     (absV(v1) < far);
    // (untested: an empty rectangle, and kept)
    ru0[half] = tested ? u0 - pad * (Real(1) + absV(u0)) : V{} + Real(1);
    ru1[half] = tested ? u1 + pad * (Real(1) + absV(u1)) : V{} - Real(1);
    rv0[half] = v0 - pad * (Real(1) + absV(v0));
    rv1[half] = v1 + pad * (Real(1) + absV(v1));
    rw[half] = (Real(1) + Real(2) * kDepthMargin<Real>) / zmin;
    const unsigned bits = laneBits(tested);
    kept |= ((~bits & 1u) | (~bits >> 3 & 2u)) << (2 * half);
  }
  const uint32_t all = (1u << count) - 1u;
  kept &= all;
  // Polygon p in lanes p and p + 4.
  const auto spread = [](const V& a, const V& b) {
    return __builtin_shufflevector(a, b, 0, 4, 8, 12, 0, 4, 8, 12);
  };
  V u0 = spread(ru0[0], ru0[1]), u1 = spread(ru1[0], ru1[1]);
  const V v0 = spread(rv0[0], rv0[1]), v1 = spread(rv1[0], rv1[1]), wNear = spread(rw[0], rw[1]);
  {  // polygons count..3 absent: empty rectangles
    const I absent = I{0, 1, 2, 3, 0, 1, 2, 3} >= (I{} + int(count));
    u0 = absent ? V{} + Real(1) : u0;
    u1 = absent ? V{} - Real(1) : u1;
  }
  // Of polygons `of` (bit p: polygon p), those whose edges hold (u, v):
  // without branches, bit 4 p + k of ge and le for edge k of polygon p.
  const auto insideEdges = [&](unsigned of, Real u, Real v) {
    const V e0 = eb[0] * v + (ea[0] * u + ec[0]), e1 = eb[1] * v + (ea[1] * u + ec[1]);
    const unsigned ge = laneBits(e0 >= -tol[0]) | laneBits(e1 >= -tol[1]) << 8;
    const unsigned le = laneBits(e0 <= tol[0]) | laneBits(e1 <= tol[1]) << 8;
    const auto allFour = [](unsigned b) {  // bit p: the four bits of group p set
      b &= b >> 1;
      b &= b >> 2;
      return (b & 1u) | (b >> 3 & 2u) | (b >> 6 & 4u) | (b >> 9 & 8u);
    };
    return of & (allFour(ge) | allFour(le));
  };
  unsigned hit = 0u;
  const int n = listCount;
  for (int k = 0; k < n && (hit | kept) != all; k += 2) {
    const int32_t a = list[k], b = list[k + 1 < n ? k + 1 : k];
    const Real ua = coverage.u(a), ub = coverage.u(b), va = coverage.v(a), vb = coverage.v(b),
               da = copies[a], db = copies[b];
    const V U = {ua, ua, ua, ua, ub, ub, ub, ub}, W = {va, va, va, va, vb, vb, vb, vb},
            D = {da, da, da, da, db, db, db, db};
    unsigned in = laneBits((U >= u0) & (U <= u1) & (W >= v0) & (W <= v1) & (D <= wNear));
    // Of those, the polygons whose edges hold the sample: a rectangle holds
    // about twice a small triangle's area, and a polygon kept for nothing
    // costs project() its whole setup (docs/gather.md has the counts).
    if (in != 0u) in = insideEdges(in & 15u, ua, va) | insideEdges(in >> 4, ub, vb) << 4;
    hit |= (in | in >> 4) & 15u;
  }
  return (hit | kept) & all;
}

// The lanes whose ray o + t d (d = u t + v b + n, so t is the height that
// w = 1 / t encodes) meets the box whose slab planes it crosses at t = a
// and t = b on each axis, ahead of o, and enters it no farther than the
// depth D written at its sample (D = 0: nothing written there yet).
template <typename V, typename D>
inline auto entersBefore(const V& ax, const V& bx, const V& ay, const V& by, const V& az,
                         const V& bz, const D& depth) {
  using Real = std::remove_cv_t<std::remove_reference_t<decltype(ax[0])>>;
  const auto vmin = [](const V& l, const V& r) { return l < r ? l : r; };
  const auto vmax = [](const V& l, const V& r) { return l > r ? l : r; };
  const V tNear = vmax(vmax(vmin(ax, bx), vmin(ay, by)), vmin(az, bz));
  const V tFar = vmin(vmin(vmax(ax, bx), vmax(ay, by)), vmax(az, bz));
  return (tNear <= tFar) & (tFar >= Real(0)) & (tNear * depth <= Real(1) + kDepthMargin<Real>);
}

// Of a child's list, the samples whose direction u t + v b + n enters its
// box (from - o to from - o + size, grown by `grow`) no farther than the
// depth already written there: a ray's slab test, eight samples at a time.
// The rectangle test before it bounds the directions only; this one also
// drops the samples that pass beside a thin or slanted box inside its
// rectangle, and those where the box lies behind what is drawn (the box's
// nearest corner may be nearer than the sample's own entry point).
template <typename Real>
int keepEntered(Real fx, Real fy, Real fz, Real sx, Real sy, Real sz, Real grow, int32_t* list,
                int count, const glm::vec<3, Real>& t, const glm::vec<3, Real>& b,
                const glm::vec<3, Real>& n, const SampleCoverage<Real>& coverage,
                const Real* copies, Real* const inverse[3]) {
  using V = typename Lanes<Real>::V;
  using I = typename Lanes<Real>::I;
  const I lanes = __builtin_convertvector(Lanes<Real>::lanes(), I);
  fx -= grow, fy -= grow, fz -= grow;
  sx += Real(2) * grow, sy += Real(2) * grow, sz += Real(2) * grow;
  const Real tiny = Real(1e-20);
  const auto away = [&](const V& d) {  // no component within tiny of 0
    return d < Real(0) ? (d > -tiny ? V{} - tiny : d) : (d < tiny ? V{} + tiny : d);
  };
  int kept = 0;
  for (int k = 0; k < count; k += kBlock) {
    alignas(64) Real uu[kBlock], vv[kBlock], ww[kBlock];
    alignas(64) int32_t jj[kBlock];
    for (int q = 0; q < kBlock; ++q) {
      const int32_t j = list[k + q < count ? k + q : count - 1];
      jj[q] = j;
      uu[q] = coverage.u(j);
      vv[q] = coverage.v(j);
      ww[q] = copies[j];
    }
    const V U = load<V>(uu), W = load<V>(vv), D = load<V>(ww);
    const V ix = Real(1) / away(U * t.x + W * b.x + n.x),
            iy = Real(1) / away(U * t.y + W * b.y + n.y),
            iz = Real(1) / away(U * t.z + W * b.z + n.z);
    const I in =
        entersBefore(fx * ix, (fx + sx) * ix, fy * iy, (fy + sy) * iy, fz * iz, (fz + sz) * iz, D) &
        (lanes < typename Lanes<Real>::I{} + (count - k));
    for (unsigned bits = laneBits(in); bits != 0u; bits &= bits - 1u) {
      const int q = __builtin_ctz(bits);
      const int32_t j = jj[q];
      list[kept++] = j;
      // Every list below this one takes its samples from it: their slab
      // tests (enteredChildren) reuse the inverse direction.
      inverse[0][j] = ix[q];
      inverse[1][j] = iy[q];
      inverse[2][j] = iz[q];
    }
  }
  return kept;
}

// Below a list the walk is a traversal of the list's rays: each sample's
// direction through the children's boxes (lane q: the box from (dx, dy,
// dz)[q] - o of size (sx, sy, sz)[q], grown by grow[q]), eight at once, with
// the inverse direction keepEntered left, kept where it enters the box no
// farther than the depth written there. Cheaper than projecting the boxes'
// corners for the few samples of a list, and tighter (docs/gather.md). The
// children entered, and their lists.
template <typename Real, typename V, typename I>
unsigned enteredChildren(const V& dx, const V& dy, const V& dz, const V& sx, const V& sy,
                         const V& sz, const V& grow, const I& valid, const int32_t* list, int count,
                         Real* const inverse[3], const Real* depth, int32_t (*childList)[kListMax],
                         int* childCount) {
  const V x0 = dx - grow, x1 = dx + sx + grow, y0 = dy - grow, y1 = dy + sy + grow, z0 = dz - grow,
          z1 = dz + sz + grow;
  std::fill(childCount, childCount + WideNode::kWidth, 0);
  unsigned entered = 0u;
  for (int k = 0; k < count; ++k) {
    const int32_t j = list[k];
    const Real ix = inverse[0][j], iy = inverse[1][j], iz = inverse[2][j];
    unsigned bits = laneBits(
        valid & entersBefore(x0 * ix, x1 * ix, y0 * iy, y1 * iy, z0 * iz, z1 * iz, depth[j]));
    entered |= bits;
    for (; bits != 0u; bits &= bits - 1u) {
      const int q = __builtin_ctz(bits);
      childList[q][childCount[q]++] = j;
    }
  }
  return entered;
}

}  // namespace gspm::sample_lists
