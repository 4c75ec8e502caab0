#include "gather/hit_radiance.hpp"

#include "engine/direct_light.hpp"
#include "engine/surface.hpp"

namespace gspm {

Color HitRadiance::irradiance(const GatherFrame& frame, const SampleSet& samples,
                              GatherContext& ctx, Rng& rng) const {
  return sumWeightedRadiance(frame, samples, ctx.hits, [&](const GatherSampleHit& h) {
    return radiance(h.triangle, h.point, -glm::normalize(h.direction), rng);
  });
}

EmissionOnlyRadiance::EmissionOnlyRadiance(const Scene& scene)
    : emitted_(scene.triangleCount(), Color(0.0f)), normal_(scene.faceNormal) {
  for (uint32_t i = 0; i < scene.triangleCount(); ++i)
    if (scene.materialOf(i).isEmissive()) emitted_[i] = scene.materialOf(i).radiance;
}

Color EmissionOnlyRadiance::radiance(uint32_t triangle, const Vec3&, const Vec3& towardOrigin,
                                     Rng&) const {
  return glm::dot(normal_[triangle], towardOrigin) > 0.0f ? emitted_[triangle] : Color(0.0f);
}

Color EmissionOnlyRadiance::irradiance(const GatherFrame& frame, const SampleSet& samples,
                                       GatherContext& ctx, Rng&) const {
  return sumWeightedRadiance(frame, samples, ctx.hits, [&](const GatherSampleHit& h) {
    return glm::dot(normal_[h.triangle], h.direction) < 0.0f ? emitted_[h.triangle] : Color(0.0f);
  });
}

Color DirectLightRadiance::radiance(uint32_t triangle, const Vec3& point, const Vec3& towardOrigin,
                                    Rng& rng) const {
  const Scene& scene = embree_.scene();
  SurfaceHit s;
  s.p = point;
  s.wo = towardOrigin;
  s.triangle = triangle;
  s.offset = scene.surfaceOffset(triangle);
  s.material = &scene.materialOf(triangle);
  const Vec3 ng = scene.faceNormal[triangle];
  s.frontFace = glm::dot(ng, towardOrigin) >= 0.0f;
  s.n = s.frontFace ? ng : -ng;
  return directLight(embree_, lights_, s, rng);
}

}  // namespace gspm
