// What the final gather collects at its hits: E = sum_i w_i L(y_i) with
// y_i = o + h_i (u_i t + v_i b + n). The radiance L is an interface so that
// gather/ knows nothing of photons:
//   EmissionOnlyRadiance   emitted radiance only (tests, analytic checks)
//   DirectLightRadiance    light reflected once at y_i (single-bounce mode)
//   (photon/)              the photon map's outgoing radiance (the default)
#pragma once

#include <vector>

#include "engine/embree_scene.hpp"
#include "engine/light_sampler.hpp"
#include "engine/rng.hpp"
#include "engine/scene.hpp"
#include "gather/gather.hpp"

namespace gspm {

// One sample's hit as the weighted sum hands it to a lookup.
struct GatherSampleHit {
  uint32_t sample;    // index in the sample set
  uint32_t triangle;  // never kNoTriangle here
  Vec3 point;         // y_i
  Vec3 direction;     // u t + v b + n: from o toward y_i, not normalised
  float height;       // h_i
};

// E = sum over hit samples of w_i * radiance(hit). `radiance` is inlined:
// Color(const GatherSampleHit&). Misses contribute nothing.
template <typename RadianceFn>
Color sumWeightedRadiance(const GatherFrame& frame, const SampleSet& samples,
                          const GatherHits& hits, RadianceFn&& radiance) {
  const Vec2* uv = samples.positions().data();
  const float* weight = samples.weights().data();
  const size_t n = samples.size();
  Color sum(0.0f);
  for (size_t i = 0; i < n; ++i) {
    const uint32_t tri = hits.triangle[i];
    if (tri == kNoTriangle) continue;
    GatherSampleHit hit;
    hit.sample = uint32_t(i);
    hit.triangle = tri;
    hit.direction = frame.direction(uv[i]);
    hit.height = hits.height[i];
    hit.point = frame.origin + hit.height * hit.direction;
    sum += weight[i] * radiance(static_cast<const GatherSampleHit&>(hit));
  }
  return sum;
}

class HitRadiance {
 public:
  virtual ~HitRadiance() = default;
  // Radiance leaving `triangle` at `point` toward the gather origin
  // (`towardOrigin` unit). Draws from rng if it needs random numbers.
  virtual Color radiance(uint32_t triangle, const Vec3& point, const Vec3& towardOrigin,
                         Rng& rng) const = 0;
  // E = sum_i w_i L(y_i) over the hits of ctx's last gather (ctx.hits). ctx
  // is the calling thread's: an implementation may keep per-thread scratch
  // in ctx.radianceScratch<T>(). The default calls radiance() per hit;
  // implementations override it with sumWeightedRadiance and an inlined
  // lookup so that a lookup costs no virtual call.
  virtual Color irradiance(const GatherFrame& frame, const SampleSet& samples, GatherContext& ctx,
                           Rng& rng) const;
};

// Emitted radiance at the hit (front faces of emitters only).
class EmissionOnlyRadiance final : public HitRadiance {
 public:
  explicit EmissionOnlyRadiance(const Scene& scene);
  Color radiance(uint32_t triangle, const Vec3& point, const Vec3& towardOrigin,
                 Rng& rng) const override;
  Color irradiance(const GatherFrame& frame, const SampleSet& samples, GatherContext& ctx,
                   Rng& rng) const override;

 private:
  std::vector<Color> emitted_;  // per triangle; 0 for non-emitters
  std::vector<Vec3> normal_;    // per triangle, the emitting (front) side
};

// Direct light reflected at the hit toward the origin: one light sample and
// shadow ray per hit sample (engine/direct_light.hpp). Emission at the hit is
// left out: the light seen directly from x is x's own direct term.
class DirectLightRadiance final : public HitRadiance {
 public:
  // Both must outlive this. Shadow rays leave each hit by its triangle's
  // Scene::surfaceOffset.
  DirectLightRadiance(const EmbreeScene& embree, const LightSampler& lights)
      : embree_(embree), lights_(lights) {}
  Color radiance(uint32_t triangle, const Vec3& point, const Vec3& towardOrigin,
                 Rng& rng) const override;

 private:
  const EmbreeScene& embree_;
  const LightSampler& lights_;
};

}  // namespace gspm
