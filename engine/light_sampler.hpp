// Emissive triangles chosen by power (area x pi x radiance), for next-event
// estimation and for photon emission.
#pragma once

#include <vector>

#include "engine/math.hpp"
#include "engine/scene.hpp"
#include "engine/triangle_sampler.hpp"

namespace gspm {

struct LightSample {
  Vec3 p{0.0f};
  Vec3 n{0.0f};  // the emitting (front) face normal
  Color radiance{0.0f};
  float pdfArea = 0.0f;  // pdf of choosing this point, per unit area
  float pmf = 0.0f;      // probability of choosing this triangle
  uint32_t triangle = kNoTriangle;
};

class LightSampler {
 public:
  explicit LightSampler(const Scene& scene);

  bool empty() const { return pick_.empty(); }
  // u0 picks the triangle, (u1, u2) a uniform point on it.
  LightSample sample(float u0, float u1, float u2) const;
  // Area pdf of sampling a point on emissive triangle `tri` (0 for non-emitters).
  float pdfArea(uint32_t tri) const;
  Color totalPower() const { return totalPower_; }
  const std::vector<uint32_t>& emitters() const { return pick_.triangles(); }

 private:
  const Scene& scene_;
  TriangleSampler<float> pick_;  // the emitters, by luminance of power
  std::vector<float> pmfByTri_;  // per scene triangle
  Color totalPower_{0.0f};
};

}  // namespace gspm
