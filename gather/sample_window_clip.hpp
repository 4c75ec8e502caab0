// Clipping a triangle, in the gather's local 3D coordinates (origin o, z along
// the normal), to the frustum of the sample window (DESIGN.md 2.1):
//     x <= W' z,  -x <= W' z,  y <= W' z,  -y <= W' z,
// four planes through the origin, so the clip is exact in direction and
// implies z >= 0. Every new vertex is interpolated from the endpoint nearer
// the plane and then snapped onto it, so that in float the window's outer
// ring of samples (on x = +-W z) is not lost to cancellation.
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace gspm {

// Most vertices a triangle can have after four clipping planes.
inline constexpr int kMaxClippedVertices = 7;
// Most vertices a convex quad can have after them (the gather merges
// coplanar triangle pairs into quads).
inline constexpr int kMaxClippedPolygonVertices = 8;

// W' = W (1 + 1e-5): a hair wider than the window, so samples on its border
// stay inside the clipped polygon.
template <typename Real>
Real widenedWindow(Real window) {
  return window * (Real(1) + Real(1e-5));
}

namespace detail {

// One clipping plane, fixed at compile time: sign * p[axis] <= wide * z with
// axis = Plane / 2 (0: x, 1: y) and sign = -1 for odd Plane. Writes the
// clipped polygon of src[0..n) to dst and returns its vertex count.
template <int Plane, typename Real>
inline int clipOnePlane(const glm::vec<3, Real>* src, const unsigned* srcOn, int n, Real wide,
                        glm::vec<3, Real>* dst, unsigned* dstOn) {
  using V3 = glm::vec<3, Real>;
  constexpr int axis = Plane >> 1;
  constexpr bool negative = (Plane & 1) != 0;
  auto f = [wide](const V3& p) {  // >= 0 inside
    if constexpr (axis == 0)
      return negative ? wide * p.z + p.x : wide * p.z - p.x;
    else
      return negative ? wide * p.z + p.y : wide * p.z - p.y;
  };
  int m = 0;
  Real fp = f(src[0]);
  const Real f0 = fp;
  for (int i = 0; i < n; ++i) {
    const bool wrap = i + 1 == n;
    const int j = wrap ? 0 : i + 1;
    const V3& p = src[i];
    const V3& q = src[j];
    const Real fq = wrap ? f0 : f(q);
    const bool pin = fp >= Real(0), qin = fq >= Real(0);
    if (pin) {
      dstOn[m] = srcOn[i];
      dst[m++] = p;
    }
    if (pin != qin) {
      V3 x = std::abs(fp) <= std::abs(fq) ? p + (fp / (fp - fq)) * (q - p)
                                          : q + (fq / (fq - fp)) * (p - q);
      const unsigned on = (srcOn[i] & srcOn[j]) | (1u << Plane);
      // Onto the plane exactly, and onto the earlier ones it shares.
      const Real wz = wide * x.z;
      if (on & 1u) x.x = wz;
      if (on & 2u) x.x = -wz;
      if (on & 4u) x.y = wz;
      if (on & 8u) x.y = -wz;
      dstOn[m] = on;
      dst[m++] = x;
    }
    fp = fq;
  }
  return m;
}

}  // namespace detail

// Clips the triangle or convex quad (count <= 4) in[0..count) against the four planes of window
// `wide` (= W'); writes at most count + 4 vertices to out and returns how
// many (0 when nothing is left). in and out must not overlap. `planes` may
// name the planes some vertex is outside of (bit k: plane k in the order
// x <= W'z, -x <= W'z, y <= W'z, -y <= W'z); the others are skipped.
// Each plane is its own specialised pass (fixed axis and sign).
template <typename Real>
int clipToSampleWindow(const glm::vec<3, Real>* in, int count, Real wide, glm::vec<3, Real>* out,
                       unsigned planes = 15u) {
  using V3 = glm::vec<3, Real>;
  // Each vertex carries the set of planes it lies on: a vertex cut from an
  // edge whose ends both lie on an earlier plane lies on it too, and is
  // snapped onto it again (otherwise a window corner, cut from far-away
  // vertices, drifts off the corner by their rounding and loses the
  // outermost ring there).
  V3 bufA[kMaxClippedPolygonVertices + 1], bufB[kMaxClippedPolygonVertices + 1];
  unsigned onA[kMaxClippedPolygonVertices + 1], onB[kMaxClippedPolygonVertices + 1];
  unsigned onOut[kMaxClippedPolygonVertices + 1];
  unsigned onIn[kMaxClippedPolygonVertices + 1] = {};
  const V3* src = in;
  const unsigned* srcOn = onIn;
  int n = count;
  planes &= 15u;
  if (planes == 0u) {
    for (int i = 0; i < n; ++i) out[i] = in[i];
    return n;
  }
  const unsigned lastBit = 1u << (31 - __builtin_clz(planes));
  bool toA = true;
  auto pass = [&](auto clip, unsigned bit) {
    V3* dst = bit == lastBit ? out : (toA ? bufA : bufB);
    unsigned* dstOn = bit == lastBit ? onOut : (toA ? onA : onB);
    toA = !toA;
    n = clip(src, srcOn, n, wide, dst, dstOn);
    src = dst;
    srcOn = dstOn;
    return n >= 3;
  };
  if ((planes & 1u) && !pass(detail::clipOnePlane<0, Real>, 1u)) return 0;
  if ((planes & 2u) && !pass(detail::clipOnePlane<1, Real>, 2u)) return 0;
  if ((planes & 4u) && !pass(detail::clipOnePlane<2, Real>, 4u)) return 0;
  if ((planes & 8u) && !pass(detail::clipOnePlane<3, Real>, 8u)) return 0;
  // Interpolation on a later plane can move a vertex off an earlier one by
  // rounding; pull every vertex back inside (|x|, |y| <= W' z exactly).
  for (int k = 0; k < n; ++k) {
    if (!(out[k].z >= Real(0))) out[k].z = Real(0);
    const Real wz = wide * out[k].z;
    out[k].x = std::max(-wz, std::min(out[k].x, wz));
    out[k].y = std::max(-wz, std::min(out[k].y, wz));
  }
  return n;
}

}  // namespace gspm
