// Scattering by gspm's materials: Lambertian diffuse, perfect mirror, smooth
// dielectric (Fresnel-weighted reflection or refraction). Shared by the path
// tracer, the photon tracer and the camera paths of the photon integrator.
#pragma once

#include "engine/math.hpp"
#include "engine/rng.hpp"
#include "engine/surface.hpp"

namespace gspm {

struct BsdfSample {
  Vec3 wi{0.0f};       // unit direction the path continues in
  Color weight{0.0f};  // f * |cos| / pdf
  bool specular = false;
  bool valid = false;
};

// Diffuse BRDF value (albedo / pi, the texture's at the point) for
// diffuse-like materials, 0 otherwise.
inline Color diffuseBrdf(const SurfaceHit& s) {
  return s.material->isDiffuse() ? s.reflectance() * kInvPi : Color(0.0f);
}

BsdfSample sampleBsdf(const SurfaceHit& s, Rng& rng);

// Fresnel reflectance of a smooth dielectric for cos_i > 0 on the incident side.
float fresnelDielectric(float cosI, float etaI, float etaT);

}  // namespace gspm
