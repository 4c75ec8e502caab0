// "emissive": a Lambertian emitter (constant radiance from the front face)
// that reflects diffusely like "diffuse" (albedo default 0).
#include "engine/bsdf.hpp"
#include "engine/json_reader.hpp"
#include "engine/setting_ranges.hpp"

namespace gspm {

namespace {

// "texture" as for diffuse, for the albedo; the radiance is constant.
void readEmissive(JsonObject& o, Material& m, const MaterialJsonContext& context) {
  m.radiance = Color(o.vec3("radiance", Range::closed(0.0, settings::kRadianceMax)));
  const bool textured = o.has("texture");
  m.albedo = Color(o.vec3("albedo", glm::dvec3(textured ? 1.0 : 0.0), Range::closed(0.0, 1.0)));
  if (textured) context.setTexture(m, o.get("texture"));
}

}  // namespace

const MaterialKind& emissiveMaterial() {
  static const MaterialKind kind{"emissive", diffuseMaterial().bsdf, readEmissive};
  return kind;
}

}  // namespace gspm
