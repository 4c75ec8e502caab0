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

}  // namespace gspm
