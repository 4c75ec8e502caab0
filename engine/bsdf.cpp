#include "engine/bsdf.hpp"

#include <algorithm>
#include <cmath>

namespace gspm {

float fresnelDielectric(float cosI, float etaI, float etaT) {
  cosI = std::clamp(cosI, 0.0f, 1.0f);
  const float sinT = etaI / etaT * std::sqrt(std::max(0.0f, 1.0f - cosI * cosI));
  if (sinT >= 1.0f) return 1.0f;  // total internal reflection
  const float cosT = std::sqrt(std::max(0.0f, 1.0f - sinT * sinT));
  const float rs = (etaI * cosI - etaT * cosT) / (etaI * cosI + etaT * cosT);
  const float rp = (etaT * cosI - etaI * cosT) / (etaT * cosI + etaI * cosT);
  return 0.5f * (rs * rs + rp * rp);
}

namespace {

// Mirror direction of wo about unit normal m.
Vec3 reflect(const Vec3& wo, const Vec3& m) {
  return glm::normalize(2.0f * glm::dot(wo, m) * m - wo);
}

// Reflection or refraction at a smooth dielectric about unit normal m on the
// side of wo, chosen with probability F by u.
Vec3 scatterDielectric(const SurfaceHit& s, const Vec3& m, float u, bool& reflected) {
  // Stored normals point outside: the front face is the outside.
  const float etaI = s.frontFace ? 1.0f : s.material->ior;
  const float etaT = s.frontFace ? s.material->ior : 1.0f;
  const float cosI = glm::dot(s.wo, m);
  reflected = u < fresnelDielectric(cosI, etaI, etaT);
  if (reflected) return reflect(s.wo, m);
  const float eta = etaI / etaT;
  const float cosT = std::sqrt(std::max(0.0f, 1.0f - eta * eta * (1.0f - cosI * cosI)));
  return glm::normalize(-eta * s.wo + (eta * cosI - cosT) * m);
}

}  // namespace

// With shading normals the directions come from ns, but n decides the side:
// a diffuse direction below the geometric surface is no sample (it would
// leave through the surface), and a mirror or refracted direction on the
// wrong side of it is taken about n instead.
BsdfSample sampleBsdf(const SurfaceHit& s, Rng& rng) {
  const Material& m = *s.material;
  const Vec3 ns = s.shadingNormal();
  BsdfSample out;
  switch (m.type) {
    case MaterialType::Diffuse:
    case MaterialType::Emissive: {
      const Vec3 local = cosineHemisphere(rng.uniform(), rng.uniform());
      out.wi = glm::normalize(Frame::fromNormal(ns).toWorld(local));
      out.weight = s.reflectance();  // (albedo/pi) cos / (cos/pi)
      out.valid = local.z > 0.0f && (ns == s.n || glm::dot(out.wi, s.n) > 0.0f);
      return out;
    }
    case MaterialType::Mirror: {
      out.wi = reflect(s.wo, ns);
      if (glm::dot(out.wi, s.n) <= 0.0f) out.wi = reflect(s.wo, s.n);
      out.weight = m.albedo;
      out.specular = true;
      out.valid = true;
      return out;
    }
    case MaterialType::Dielectric: {
      // Radiance is scaled by eta^2 across the boundary; photons (power) are not.
      const float u = rng.uniform();
      bool reflected = false;
      out.wi = scatterDielectric(s, ns, u, reflected);
      if ((glm::dot(out.wi, s.n) > 0.0f) != reflected)
        out.wi = scatterDielectric(s, s.n, u, reflected);
      out.weight = m.albedo;
      out.specular = true;
      out.valid = true;
      return out;
    }
  }
  return out;
}

}  // namespace gspm
