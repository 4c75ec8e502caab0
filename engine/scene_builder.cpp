#include "engine/scene_builder.hpp"

#include <cmath>
#include <utility>

namespace gspm {

namespace {

// Whether triangle a, b, c faces away from the point `toward` (in double:
// the stability suite's coordinates reach 1e30).
bool facesAway(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
               const glm::dvec3& toward) {
  return glm::dot(glm::cross(b - a, c - a), toward - a) < 0.0;
}

}  // namespace

SceneBuilder::SceneBuilder(std::string sourcePath) {
  scene_.sourcePath = std::move(sourcePath);
}

SceneBuilder::SceneBuilder(Scene scene) : scene_(std::move(scene)) {}

uint32_t SceneBuilder::material(std::string name, std::string_view kind, Color albedo,
                                Color radiance, float ior) {
  if (name.empty()) {
    // Built apart and moved in: assigning "m" to a name, then appending,
    // trips GCC 12's false -Wrestrict once the kind is looked up by name.
    name = std::to_string(scene_.materials.size());
    name.insert(name.begin(), 'm');
  }
  Material m;
  m.name = std::move(name);
  m.kind = &materialKind(kind);
  m.albedo = albedo;
  m.radiance = radiance;
  m.ior = ior;
  scene_.materials.push_back(m);
  return uint32_t(scene_.materials.size() - 1);
}

uint32_t SceneBuilder::shape(std::string name) {
  if (name.empty()) name = "shape" + std::to_string(scene_.shapeNames.size());
  scene_.shapeNames.push_back(std::move(name));
  return uint32_t(scene_.shapeNames.size() - 1);
}

void SceneBuilder::triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                            uint32_t material, uint32_t shape) {
  scene_.addTriangle(a, b, c, material, shape);
}

void SceneBuilder::triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                            uint32_t material) {
  triangle(a, b, c, material, shape());
}

std::array<uint32_t, 2> SceneBuilder::quad(const glm::dvec3& a, const glm::dvec3& b,
                                           const glm::dvec3& c, const glm::dvec3& d,
                                           uint32_t material, uint32_t shape) {
  const uint32_t first = uint32_t(scene_.triangleCount());
  scene_.addTriangle(a, b, c, material, shape);
  scene_.addTriangle(a, c, d, material, shape);
  return {first, first + 1};
}

std::array<uint32_t, 2> SceneBuilder::quad(const glm::dvec3& a, const glm::dvec3& b,
                                           const glm::dvec3& c, const glm::dvec3& d,
                                           uint32_t material) {
  return quad(a, b, c, d, material, shape());
}

void SceneBuilder::triangleToward(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, uint32_t material,
                                  const glm::dvec3& toward) {
  if (facesAway(a, b, c, toward)) std::swap(b, c);
  triangle(a, b, c, material);
}

void SceneBuilder::quadToward(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                              const glm::dvec3& p3, uint32_t material, const glm::dvec3& toward) {
  const uint32_t s = shape();
  for (const auto& [a, b, c] :
       {std::array<glm::dvec3, 3>{p0, p1, p2}, std::array<glm::dvec3, 3>{p0, p2, p3}}) {
    if (facesAway(a, b, c, toward))
      triangle(a, c, b, material, s);
    else
      triangle(a, b, c, material, s);
  }
}

Scene SceneBuilder::finish() {
  scene_.finalize();
  return std::move(scene_);
}

Scene SceneBuilder::finish(const Vec3& eye, const Vec3& target) {
  CameraDesc cam;
  cam.position = eye;
  cam.lookAt = target;
  cam.up = std::abs(glm::normalize(target - eye).y) > 0.9f ? Vec3(0, 0, 1) : Vec3(0, 1, 0);
  cam.width = cam.height = 16;
  cam.fovYDegrees = 60.0f;
  scene_.camera = cam;
  return finish();
}

}  // namespace gspm
