#include "engine/scene.hpp"

#include <algorithm>
#include <cmath>

#include "engine/quad_pairs.hpp"
#include "engine/ray_offset.hpp"

namespace gspm {

SceneFrame SceneFrame::around(const glm::dvec3& lo, const glm::dvec3& hi) {
  SceneFrame f;
  const double diagonal = glm::length(hi - lo);
  if (!(diagonal > 0.0) || !std::isfinite(diagonal)) return f;
  const int e = std::ilogb(diagonal);
  // Large scenes are scaled only down to a diagonal of 2^29..2^30, not to
  // 1: float's products of three coordinates (Embree's triangle test) then
  // stay below 2^93, while a room beside a 1e15 triangle keeps coordinates
  // near 2^-22 rather than 2^-52, where the same products (~2^-150 at the
  // ray offset) fall below float's normal range and flush to zero. Tiny
  // scenes have nothing large in them and are brought up to 0.5..1.
  if (e > 30) f.scale = std::ldexp(1.0, e - 29);
  if (e < -30) f.scale = std::ldexp(1.0, e + 1);
  const double grid = std::ldexp(1.0, e + 3);
  f.origin = glm::round(0.5 * (lo + hi) / grid) * grid;
  return f;
}

void Scene::addTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                        uint32_t material, uint32_t shape) {
  const uint32_t base = static_cast<uint32_t>(positions.size() + worldCorners_.size());
  worldCorners_.push_back(a);
  worldCorners_.push_back(b);
  worldCorners_.push_back(c);
  triangles.emplace_back(base, base + 1, base + 2);
  triangleMaterial.push_back(material);
  triangleShape.push_back(shape);
  if (!cornerNormal.empty()) cornerNormal.resize(cornerNormal.size() + 3, Vec3(0.0f));
  if (!cornerUv.empty()) cornerUv.resize(cornerUv.size() + 3, Vec2(std::nanf("")));
}

void Scene::addTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                        const Corners& corners, uint32_t material, uint32_t shape) {
  addTriangle(a, b, c, material, shape);
  // The first triangle with an attribute: the corners before it get "none".
  const size_t count = positions.size() + worldCorners_.size();
  if (corners.normals) {
    cornerNormal.resize(count, Vec3(0.0f));
    for (int k = 0; k < 3; ++k) cornerNormal[count - 3 + size_t(k)] = (*corners.normals)[k];
  }
  if (corners.uvs) {
    cornerUv.resize(count, Vec2(std::nanf("")));
    for (int k = 0; k < 3; ++k) cornerUv[count - 3 + size_t(k)] = (*corners.uvs)[size_t(k)];
  }
}

void Scene::finalize() {
  // Triangles added after an earlier finalize(): the corners already placed
  // go back to world coordinates (exactly: the frame is a power-of-two scale
  // and a shift) and the frame is chosen afresh for all of them.
  if (!positions.empty()) {
    std::vector<glm::dvec3> world;
    world.reserve(positions.size() + worldCorners_.size());
    for (const Vec3& p : positions) world.push_back(frame.toWorld(p));
    world.insert(world.end(), worldCorners_.begin(), worldCorners_.end());
    worldCorners_ = std::move(world);
    positions.clear();
  }
  glm::dvec3 lo(kInfinity), hi(-kInfinity);
  for (const glm::dvec3& p : worldCorners_) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  frame = SceneFrame::around(lo, hi);
  positions.reserve(worldCorners_.size());
  for (const glm::dvec3& p : worldCorners_) positions.push_back(frame.toLocal(p));
  worldCorners_.clear();
  worldCorners_.shrink_to_fit();

  faceNormal.resize(triangles.size());
  triangleArea.resize(triangles.size());
  triangleOffset.resize(triangles.size());
  bounds = Bounds{};
  for (const Vec3& p : positions) bounds.extend(p);
  for (size_t i = 0; i < triangles.size(); ++i) {
    // Double precision: slivers and huge coordinates lose the normal in float.
    const glm::dvec3 a(vertex(uint32_t(i), 0)), b(vertex(uint32_t(i), 1)),
        c(vertex(uint32_t(i), 2));
    const glm::dvec3 cr = glm::cross(b - a, c - a);
    const double len = glm::length(cr);
    triangleArea[i] =
        static_cast<float>(std::min(0.5 * len, double(std::numeric_limits<float>::max())));
    faceNormal[i] = len > 0.0 ? Vec3(cr / len) : Vec3(0.0f, 0.0f, 1.0f);
    const Vec3 va = vertex(uint32_t(i), 0), vb = vertex(uint32_t(i), 1),
               vc = vertex(uint32_t(i), 2);
    const float magnitude = std::max(coordinateMagnitude(va),
                                     std::max(coordinateMagnitude(vb), coordinateMagnitude(vc)));
    const Vec3 extent = glm::max(glm::max(va, vb), vc) - glm::min(glm::min(va, vb), vc);
    triangleOffset[i] = rayOffset(coordinateMagnitude(extent), magnitude);
  }
  QuadPairs pairs = pairQuads(*this);
  quadPartner = std::move(pairs.oneSurface);
  coplanarPartner = std::move(pairs.anySurfaces);
}

