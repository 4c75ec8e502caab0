// Direct light at a diffuse surface point by light sampling with one shadow
// ray (next-event estimation). Used by the path tracer, the photon integrator
// and the single-bounce gather.
#pragma once

#include "engine/embree_scene.hpp"
#include "engine/light_sampler.hpp"
#include "engine/rng.hpp"
#include "engine/surface.hpp"

namespace gspm {

// Outgoing radiance toward s.wo due to light arriving straight from emitters
// (diffuse part only). One light sample; unbiased.
// The shadow ray leaves s lifted by s.offset and ends lifted off the light by
// the light triangle's offset (engine/ray_offset.hpp).
Color directLight(const EmbreeScene& embree, const LightSampler& lights, const SurfaceHit& s,
                  Rng& rng);

// The same with caller-provided uniforms (u0 picks the light, u1, u2 the point).
Color directLight(const EmbreeScene& embree, const LightSampler& lights, const SurfaceHit& s,
                  float u0, float u1, float u2);

// Multiple importance sampling of the direct light (Veach 1995): one light
// sample and one cosine-weighted BSDF sample, each weighted by the power
// heuristic (beta = 2) against the other's pdf in solid angle. Light picked by
// power (LightSampler). The two halves are separate because the path tracer
// gets the BSDF half from its continuation ray.
inline float powerHeuristic(float pdfA, float pdfB) {
  const float a = pdfA * pdfA, b = pdfB * pdfB;
  return a + b > 0.0f ? a / (a + b) : 0.0f;
}
// Solid-angle pdf with which light sampling reaches emitter point on `tri`
// at squared distance dist2 seen under cosLight (front face only; 0 elsewhere).
float lightPdfSolidAngle(const LightSampler& lights, uint32_t tri, float dist2, float cosLight);
// Solid-angle pdf of the cosine-weighted diffuse sample toward wi.
float diffusePdf(const SurfaceHit& s, const Vec3& wi);
// The light-sampling half, MIS-weighted (u0 picks the light, u1, u2 the point).
Color directLightMisLight(const EmbreeScene& embree, const LightSampler& lights,
                          const SurfaceHit& s, float u0, float u1, float u2);
// The BSDF-sampling half: a cosine direction from (u1, u2) about the shading
// normal, its first hit's emission if it is an emitter's front, MIS-weighted.
Color directLightMisBsdf(const EmbreeScene& embree, const LightSampler& lights, const SurfaceHit& s,
                         float u1, float u2);
// Emission reached by a diffuse vertex's BSDF sample (pdfBsdf, in solid
// angle): its MIS weight against light sampling, given the emitter hit.
float misWeightOfEmissionHit(const LightSampler& lights, float pdfBsdf, uint32_t tri, float dist2,
                             float cosLight);

}  // namespace gspm
