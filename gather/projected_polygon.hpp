// A polygon projected to the gradient plane as the rasterisers see it: the
// edge slack, its bounding rectangle and its edges as functions of the
// coordinate across a family's lines (gather/line_tables.*,
// gather/bin_grid.*, gather/sample_coverage.hpp). SIMD (simd_lanes.hpp):
// for the gather's own sources, not for public headers.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "gather/sample_window_clip.hpp"
#include "gather/simd_lanes.hpp"

namespace gspm::projected {

using simd::kBlock;
using simd::laneBits;
using simd::Lanes;
using simd::load;
using simd::store;

// Samples within rounding of a polygon's edge count as inside (Embree's
// edge tests are inclusive too): without it a sample exactly on a silhouette
// edge, such as the apex under the ceiling's edge at a floor point touching a
// wall, is seen or not by chance. Relative to the coordinate, absolute near 0.
// No wider than that: near the horizon a face seen edge-on projects to a
// sliver not much wider than the slack, and 16 eps took samples that pass
// beside a box's silhouette (0.2 of a dark point's irradiance on the
// occlusion box, against rays); 2 eps agrees with rays better on every scale
// scene (docs/gather.md).
template <typename Real>
constexpr Real kEdgeSlack = Real(2) * std::numeric_limits<Real>::epsilon();

// The edge slack at x, relative to |x| and absolute near 0; x is a Real or
// kBlock lanes of one.
template <typename Real, typename T>
T slack(const T& x) {
  return kEdgeSlack<Real> * (Real(1) + (x < Real(0) ? -x : x));
}

template <typename Real>
Real clampTo(Real x, Real bound) {  // also maps NaN to -bound
  return x > -bound ? (x < bound ? x : bound) : -bound;
}

// The bounding rectangle of a projected polygon: min and max of a, then of b.
template <typename Real>
[[gnu::always_inline]] inline std::array<Real, 4> extent(const Real* a, const Real* b, int nv) {
  std::array<Real, 4> e = {a[0], a[0], b[0], b[0]};
  for (int k = 1; k < nv; ++k) {
    e[0] = std::min(e[0], a[k]);
    e[1] = std::max(e[1], a[k]);
    e[2] = std::min(e[2], b[k]);
    e[3] = std::max(e[3], b[k]);
  }
  return e;
}

// A rectangle widened by twice the edge slack: it holds every sample a
// polygon with that rectangle may take.
template <typename Real>
inline std::array<Real, 4> widened(const std::array<Real, 4>& e) {
  const Real pad = Real(2) * kEdgeSlack<Real>;
  return {e[0] - pad * (Real(1) + std::abs(e[0])), e[1] + pad * (Real(1) + std::abs(e[1])),
          e[2] - pad * (Real(1) + std::abs(e[2])), e[3] + pad * (Real(1) + std::abs(e[3]))};
}

// The projected polygon's edges as b = alpha + beta a over their a-span (a
// hair wider), clamped to their b-extent; an edge along a line (da = 0) gives
// its whole extent. interval() gives the polygon's [lo, hi] in b at kBlock
// values of a at once (empty, lo > hi, where no edge spans a).
template <typename Real>
struct Edges {
  using V = typename Lanes<Real>::V;
  using I = typename Lanes<Real>::I;
  Real alphaLo[kMaxClippedPolygonVertices], alphaHi[kMaxClippedPolygonVertices],
      beta[kMaxClippedPolygonVertices];
  Real min[kMaxClippedPolygonVertices], max[kMaxClippedPolygonVertices];
  Real from[kMaxClippedPolygonVertices], to[kMaxClippedPolygonVertices];
  int count = 0;
  bool anyAlong = false;  // an edge along a line (da = 0)

  Edges() = default;
  Edges(const Real* a, const Real* b, int nv) { build(a, b, nv, this, nullptr); }

  // The edges in (a, b) into ab and those in (b, a) into ba (either may be
  // null), all at once, one per lane: a and b hold kMaxClippedPolygonVertices
  // = kBlock entries (the ones past nv initialised, unused).
  [[gnu::always_inline]] static void build(const Real* a, const Real* b, int nv, Edges* ab,
                                           Edges* ba) {
    static_assert(kMaxClippedPolygonVertices == kBlock);
    const I lane = __builtin_convertvector(Lanes<Real>::lanes(), I);
    const I next = lane + 1 == nv ? lane - lane : lane + 1;
    const V a0 = load<V>(a), b0 = load<V>(b);
    const V a1 = __builtin_shuffle(a0, next), b1 = __builtin_shuffle(b0, next);
    const I used = lane < nv;
    if (ab) ab->set(a0, b0, a1, b1, used, nv);
    if (ba) ba->set(b0, a0, b1, a1, used, nv);
    // interval() broadcasts each edge's values from memory (one instruction
    // each); without this the compiler keeps them in registers and extracts
    // every lane with two shuffles.
    asm volatile("" ::: "memory");
  }

  // Edge k from (a0[k], b0[k]) to (a1[k], b1[k]).
  [[gnu::always_inline]] void set(const V& a0, const V& b0, const V& a1, const V& b1, const I& used,
                                  int nv) {
    count = nv;
    const V ea = a0 < a1 ? a0 : a1, eb = a0 < a1 ? a1 : a0;
    const V fa = b0 < b1 ? b0 : b1, fb = b0 < b1 ? b1 : b0;
    store(from, ea - slack<Real>(ea));
    store(to, eb + slack<Real>(eb));
    store(min, fa);
    store(max, fb);
    const V da = a1 - a0;
    const I along = da == Real(0);
    const V slope = along ? a0 * Real(0) : (b1 - b0) / (along ? a0 * Real(0) + Real(1) : da);
    const V alpha = b0 - slope * a0;
    store(beta, slope);
    store(alphaLo, along ? fa : alpha);
    store(alphaHi, along ? fb : alpha);
    anyAlong = laneBits(along & used) != 0u;
  }

  // [lo - slack, hi + slack] at a = p; ok: not empty.
  void interval(const V& p, V& l, V& h, I& ok) const {
    V lo = p * Real(0) + std::numeric_limits<Real>::max();
    V hi = p * Real(0) - std::numeric_limits<Real>::max();
    if (anyAlong) {
      for (int k = 0; k < count; ++k) {
        const V cmin = p * Real(0) + min[k], cmax = p * Real(0) + max[k];
        V vl = alphaLo[k] + beta[k] * p, vh = alphaHi[k] + beta[k] * p;
        vl = vl < cmin ? cmin : vl;
        vl = vl > cmax ? cmax : vl;
        vh = vh < cmin ? cmin : vh;
        vh = vh > cmax ? cmax : vh;
        const I in = (p >= from[k]) & (p <= to[k]);
        lo = in & (vl < lo) ? vl : lo;
        hi = in & (vh > hi) ? vh : hi;
      }
    } else {  // the same with alphaLo = alphaHi: one value per edge
      for (int k = 0; k < count; ++k) {
        const V cmin = p * Real(0) + min[k], cmax = p * Real(0) + max[k];
        V x = alphaLo[k] + beta[k] * p;
        x = x < cmin ? cmin : x;
        x = x > cmax ? cmax : x;
        const I in = (p >= from[k]) & (p <= to[k]);
        lo = in & (x < lo) ? x : lo;
        hi = in & (x > hi) ? x : hi;
      }
    }
    ok = lo <= hi;
    l = lo - slack<Real>(lo);
    h = hi + slack<Real>(hi);
  }
};

}  // namespace gspm::projected
