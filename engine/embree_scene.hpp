// The one place gspm talks to Embree: a BVH over the scene's triangle soup,
// closest-hit and occlusion queries, single rays and common-origin batches.
//
// Coincident faces (a box resting on a floor: its bottom face lies in the
// floor's plane, facing the other way) are decided by one rule for every
// closest-hit query here, and the projection gather applies the same one: at
// equal depth within the relative tolerance kCoincidentFaceTolerance, the face
// whose front side faces the ray's origin wins. So a back-facing hit at t
// gives way to a front-facing one in [t, t (1 + tolerance)].
#pragma once

#include <cstdint>
#include <memory>

#include "engine/math.hpp"
#include "engine/scene.hpp"

namespace gspm {

// Relative depth within which a front-facing face wins over a back-facing
// one: far above the rounding of two triangles' depths in one plane (float's
// 2^-24 times the few units of their corners' reach over the depth), far
// below the depth ratio of distinct surfaces.
inline constexpr float kCoincidentFaceTolerance = 0x1p-12f;

struct RayHit {
  uint32_t triangle = kNoTriangle;  // Scene triangle index, kNoTriangle on a miss
  float t = kInfinity;              // distance along the ray in units of |dir|
  float b1 = 0.0f, b2 = 0.0f;       // barycentrics of vertices 1 and 2 (Embree's u, v)
  bool hit() const { return triangle != kNoTriangle; }
};

// Embree needs flush-to-zero and denormals-are-zero in every thread that
// traces (PITFALLS.md); call once per thread, TBB workers included. Cheap.
void enableFlushToZero();

class EmbreeScene {
 public:
  // buildThreads = 0 lets Embree use every core.
  explicit EmbreeScene(const Scene& scene, int buildThreads = 0);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RayHit intersect(const Ray& ray) const;
  bool occluded(const Ray& ray) const;
  // Closest hits of `count` rays from one origin (the ray gather), in packets
  // of 16. dirs need not be unit length; t is in units of each dir's length.
  void intersectFromOrigin(const Vec3& origin, const Vec3* dirs, int count, float tnear,
                           RayHit* hits) const;

  const Scene& scene() const { return scene_; }

 private:
  // The hit's triangle seen from its back along dir (dir . face normal >= 0).
  bool backFacing(uint32_t triangle, const Vec3& dir) const;
  // A back-facing closest hit replaced by a front-facing one within the
  // coincident-face tolerance behind it, if there is one.
  void preferFrontFace(const Ray& ray, RayHit& hit) const;

  struct Impl;
  const Scene& scene_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gspm
