// Where a ray that leaves a surface starts: the one rule for how far its
// origin is lifted off the surface (secondary and shadow rays, photon
// bounces, the final gather's origin o = x + offset n, DESIGN.md 2).
//
// The offset is local to the triangle the ray leaves, never a fraction of
// the scene: the larger of
//  - a bound on float's rounding there: a point interpolated from the
//    triangle's corners is off its plane by a few roundings of their largest
//    coordinate, and Embree's test of the same triangle from a lifted origin
//    errs by a few roundings of (corner - origin) (pbrt-v4's error bounds);
//  - a fraction of the triangle's own size, so that the offset, and with it
//    the image, does not change when the scene is moved (the scene frame
//    puts a translated scene at other local coordinates than the original).
// Far or huge geometry elsewhere in the scene does not move near shading.
#pragma once

#include <algorithm>
#include <cmath>

#include "engine/math.hpp"

namespace gspm {

// 2^-20 of the largest coordinate: 8 to 16 float ulps there, above the
// roundings named above.
inline constexpr float kRayOffsetPerMagnitude = 0x1p-20f;
// 2^-16 of the triangle's extent (its largest corner-to-corner coordinate
// difference). What needs more than rounding is a neighbour seen almost
// edge-on from the lifted origin (a floor point touching a wall that leans
// half a degree, CornellGather.ExtremeCasesAgree): o is offset x tan(lean)
// from the wall's plane, which float resolves to ~1e-7 of the wall's reach;
// 2^-18 left 10% of such a point's samples to rounding (projection against
// rays, float against double). The Cornell box's floor: 0.0085 (the old
// scene epsilon was 0.0096).
inline constexpr float kRayOffsetPerExtent = 0x1p-16f;
// Floor for geometry at the origin of the frame (a normal float: flush-to-
// zero would make a denormal offset 0).
inline constexpr float kRayOffsetMin = 0x1p-100f;
// A shadow ray between two lifted end points stops this fraction short of
// its target: the target's own rounding, never a distance of the scene.
inline constexpr float kShadowRayEnd = 1.0f - 0x1p-16f;

// The largest |coordinate| of p (the magnitude its rounding is relative to).
inline float coordinateMagnitude(const Vec3& p) {
  return std::max(std::abs(p.x), std::max(std::abs(p.y), std::abs(p.z)));
}

// The offset of a triangle of extent `extent` whose corners' coordinates are
// at most `magnitude` in absolute value.
inline float rayOffset(float extent, float magnitude) {
  return std::max(std::max(kRayOffsetPerExtent * extent, kRayOffsetPerMagnitude * magnitude),
                  kRayOffsetMin);
}

// p lifted by `offset` along the unit normal n, to the side `dir` points to.
inline Vec3 offsetRayOrigin(const Vec3& p, const Vec3& n, float offset, const Vec3& dir) {
  return p + (glm::dot(dir, n) >= 0.0f ? offset : -offset) * n;
}

// A shadow ray from surface point `from` (normal nFrom, offset offFrom) to
// surface point `to` (nTo, offTo): both ends lifted off their surfaces
// toward each other, t in units of the whole segment, ending just short
// of the lifted target. So neither end's surface occludes it, whatever the
// distance between them.
inline Ray shadowRayBetween(const Vec3& from, const Vec3& nFrom, float offFrom, const Vec3& to,
                            const Vec3& nTo, float offTo) {
  const Vec3 origin = offsetRayOrigin(from, nFrom, offFrom, to - from);
  const Vec3 target = offsetRayOrigin(to, nTo, offTo, origin - to);
  return Ray{origin, target - origin, 0.0f, kShadowRayEnd};
}

}  // namespace gspm
