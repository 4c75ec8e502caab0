// What a ray found: the hit point, the face normal turned toward the viewer,
// the shading normal, the material, and the emitted radiance toward the viewer.
#pragma once

#include <optional>

#include "engine/embree_scene.hpp"
#include "engine/math.hpp"
#include "engine/ray_offset.hpp"
#include "engine/scene.hpp"

namespace gspm {

struct SurfaceHit {
  Vec3 p{0.0f};
  Vec3 n{0.0f, 0.0f, 1.0f};  // unit face normal turned toward wo (two-sided shading)
  Vec3 wo{0.0f};             // unit direction back toward where the ray came from
  // Unit shading normal (the mesh's interpolated normals) on the side of n,
  // or zero: shade with n. It only tilts the cosines and mirror directions;
  // n still decides which side a direction is on (no light through a surface).
  Vec3 ns{0.0f};
  // The diffuse albedo at the point when the material is textured; else the
  // material's (reflectance()).
  std::optional<Color> texturedAlbedo;
  uint32_t triangle = kNoTriangle;
  // How far rays leaving p start off the surface: the triangle's
  // Scene::surfaceOffset (engine/ray_offset.hpp).
  float offset = 0.0f;
  const Material* material = nullptr;
  bool frontFace = true;  // wo is on the side the stored face normal points to

  Vec3 shadingNormal() const { return ns == Vec3(0.0f) ? n : ns; }
  Color reflectance() const { return texturedAlbedo ? *texturedAlbedo : material->albedo; }

  // Emitters emit from their front face only.
  Color emitted() const {
    return (frontFace && material && material->isEmissive()) ? material->radiance : Color(0.0f);
  }
};

inline SurfaceHit makeSurfaceHit(const Scene& scene, const Ray& ray, const RayHit& hit) {
  SurfaceHit s;
  s.triangle = hit.triangle;
  s.offset = scene.surfaceOffset(hit.triangle);
  s.p = scene.pointOn(hit.triangle, hit.b1, hit.b2);
  s.wo = -glm::normalize(ray.dir);
  const Vec3 ng = scene.faceNormal[hit.triangle];
  s.frontFace = glm::dot(ng, s.wo) >= 0.0f;
  s.n = s.frontFace ? ng : -ng;
  if (!scene.cornerNormal.empty()) {
    const Vec3 ns = scene.shadingNormal(hit.triangle, hit.b1, hit.b2);
    // Normals given against the winding still shade the side that is seen.
    s.ns = glm::dot(ns, s.n) >= 0.0f ? ns : -ns;
  }
  s.material = &scene.materialOf(hit.triangle);
  if (s.material->texture >= 0) s.texturedAlbedo = scene.albedoAt(hit.triangle, hit.b1, hit.b2);
  return s;
}

// Origin for rays leaving the surface toward `dir` (on the side of n it points to).
inline Vec3 offsetOrigin(const SurfaceHit& s, const Vec3& dir) {
  return offsetRayOrigin(s.p, s.n, s.offset, dir);
}

}  // namespace gspm
