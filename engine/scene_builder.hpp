// Builds a scene in code, for the stability suite's cases (verify/) and the
// tests' scenes (tests/support/test_scenes.hpp): materials and shapes, then
// triangles and quads, either as given or turned so that their front face
// looks toward a point.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "engine/scene.hpp"

namespace gspm {

class SceneBuilder {
 public:
  // An empty scene; `sourcePath` names it in messages and stats.
  explicit SceneBuilder(std::string sourcePath = {});
  // Adds to `scene` (loaded, or built by another function); finish() finalizes it again.
  explicit SceneBuilder(Scene scene);

  // A material of the kind named `kind` (engine/material_table.cpp); an
  // empty `name` becomes "m<index>". Returns its index.
  uint32_t material(std::string name, std::string_view kind, Color albedo,
                    Color radiance = Color(0.0f), float ior = 1.5f);
  // A new shape (quads are paired only within one); an empty `name` becomes
  // "shape<index>". Returns its index.
  uint32_t shape(std::string name = {});

  // Triangle a, b, c exactly as given (its normal by the right-hand rule),
  // in `shape`, or in a shape of its own (degenerate ones have no side to turn).
  void triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, uint32_t material,
                uint32_t shape);
  void triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, uint32_t material);
  // Quad a-b-c-d (planar, convex) as the triangles (a, b, c), (a, c, d), in
  // `shape` or in a shape of its own; returns the two triangles' indices.
  std::array<uint32_t, 2> quad(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                               const glm::dvec3& d, uint32_t material, uint32_t shape);
  std::array<uint32_t, 2> quad(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                               const glm::dvec3& d, uint32_t material);

  // The same in a shape of their own, each triangle wound so that its normal
  // points toward the point `toward` (kept as given when it is degenerate).
  void triangleToward(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, uint32_t material,
                      const glm::dvec3& toward);
  void quadToward(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                  const glm::dvec3& p3, uint32_t material, const glm::dvec3& toward);

  // The scene so far (for what the builder does not set: settings, a camera
  // of its own, triangles with shading normals).
  Scene& scene() { return scene_; }

  // Finalizes the scene and hands it over.
  Scene finish();
  // The same with a 16 x 16 camera of 60 degrees at `eye` looking at
  // `target` (up +y, or +z when looking nearly along y).
  Scene finish(const Vec3& eye, const Vec3& target);

 private:
  Scene scene_;
};

}  // namespace gspm
