// "diffuse": Lambertian reflection, albedo / pi (textured or not). Photons
// are stored on it and the final gather collects light there.
#include "engine/bsdf.hpp"
#include "engine/json_reader.hpp"

namespace gspm {

namespace {

class LambertianBsdf : public Bsdf {
 public:
  constexpr LambertianBsdf() : Bsdf(BsdfFlags::Diffuse) {}

  // Camera paths: about the shading normal ns, but n decides the side: a
  // direction below the geometric surface is no sample (it would leave
  // through the surface). Photons: about the face normal n (the tracer
  // gives no ns), from Malley's disc.
  BsdfSample sample(const SurfaceHit& s, Rng& rng, TransportMode mode) const override {
    if (mode == TransportMode::Importance) return lambertianPhotonSample(s.n, s.reflectance(), rng);
    BsdfSample out;
    out.weight = s.reflectance();  // (albedo/pi) cos / (cos/pi)
    const Vec3 ns = s.shadingNormal();
    const Vec3 local = cosineHemisphere(rng.uniform(), rng.uniform());
    out.wi = glm::normalize(Frame::fromNormal(ns).toWorld(local));
    out.valid = local.z > 0.0f && (ns == s.n || glm::dot(out.wi, s.n) > 0.0f);
    return out;
  }

  Color f(const SurfaceHit& s) const override { return s.reflectance() * kInvPi; }
};

// With a texture, albedo scales it (default 1); without, it is required.
void readDiffuse(JsonObject& o, Material& m, const MaterialJsonContext& context) {
  const Range unit = Range::closed(0.0, 1.0);
  const bool textured = o.has("texture");
  m.albedo = Color(textured ? o.vec3("albedo", glm::dvec3(1.0), unit) : o.vec3("albedo", unit));
  if (textured) context.setTexture(m, o.get("texture"));
}

}  // namespace

const MaterialKind& diffuseMaterial() {
  static const LambertianBsdf bsdf;
  static const MaterialKind kind{"diffuse", bsdf, readDiffuse};
  return kind;
}

}  // namespace gspm
