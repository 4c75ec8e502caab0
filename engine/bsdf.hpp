// Scattering through the material's BSDF (engine/material.hpp, one kind per
// file in engine/materials/), shared by the path tracer, the photon tracer
// and the camera paths of the photon integrator, and the helpers the
// specular kinds share.
#pragma once

#include <cmath>

#include "engine/material.hpp"
#include "engine/math.hpp"
#include "engine/rng.hpp"
#include "engine/surface.hpp"

namespace gspm {

// The BSDF's value for light sampling (albedo / pi, the texture's at the
// point, for diffuse kinds; 0 for delta lobes).
inline Color diffuseBrdf(const SurfaceHit& s) {
  return s.material->bsdf().f(s);
}

// A direction for the path leaving s, from the material's BSDF.
inline BsdfSample sampleBsdf(const SurfaceHit& s, Rng& rng,
                             TransportMode mode = TransportMode::Radiance) {
  return s.material->bsdf().sample(s, rng, mode);
}

// Cosine-distributed direction about n without trigonometry: a uniform
// point of the unit disc by rejection (on average 2.5 uniforms), lifted to
// the hemisphere (Malley). Cheaper than sincos on the photon hot path:
// the photons' diffuse bounces and their emission.
inline Vec3 cosineDirection(const Vec3& n, Rng& rng) {
  float x, y, r2;
  do {
    x = 2.0f * rng.uniform() - 1.0f;
    y = 2.0f * rng.uniform() - 1.0f;
    r2 = x * x + y * y;
  } while (r2 >= 1.0f);
  return Frame::fromNormal(n).toWorld(Vec3(x, y, std::sqrt(1.0f - r2)));
}

// The Lambertian BSDF's photon sample (TransportMode::Importance: about the
// face normal n, weight the albedo), inline: it is the photon tracer's hot
// path, which calls it directly for the Lambertian kinds ("diffuse",
// "emissive": diffuseMaterial().bsdf) and Bsdf::sample for every other
// (a guarded devirtualisation: through the virtual call photon tracing took
// 4% more instructions).
inline BsdfSample lambertianPhotonSample(const Vec3& n, const Color& albedo, Rng& rng) {
  BsdfSample out;
  out.weight = albedo;  // (albedo/pi) cos / (cos/pi)
  out.wi = cosineDirection(n, rng);
  out.valid = true;
  return out;
}

// Fresnel reflectance of a smooth dielectric for cos_i > 0 on the incident side.
float fresnelDielectric(float cosI, float etaI, float etaT);

// Mirror direction of wo about unit normal m.
inline Vec3 reflect(const Vec3& wo, const Vec3& m) {
  return glm::normalize(2.0f * glm::dot(wo, m) * m - wo);
}

}  // namespace gspm
