// The scene as every pass sees it: one flat triangle soup (the triangle index
// is the Embree primitive id, the projection gather's z-buffer id and the
// photon map's surface id), materials, camera and render settings.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/material.hpp"
#include "engine/math.hpp"
#include "engine/render_settings.hpp"
#include "engine/texture.hpp"

namespace gspm {

// Position and target in world coordinates (double, like the scene file); the
// Camera maps them into the scene's frame.
struct CameraDesc {
  glm::dvec3 position{0.0, 0.0, 0.0};
  glm::dvec3 lookAt{0.0, 0.0, 1.0};
  Vec3 up{0.0f, 1.0f, 0.0f};
  float fovYDegrees = 40.0f;  // vertical field of view
  int width = 512;
  int height = 512;
};

struct Bounds {
  Vec3 lo{kInfinity};
  Vec3 hi{-kInfinity};
  void extend(const Vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  bool empty() const { return lo.x > hi.x; }
  // In double and clamped: squares of coordinates near 1e30 overflow float.
  float diagonal() const {
    if (empty()) return 0.0f;
    const double d = glm::length(glm::dvec3(hi) - glm::dvec3(lo));
    return static_cast<float>(std::min(d, static_cast<double>(std::numeric_limits<float>::max())));
  }
};

// Where the scene's float coordinates sit in the world: world = origin +
// scale * local. Rendering happens in local coordinates, so a scene far from
// the world's origin keeps float's resolution (the Cornell box moved by 1e6
// would otherwise sit on a 0.0625 grid), and one of extreme size stays where
// float products cannot overflow. Ordinary scenes get the identity.
struct SceneFrame {
  glm::dvec3 origin{0.0};
  double scale = 1.0;  // a power of two: scaling is exact in float

  // The frame for geometry within [lo, hi]: the origin is the centre rounded
  // to a multiple of 2^(floor(log2 diagonal) + 3), so a scene around 0 keeps
  // origin 0; the scale is 1 unless the diagonal is outside 2^-30..2^30,
  // then it brings a large diagonal to 2^29..2^30 and a tiny one to 0.5..1.
  static SceneFrame around(const glm::dvec3& lo, const glm::dvec3& hi);

  bool identity() const { return origin == glm::dvec3(0.0) && scale == 1.0; }
  glm::dvec3 toWorld(const Vec3& local) const { return origin + scale * glm::dvec3(local); }
  Vec3 toLocal(const glm::dvec3& world) const { return Vec3((world - origin) / scale); }
};

class Scene {
 public:
  std::string sourcePath;  // file it was loaded from, for messages and stats
  // Every other file the loader read (each OBJ, then the MTLs it named), in
  // reading order: with sourcePath, all that the scene's content comes from.
  std::vector<std::string> meshFiles;
  // What the loader read but ignored (a glTF's metallic factor, a PLY's
  // colours), one line each naming the file; the apps print them.
  std::vector<std::string> loadWarnings;
  SceneFrame frame;             // chosen by finalize() from the geometry's bounds
  std::vector<Vec3> positions;  // local coordinates (see SceneFrame), set by finalize()
  std::vector<glm::uvec3> triangles;
  // Shading normals, one per corner like positions (unit, or zero where a
  // triangle has none: it shades with its face normal). Empty when no
  // triangle has any. The frame's uniform scale leaves directions unchanged.
  std::vector<Vec3> cornerNormal;
  // Texture coordinates, one per corner like positions (NaN where a
  // triangle has none); empty when no triangle has any.
  std::vector<Vec2> cornerUv;
  std::vector<Texture> textures;           // indexed by Material::texture
  std::vector<uint32_t> triangleMaterial;  // index into materials
  std::vector<uint32_t> triangleShape;     // index into shapeNames
  std::vector<std::string> shapeNames;
  std::vector<Material> materials;
  std::optional<CameraDesc> camera;
  RenderSettings settings;

  // Derived by finalize(): unit face normals (from the winding), areas, bounds (local),
  // and each triangle's ray offset (engine/ray_offset.hpp: from its corners' magnitude).
  std::vector<Vec3> faceNormal;
  std::vector<float> triangleArea;
  std::vector<float> triangleOffset;
  Bounds bounds;
  // The triangle each is paired with into a convex planar quad, or itself,
  // by the one quad detector (quad_pairs.hpp) under its two rules: of one
  // shape and material (the lookup's charts), or of any (the projection
  // gather's polygons).
  std::vector<uint32_t> quadPartner;
  std::vector<uint32_t> coplanarPartner;

  // Adds a triangle, corners in world coordinates, of material `material`
  // belonging to shape `shape`.
  void addTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, uint32_t material,
                   uint32_t shape);
  // Per-corner attributes of one triangle, each optional.
  struct Corners {
    std::optional<glm::mat3> normals;  // unit shading normals, world directions
    std::optional<std::array<Vec2, 3>> uvs;
  };
  // The same with attributes at the corners.
  void addTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                   const Corners& corners, uint32_t material, uint32_t shape);
  // Chooses the frame, converts the corners into it and computes the derived
  // data; call after the last addTriangle (again if more are added).
  void finalize();

  size_t triangleCount() const { return triangles.size(); }
  const Material& materialOf(uint32_t tri) const { return materials[triangleMaterial[tri]]; }
  Vec3 vertex(uint32_t tri, int k) const { return positions[triangles[tri][k]]; }
  // Point on triangle `tri` at barycentrics (b1, b2) (Embree's u, v).
  Vec3 pointOn(uint32_t tri, float b1, float b2) const;
  // Unit shading normal at barycentrics (b1, b2): the corners' normals
  // interpolated, or the face normal where the triangle has none. Not yet
  // turned toward any viewer (makeSurfaceHit does that).
  Vec3 shadingNormal(uint32_t tri, float b1, float b2) const;
  // Diffuse albedo at barycentrics (b1, b2): the texture's at the point's uv
  // for a textured material on a triangle with uvs, else Material::albedo.
  Color albedoAt(uint32_t tri, float b1, float b2) const;
  // The albedo averaged over triangle `tri` (the texture prefiltered over
  // it): for who looks the albedo up per triangle, not per point.
  Color meanAlbedo(uint32_t tri) const;
  float size() const { return bounds.diagonal(); }  // local units
  // How far a ray leaving a point of triangle `tri` starts off its surface
  // (engine/ray_offset.hpp): local to the triangle, so far or huge geometry
  // elsewhere does not change it.
  float surfaceOffset(uint32_t tri) const { return triangleOffset[tri]; }
  // An offset valid at every point of the scene (the largest triangle's):
  // for measurement code that places gather points of its own
  // rather than on a hit triangle. Rendering uses surfaceOffset(tri).
  float surfaceOffsetBound() const;
  bool hasSpecular() const;
  bool hasEmitters() const;

 private:
  std::vector<glm::dvec3> worldCorners_;  // addTriangle's input until finalize()
};

}  // namespace gspm
