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

BsdfSample sampleBsdf(const SurfaceHit& s, Rng& rng) {
  const Material& m = *s.material;
  BsdfSample out;
  switch (m.type) {
    case MaterialType::Diffuse:
    case MaterialType::Emissive: {
      const Vec3 local = cosineHemisphere(rng.uniform(), rng.uniform());
      out.wi = glm::normalize(Frame::fromNormal(s.n).toWorld(local));
      out.weight = m.albedo;  // (albedo/pi) cos / (cos/pi)
      out.valid = local.z > 0.0f;
      return out;
    }
    case MaterialType::Mirror: {
      out.wi = glm::normalize(2.0f * glm::dot(s.wo, s.n) * s.n - s.wo);
      out.weight = m.albedo;
      out.specular = true;
      out.valid = true;
      return out;
    }
    case MaterialType::Dielectric: {
      // Stored normals point outside: the front face is the outside.
      const float etaI = s.frontFace ? 1.0f : m.ior;
      const float etaT = s.frontFace ? m.ior : 1.0f;
      const float cosI = glm::dot(s.wo, s.n);
      const float F = fresnelDielectric(cosI, etaI, etaT);
      out.specular = true;
      out.valid = true;
      if (rng.uniform() < F) {
        out.wi = glm::normalize(2.0f * cosI * s.n - s.wo);
        out.weight = m.albedo;
      } else {
        const float eta = etaI / etaT;
        const float cosT = std::sqrt(std::max(0.0f, 1.0f - eta * eta * (1.0f - cosI * cosI)));
        out.wi = glm::normalize(-eta * s.wo + (eta * cosI - cosT) * s.n);
        // Radiance is scaled by eta^2 across the boundary; photons (power) are not.
        out.weight = m.albedo;
      }
      return out;
    }
  }
  return out;
}

}  // namespace gspm
