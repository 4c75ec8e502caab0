// Where a ray that leaves a surface starts: the one rule for how far its
// origin is lifted off the surface (secondary and shadow rays, photon
// bounces, the final gather's origin o = x + offset n, DESIGN.md 2).
//
// The offset is a bound on float's rounding where the ray starts, not a
// fraction of the scene: a hit point interpolated from a triangle's corners
// is off the triangle's plane by a few roundings of the corners' largest
// coordinate, and Embree's test of the same triangle from a lifted origin
// errs by a few roundings of (corner - origin). So it is relative to the
// magnitude of the triangle's corners (which bounds both the point's
// magnitude and the triangle's size), as pbrt-v4's error bounds are, and far
// or huge geometry elsewhere in the scene does not move near shading.
#pragma once

#include <algorithm>
#include <cmath>

#include "engine/math.hpp"

namespace gspm {

// 2^-18 of the magnitude: 32 to 64 float ulps of the largest coordinate,
// an order of magnitude above the roundings named above.
inline constexpr float kRayOffsetRelative = 0x1p-18f;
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

// The offset for geometry whose coordinates are at most `magnitude`.
inline float rayOffset(float magnitude) {
  return std::max(kRayOffsetRelative * magnitude, kRayOffsetMin);
}

// The offset at a point given by itself, not interpolated on a triangle
// (measurement code that places its own gather points).
inline float rayOffsetAt(const Vec3& p) {
  return rayOffset(coordinateMagnitude(p));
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
