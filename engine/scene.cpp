#include "engine/scene.hpp"

#include <algorithm>

namespace gspm {

void Scene::addTriangle(const Vec3& a, const Vec3& b, const Vec3& c, uint32_t material,
                        uint32_t shape) {
  const uint32_t base = static_cast<uint32_t>(positions.size());
  positions.push_back(a);
  positions.push_back(b);
  positions.push_back(c);
  triangles.emplace_back(base, base + 1, base + 2);
  triangleMaterial.push_back(material);
  triangleShape.push_back(shape);
}

void Scene::finalize() {
  faceNormal.resize(triangles.size());
  triangleArea.resize(triangles.size());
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
  }
}

Vec3 Scene::pointOn(uint32_t tri, float b1, float b2) const {
  const Vec3 a = vertex(tri, 0), b = vertex(tri, 1), c = vertex(tri, 2);
  return (1.0f - b1 - b2) * a + b1 * b + b2 * c;
}

float Scene::surfaceEpsilon() const {
  if (bounds.empty()) return 1e-4f;
  // 1e-5 of the scene's size, but never below 4 float ulps of the largest
  // coordinate: a box translated by 1e6 needs an offset float can resolve
  // there (0.25), not a multiple of its magnitude (docs/stability.md).
  const Vec3 m = glm::max(glm::abs(bounds.lo), glm::abs(bounds.hi));
  const float largest = std::max(m.x, std::max(m.y, m.z));
  const float ulp = std::nextafter(largest, kInfinity) - largest;
  return std::max(1e-5f * bounds.diagonal(), 4.0f * ulp);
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
