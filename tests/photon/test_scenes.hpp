// Small scenes built in code for the photon tests: closed boxes whose answers
// are known (power conservation, the furnace), a Cornell-like room.
#pragma once

#include <memory>
#include <string>

#include "engine/embree_scene.hpp"
#include "engine/light_sampler.hpp"
#include "engine/scene.hpp"

namespace gspm::test {

inline uint32_t addMaterial(Scene& s, std::string_view kind, Color albedo,
                            Color radiance = Color(0.0f), float ior = 1.5f) {
  Material m;
  // Built apart and moved in: assigning "m" to m.name, then appending, trips
  // GCC 12's false -Wrestrict once the kind is looked up by name.
  std::string name = std::to_string(s.materials.size());
  name.insert(name.begin(), 'm');
  m.name = std::move(name);
  m.kind = &materialKind(kind);
  m.albedo = albedo;
  m.radiance = radiance;
  m.ior = ior;
  s.materials.push_back(m);
  return static_cast<uint32_t>(s.materials.size() - 1);
}

// Quad a-b-c-d (planar, convex), wound so that its face normal points along `facing`.
inline void addQuad(Scene& s, Vec3 a, Vec3 b, Vec3 c, Vec3 d, const Vec3& facing, uint32_t mat) {
  if (glm::dot(glm::cross(b - a, c - a), facing) < 0.0f) std::swap(b, d);
  const uint32_t shape = static_cast<uint32_t>(s.shapeNames.size());
  s.shapeNames.push_back("quad" + std::to_string(shape));
  s.addTriangle(a, b, c, mat, shape);
  s.addTriangle(a, c, d, mat, shape);
}

// The six inward-facing walls of the box [lo, hi]; wallMat[i] for -x,+x,-y,+y,-z,+z.
inline void addBoxInward(Scene& s, Vec3 lo, Vec3 hi, const uint32_t wallMat[6]) {
  const Vec3 p[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z},
                     {lo.x, hi.y, lo.z}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z},
                     {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  addQuad(s, p[0], p[3], p[7], p[4], {1, 0, 0}, wallMat[0]);   // x = lo
  addQuad(s, p[1], p[2], p[6], p[5], {-1, 0, 0}, wallMat[1]);  // x = hi
  addQuad(s, p[0], p[1], p[5], p[4], {0, 1, 0}, wallMat[2]);   // y = lo (floor)
  addQuad(s, p[3], p[2], p[6], p[7], {0, -1, 0}, wallMat[3]);  // y = hi (ceiling)
  addQuad(s, p[0], p[1], p[2], p[3], {0, 0, 1}, wallMat[4]);   // z = lo
  addQuad(s, p[4], p[5], p[6], p[7], {0, 0, -1}, wallMat[5]);  // z = hi
}

// Outward-facing closed cube [lo, hi] (for mirror or glass objects).
inline void addBoxOutward(Scene& s, Vec3 lo, Vec3 hi, uint32_t mat) {
  const Vec3 p[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z},
                     {lo.x, hi.y, lo.z}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z},
                     {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  addQuad(s, p[0], p[3], p[7], p[4], {-1, 0, 0}, mat);
  addQuad(s, p[1], p[2], p[6], p[5], {1, 0, 0}, mat);
  addQuad(s, p[0], p[1], p[5], p[4], {0, -1, 0}, mat);
  addQuad(s, p[3], p[2], p[6], p[7], {0, 1, 0}, mat);
  addQuad(s, p[0], p[1], p[2], p[3], {0, 0, -1}, mat);
  addQuad(s, p[4], p[5], p[6], p[7], {0, 0, 1}, mat);
}

// Closed unit box, seen from inside, every wall of one material; no light.
inline Scene closedBox(std::string_view kind, Color albedo) {
  Scene s;
  const uint32_t m = addMaterial(s, kind, albedo);
  const uint32_t walls[6] = {m, m, m, m, m, m};
  addBoxInward(s, Vec3(0.0f), Vec3(1.0f), walls);
  s.finalize();
  return s;
}

// Closed unit box, every surface of albedo `albedo` (the light too), with a
// downward-facing square light of side `lightSize` just under the ceiling.
inline Scene closedBoxWithLight(Color albedo, Color lightRadiance, float lightSize = 0.3f) {
  Scene s;
  const uint32_t wall = addMaterial(s, "diffuse", albedo);
  const uint32_t light = addMaterial(s, "emissive", albedo, lightRadiance);
  const uint32_t m[6] = {wall, wall, wall, wall, wall, wall};
  addBoxInward(s, Vec3(0.0f), Vec3(1.0f), m);
  const float h = 0.5f * lightSize, y = 0.999f;
  addQuad(s, {0.5f - h, y, 0.5f - h}, {0.5f + h, y, 0.5f - h}, {0.5f + h, y, 0.5f + h},
          {0.5f - h, y, 0.5f + h}, {0, -1, 0}, light);
  s.finalize();
  return s;
}

// A Cornell-like room (red and green side walls, a ceiling light), optionally
// with a glass cube and a mirror cube standing on the floor.
inline Scene cornellRoom(bool specularObjects) {
  Scene s;
  const uint32_t white = addMaterial(s, "diffuse", Color(0.75f));
  const uint32_t red = addMaterial(s, "diffuse", Color(0.65f, 0.06f, 0.05f));
  const uint32_t green = addMaterial(s, "diffuse", Color(0.12f, 0.45f, 0.09f));
  const uint32_t light = addMaterial(s, "emissive", Color(0.78f), Color(17.0f, 12.0f, 4.0f));
  const uint32_t m[6] = {red, green, white, white, white, white};
  addBoxInward(s, Vec3(0.0f), Vec3(1.0f), m);
  addQuad(s, {0.38f, 0.999f, 0.38f}, {0.62f, 0.999f, 0.38f}, {0.62f, 0.999f, 0.62f},
          {0.38f, 0.999f, 0.62f}, {0, -1, 0}, light);
  if (specularObjects) {
    const uint32_t glass = addMaterial(s, "dielectric", Color(1.0f), Color(0.0f), 1.5f);
    const uint32_t mirror = addMaterial(s, "mirror", Color(0.95f));
    addBoxOutward(s, {0.15f, 0.001f, 0.2f}, {0.4f, 0.3f, 0.45f}, glass);
    addBoxOutward(s, {0.6f, 0.001f, 0.55f}, {0.85f, 0.5f, 0.8f}, mirror);
  } else {
    const uint32_t w2 = white;
    addBoxOutward(s, {0.15f, 0.001f, 0.2f}, {0.4f, 0.3f, 0.45f}, w2);
    addBoxOutward(s, {0.6f, 0.001f, 0.55f}, {0.85f, 0.5f, 0.8f}, w2);
  }
  s.finalize();
  return s;
}

// A scene with its BVH and light sampler, which keep references to it (hence
// the heap: the three move together).
struct TracedScene {
  Scene scene;
  std::unique_ptr<EmbreeScene> embree;
  std::unique_ptr<LightSampler> lights;
};

inline std::unique_ptr<TracedScene> setUp(Scene scene) {
  auto t = std::make_unique<TracedScene>();
  t->scene = std::move(scene);
  t->embree = std::make_unique<EmbreeScene>(t->scene);
  t->lights = std::make_unique<LightSampler>(t->scene);
  return t;
}

}  // namespace gspm::test
