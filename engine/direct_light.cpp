#include "engine/direct_light.hpp"

#include "engine/bsdf.hpp"
#include "engine/ray_offset.hpp"

namespace gspm {

Color directLight(const EmbreeScene& embree, const LightSampler& lights, const SurfaceHit& s,
                  Rng& rng) {
  const float u0 = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform();
  return directLight(embree, lights, s, u0, u1, u2);
}

Color directLight(const EmbreeScene& embree, const LightSampler& lights, const SurfaceHit& s,
                  float u0, float u1, float u2) {
  if (lights.empty() || !s.material->isDiffuse()) return Color(0.0f);
  const LightSample ls = lights.sample(u0, u1, u2);
  const Vec3 toLight = ls.p - s.p;
  const float dist2 = glm::dot(toLight, toLight);
  if (!(dist2 > 0.0f)) return Color(0.0f);
  const float dist = std::sqrt(dist2);
  const Vec3 wi = toLight / dist;
  // The cosine is the shading normal's, but light from behind the geometric
  // surface is none, whatever the shading normal says (no leaks).
  const float cosSurface = glm::dot(s.shadingNormal(), wi);
  const float cosLight = -glm::dot(ls.n, wi);  // front face only
  if (glm::dot(s.n, wi) <= 0.0f || cosSurface <= 0.0f || cosLight <= 0.0f) return Color(0.0f);
  // Both ends lifted off their own surfaces by their own offsets, so a
  // light far away or a scene of any size neither blocks nor reaches it.
  const Ray shadow =
      shadowRayBetween(s.p, s.n, s.offset, ls.p, ls.n, embree.scene().surfaceOffset(ls.triangle));
  if (embree.occluded(shadow)) return Color(0.0f);
  const float geometry = cosSurface * cosLight / dist2;
  return diffuseBrdf(s) * ls.radiance * (geometry / ls.pdfArea);
}

}  // namespace gspm
