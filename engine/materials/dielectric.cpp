// "dielectric": smooth glass, Fresnel-weighted reflection or refraction,
// tinted by its albedo (default 1), index of refraction "ior" in [1, 4].
#include <algorithm>
#include <cmath>

#include "engine/bsdf.hpp"
#include "engine/json_reader.hpp"

namespace gspm {

namespace {

// The indices on wo's side (i) and on the other (t). Stored normals point
// outside: the front face is the outside.
struct Etas {
  float i, t;
};
Etas etasAt(const SurfaceHit& s) {
  return s.frontFace ? Etas{1.0f, s.material->ior} : Etas{s.material->ior, 1.0f};
}

// Reflection or refraction at a smooth dielectric about unit normal m on the
// side of wo, chosen with probability F by u.
Vec3 scatterDielectric(const SurfaceHit& s, const Vec3& m, float u, bool& reflected) {
  const auto [etaI, etaT] = etasAt(s);
  const float cosI = glm::dot(s.wo, m);
  reflected = u < fresnelDielectric(cosI, etaI, etaT);
  if (reflected) return reflect(s.wo, m);
  const float eta = etaI / etaT;
  const float cosT = std::sqrt(std::max(0.0f, 1.0f - eta * eta * (1.0f - cosI * cosI)));
  return glm::normalize(-eta * s.wo + (eta * cosI - cosT) * m);
}

class DielectricBsdf : public Bsdf {
 public:
  constexpr DielectricBsdf()
      : Bsdf(BsdfFlags::SpecularReflection | BsdfFlags::SpecularTransmission) {}

  // The weight is the albedo whether the path reflects or refracts (the
  // choice is made with probability F), and for radiance a refraction's
  // (eta_i / eta_t)^2 too, as pbrt-v4's TransportMode::Radiance: the factors
  // of a path that enters and leaves a closed object cancel, but a camera
  // path that ends on a diffuse surface inside glass (the floor under the
  // open-bottomed block of scenes/cornell-box-glass.json) meets photon
  // estimates there, which are radiance in glass, eta^2 times the basic
  // radiance the path would carry without it.
  // Directions come from the shading normal, unless the chosen one lies on
  // the wrong side of the geometric surface: then from n, with the same u.
  BsdfSample sample(const SurfaceHit& s, Rng& rng, TransportMode mode) const override {
    BsdfSample out;
    const float u = rng.uniform();
    bool reflected = false;
    out.wi = scatterDielectric(s, s.shadingNormal(), u, reflected);
    if ((glm::dot(out.wi, s.n) > 0.0f) != reflected)
      out.wi = scatterDielectric(s, s.n, u, reflected);
    out.weight = s.material->albedo;
    if (!reflected && mode == TransportMode::Radiance) {
      const auto [etaI, etaT] = etasAt(s);
      const float ratio = etaI / etaT;
      out.weight *= ratio * ratio;
      out.etaScale = 1.0f / (ratio * ratio);
    }
    out.specular = true;
    out.valid = true;
    return out;
  }
};

void readDielectric(JsonObject& o, Material& m, const MaterialJsonContext&) {
  m.ior = float(o.number("ior", 1.5, Range::closed(1.0, 4.0)));
  m.albedo = Color(o.vec3("albedo", glm::dvec3(1.0), Range::closed(0.0, 1.0)));
}

}  // namespace

const MaterialKind& dielectricMaterial() {
  static const DielectricBsdf bsdf;
  static const MaterialKind kind{"dielectric", bsdf, readDielectric};
  return kind;
}

}  // namespace gspm
