// The one place gspm talks to Embree: a BVH over the scene's triangle soup,
// closest-hit and occlusion queries, single rays and common-origin batches.
#pragma once

#include <cstdint>
#include <memory>

#include "engine/math.hpp"
#include "engine/scene.hpp"

namespace gspm {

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
  struct Impl;
  const Scene& scene_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gspm
