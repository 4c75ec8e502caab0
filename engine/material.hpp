// Materials behind one interface. A material kind is a BSDF (what it does
// to light, and its flags: diffuse, specular reflection, specular
// transmission, as pbrt-v4's BxDFFlags) and a name in one table
// (engine/material_table.cpp) that the scene file's reader and the mesh
// loaders (MTL, glTF/PLY) all look kinds up in. The renderers ask the flags,
// never the kind. Each kind lives in its own file in engine/materials/.
//
// Adding a material: write engine/materials/<name>.cpp (its Bsdf and its
// scene-file reader, ending in a `<name>Material()` accessor), add it to
// engine/CMakeLists.txt and one line (with its declaration) to
// material_table.cpp, and a test.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/math.hpp"

namespace gspm {

class Rng;
struct SurfaceHit;
class JsonObject;
class JsonValue;

enum class BsdfFlags : uint32_t {
  None = 0,
  Diffuse = 1u << 0,               // a smooth lobe: photons are stored and light is gathered here
  SpecularReflection = 1u << 1,    // a delta lobe in the mirror direction
  SpecularTransmission = 1u << 2,  // a delta lobe through the surface
  Specular = SpecularReflection | SpecularTransmission,
};
constexpr BsdfFlags operator|(BsdfFlags a, BsdfFlags b) {
  return BsdfFlags(uint32_t(a) | uint32_t(b));
}
// Whether `flags` has any of `mask`.
constexpr bool hasAny(BsdfFlags flags, BsdfFlags mask) {
  return (uint32_t(flags) & uint32_t(mask)) != 0;
}

// Which quantity a path carries (pbrt-v4's TransportMode): camera paths
// carry radiance, photons carry power (importance from the light's side).
// A refraction scales radiance by (eta_i / eta_t)^2 (eta_i on the side the
// path comes from, eta_t on the side it goes to), power not
// (materials/dielectric.cpp): a photon estimate on a diffuse surface inside
// glass is radiance in glass, and a camera path that reaches it through one
// refraction carries the 1 / eta^2 that takes it out. The mode also chooses
// how a sample is drawn where the two paths differ (the diffuse sample of a
// photon is about the face normal, drawn without trigonometry).
enum class TransportMode { Radiance, Importance };

struct BsdfSample {
  Vec3 wi{0.0f};       // unit direction the path continues in
  Color weight{0.0f};  // f * |cos| / pdf, with a refraction's (eta_i / eta_t)^2 for radiance
  // The inverse of that factor (1 otherwise): roulette on weight * etaScale
  // does not end paths for having entered glass (pbrt-v4's etaScale).
  float etaScale = 1.0f;
  bool specular = false;
  bool valid = false;
};

class Bsdf {
 public:
  explicit constexpr Bsdf(BsdfFlags flags) : flags_(flags) {}
  virtual ~Bsdf() = default;
  BsdfFlags flags() const { return flags_; }
  // A direction for the path leaving s (toward s.wo's other end) and its
  // weight; invalid when the path ends (no direction on this side).
  virtual BsdfSample sample(const SurfaceHit& s, Rng& rng, TransportMode mode) const = 0;
  // The BSDF's value for light sampling: albedo / pi for diffuse kinds,
  // 0 for delta lobes (no light source is hit exactly in their direction).
  virtual Color f(const SurfaceHit& s) const;

 private:
  BsdfFlags flags_;
};

struct Material;

// What a material reader may ask of the scene reader: textures are read once per scene.
struct MaterialJsonContext {
  // Makes the material textured with the image named by `texture` (a path
  // relative to the scene file); its current albedo becomes the scale.
  std::function<void(Material&, const JsonValue& texture)> setTexture;
};

struct MaterialKind {
  std::string_view name;  // the scene file's "type", e.g. "mirror"
  const Bsdf& bsdf;
  // Reads the kind's keys from its object in the scene's "materials" table
  // (the reader reports the keys nobody read).
  void (*readJson)(JsonObject& o, Material& m, const MaterialJsonContext& context);
};

// The name table (material_table.cpp), in the order error messages list them.
const std::vector<const MaterialKind*>& materialKinds();
// The kind named `name`; throws std::invalid_argument for a name not in the table.
const MaterialKind& materialKind(std::string_view name);
const MaterialKind& diffuseMaterial();  // the default kind (materials/diffuse.cpp)

struct Material {
  std::string name;
  const MaterialKind* kind = &diffuseMaterial();
  Color albedo{0.0f};  // diffuse reflectance (textured: its mean); mirror/dielectric tint
  // A textured diffuse albedo: textureScale * Scene::textures[texture] at
  // the point's uv (Scene::albedoAt); -1 none.
  int texture = -1;
  Color textureScale{1.0f};
  Color radiance{0.0f};  // emitted radiance (the "emissive" kind sets it), front side only
  float ior = 1.5f;      // dielectric only

  const Bsdf& bsdf() const { return kind->bsdf; }
  BsdfFlags flags() const { return kind->bsdf.flags(); }
  bool isSpecular() const { return hasAny(flags(), BsdfFlags::Specular); }
  bool isEmissive() const { return maxComponent(radiance) > 0.0f; }
  // Surfaces where light is stored and gathered (diffuse reflection;
  // emitters reflect diffusely too).
  bool isDiffuse() const { return hasAny(flags(), BsdfFlags::Diffuse); }
};

}  // namespace gspm