Vec3 Scene::pointOn(uint32_t tri, float b1, float b2) const {
  const Vec3 a = vertex(tri, 0), b = vertex(tri, 1), c = vertex(tri, 2);
  return (1.0f - b1 - b2) * a + b1 * b + b2 * c;
}

Vec3 Scene::shadingNormal(uint32_t tri, float b1, float b2) const {
  if (cornerNormal.empty()) return faceNormal[tri];
  const glm::uvec3 c = triangles[tri];
  const Vec3 na = cornerNormal[c[0]], nb = cornerNormal[c[1]], nc = cornerNormal[c[2]];
  const Vec3 n = (1.0f - b1 - b2) * na + b1 * nb + b2 * nc;
  const float length = glm::length(n);
  // A corner without a normal, or normals that cancel: the face normal.
  if (na == Vec3(0.0f) || nb == Vec3(0.0f) || nc == Vec3(0.0f) || !(length > 1e-6f))
    return faceNormal[tri];
  return n / length;
}

Color Scene::albedoAt(uint32_t tri, float b1, float b2) const {
  const Material& m = materialOf(tri);
  if (m.texture < 0 || cornerUv.empty()) return m.albedo;
  const glm::uvec3 c = triangles[tri];
  const Vec2 uv = (1.0f - b1 - b2) * cornerUv[c[0]] + b1 * cornerUv[c[1]] + b2 * cornerUv[c[2]];
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return m.albedo;  // a triangle without uvs
  return m.textureScale * textures[size_t(m.texture)].lookup(uv);
}

Color Scene::meanAlbedo(uint32_t tri) const {
  const Material& m = materialOf(tri);
  if (m.texture < 0 || cornerUv.empty()) return m.albedo;
  // The centres of the 64 sub-triangles of a 8-fold subdivision: enough for
  // the gather's lookup, which scales a whole triangle's light by it.
  constexpr int n = 8;
  Color sum(0.0f);
  int count = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; i + j < n; ++j) {
      sum += albedoAt(tri, (float(i) + 1.0f / 3.0f) / n, (float(j) + 1.0f / 3.0f) / n);
      ++count;
      if (i + j < n - 1) {
        sum += albedoAt(tri, (float(i) + 2.0f / 3.0f) / n, (float(j) + 2.0f / 3.0f) / n);
        ++count;
      }
    }
  return sum / float(count);
}

float Scene::surfaceOffsetBound() const {
  if (triangleOffset.empty()) return rayOffset(1.0f, 1.0f);
  return *std::max_element(triangleOffset.begin(), triangleOffset.end());
}

bool Scene::hasSpecular() const {
  return std::any_of(triangleMaterial.begin(), triangleMaterial.end(),
                     [&](uint32_t m) { return materials[m].isSpecular(); });
}

bool Scene::hasEmitters() const {
  return std::any_of(triangleMaterial.begin(), triangleMaterial.end(),
                     [&](uint32_t m) { return materials[m].isEmissive(); });
}

}  // namespace gspm
