// "mirror": a perfect specular reflector tinted by its albedo (default 1).
#include "engine/bsdf.hpp"
#include "engine/json_reader.hpp"

namespace gspm {

namespace {

class MirrorBsdf : public Bsdf {
 public:
  constexpr MirrorBsdf() : Bsdf(BsdfFlags::SpecularReflection) {}

  // About the shading normal, unless that sends the path below the
  // geometric surface: then about n.
  BsdfSample sample(const SurfaceHit& s, Rng&, TransportMode) const override {
    BsdfSample out;
    out.wi = reflect(s.wo, s.shadingNormal());
    if (glm::dot(out.wi, s.n) <= 0.0f) out.wi = reflect(s.wo, s.n);
    out.weight = s.material->albedo;
    out.specular = true;
    out.valid = true;
    return out;
  }
};

void readMirror(JsonObject& o, Material& m, const MaterialJsonContext&) {
  m.albedo = Color(o.vec3("albedo", glm::dvec3(1.0), Range::closed(0.0, 1.0)));
}

}  // namespace

const MaterialKind& mirrorMaterial() {
  static const MirrorBsdf bsdf;
  static const MaterialKind kind{"mirror", bsdf, readMirror};
  return kind;
}

}  // namespace gspm
