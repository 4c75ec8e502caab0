#include "engine/direct_light.hpp"

#include <algorithm>

#include "engine/bsdf.hpp"
#include "engine/ray_offset.hpp"

namespace gspm {

Color directLight(const EmbreeScene& embree, const LightSampler& lights, const SurfaceHit& s,
                  Rng& rng) {
  const float u0 = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform();
  return directLight(embree, lights, s, u0, u1, u2);
}

namespace {

// Light sampling's estimate, times the MIS weight when `mis`.
Color sampleLight(const EmbreeScene& embree, const LightSampler& lights, const SurfaceHit& s,
                  float u0, float u1, float u2, bool mis) {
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
  float weight = 1.0f;
  if (mis) weight = powerHeuristic(ls.pdfArea * dist2 / cosLight, diffusePdf(s, wi));
  return diffuseBrdf(s) * ls.radiance * (weight * geometry / ls.pdfArea);
}

}  // namespace

Color directLight(const EmbreeScene& embree, const LightSampler& lights, const SurfaceHit& s,
                  float u0, float u1, float u2) {
  return sampleLight(embree, lights, s, u0, u1, u2, false);
}

float lightPdfSolidAngle(const LightSampler& lights, uint32_t tri, float dist2, float cosLight) {
  if (cosLight <= 0.0f) return 0.0f;
  return lights.pdfArea(tri) * dist2 / cosLight;
}

float diffusePdf(const SurfaceHit& s, const Vec3& wi) {
  return std::max(0.0f, glm::dot(s.shadingNormal(), wi)) * kInvPi;
}

Color directLightMisLight(const EmbreeScene& embree, const LightSampler& lights,
                          const SurfaceHit& s, float u0, float u1, float u2) {
  return sampleLight(embree, lights, s, u0, u1, u2, true);
}

float misWeightOfEmissionHit(const LightSampler& lights, float pdfBsdf, uint32_t tri, float dist2,
                             float cosLight) {
  return powerHeuristic(pdfBsdf, lightPdfSolidAngle(lights, tri, dist2, cosLight));
}

Color directLightMisBsdf(const EmbreeScene& embree, const LightSampler& lights, const SurfaceHit& s,
                         float u1, float u2) {
  if (lights.empty() || !s.material->isDiffuse()) return Color(0.0f);
  const Vec3 ns = s.shadingNormal();
  const Vec3 local = cosineHemisphere(u1, u2);
  const Vec3 wi = glm::normalize(Frame::fromNormal(ns).toWorld(local));
  if (local.z <= 0.0f || glm::dot(wi, s.n) <= 0.0f) return Color(0.0f);
  // Lifted by the triangle's own offset (engine/ray_offset.hpp), as the path
  // tracer's continuation rays.
  const RayHit hit = embree.intersect(Ray{offsetOrigin(s, wi), wi, 0.0f, kInfinity});
  if (!hit.hit()) return Color(0.0f);
  const Scene& scene = embree.scene();
  const Material& m = scene.materialOf(hit.triangle);
  if (!m.isEmissive()) return Color(0.0f);
  const float cosLight = -glm::dot(scene.faceNormal[hit.triangle], wi);
  if (cosLight <= 0.0f) return Color(0.0f);  // emitters' back faces are dark
  const float dist2 = hit.t * hit.t;         // wi is unit
  const float pdfBsdf = diffusePdf(s, wi);
  // f cos / pdf = albedo for the cosine sample.
  return s.reflectance() * m.radiance *
         misWeightOfEmissionHit(lights, pdfBsdf, hit.triangle, dist2, cosLight);
}

}  // namespace gspm
