// Scenes built in code for the gather tests and benchmarks: the Cornell box
// of scenes/cornell-box.json (same data; its ceiling cut into four quads
// around the light, light normal down), and the same box without its blocks,
// where every interior point sees the whole light (analytic irradiance).
#pragma once

#include <array>

#include "engine/scene.hpp"

namespace gspm::test {

inline void addQuad(Scene& s, const std::array<Vec3, 4>& p, uint32_t material) {
  const uint32_t shape = uint32_t(s.shapeNames.size());
  s.shapeNames.push_back("quad" + std::to_string(shape));
  s.addTriangle(p[0], p[1], p[2], material, shape);
  s.addTriangle(p[0], p[2], p[3], material, shape);
}

// Light quad of the box: x in [213, 343], z in [227, 332], y = 548.8, facing down.
inline std::array<Vec3, 4> cornellLightQuad() {
  return {Vec3(343, 548.8f, 227), Vec3(343, 548.8f, 332), Vec3(213, 548.8f, 332),
          Vec3(213, 548.8f, 227)};
}
inline Color cornellLightRadiance() {
  return Color(17, 12, 4);
}

inline Scene cornellBox(bool withBlocks = true) {
  Scene s;
  s.sourcePath = withBlocks ? "cornell-box (in code)" : "empty cornell-box (in code)";
  auto diffuse = [](const char* name, Color albedo) {
    Material m;
    m.name = name;
    m.albedo = albedo;
    return m;
  };
  s.materials.push_back(diffuse("white", Color(0.725f, 0.71f, 0.68f)));
  s.materials.push_back(diffuse("red", Color(0.63f, 0.065f, 0.05f)));
  s.materials.push_back(diffuse("green", Color(0.14f, 0.45f, 0.091f)));
  Material light = diffuse("light", Color(0.78f));
  light.kind = &materialKind("emissive");
  light.radiance = cornellLightRadiance();
  s.materials.push_back(light);
  const uint32_t white = 0, red = 1, green = 2, lightM = 3;
  using V = Vec3;
  addQuad(s, {V(552.8f, 0, 0), V(0, 0, 0), V(0, 0, 559.2f), V(549.6f, 0, 559.2f)}, white);
  addQuad(s, {V(556, 548.8f, 0), V(556, 548.8f, 227), V(0, 548.8f, 227), V(0, 548.8f, 0)}, white);
  addQuad(s, {V(556, 548.8f, 332), V(556, 548.8f, 559.2f), V(0, 548.8f, 559.2f), V(0, 548.8f, 332)},
          white);
  addQuad(s, {V(556, 548.8f, 227), V(556, 548.8f, 332), V(343, 548.8f, 332), V(343, 548.8f, 227)},
          white);
  addQuad(s, {V(213, 548.8f, 227), V(213, 548.8f, 332), V(0, 548.8f, 332), V(0, 548.8f, 227)},
          white);
  addQuad(s, cornellLightQuad(), lightM);
  addQuad(s, {V(549.6f, 0, 559.2f), V(0, 0, 559.2f), V(0, 548.8f, 559.2f), V(556, 548.8f, 559.2f)},
          white);
  addQuad(s, {V(0, 0, 559.2f), V(0, 0, 0), V(0, 548.8f, 0), V(0, 548.8f, 559.2f)}, green);
  addQuad(s, {V(552.8f, 0, 0), V(549.6f, 0, 559.2f), V(556, 548.8f, 559.2f), V(556, 548.8f, 0)},
          red);
  if (withBlocks) {
    addQuad(s, {V(130, 165, 65), V(82, 165, 225), V(240, 165, 272), V(290, 165, 114)}, white);
    addQuad(s, {V(290, 0, 114), V(290, 165, 114), V(240, 165, 272), V(240, 0, 272)}, white);
    addQuad(s, {V(130, 0, 65), V(130, 165, 65), V(290, 165, 114), V(290, 0, 114)}, white);
    addQuad(s, {V(82, 0, 225), V(82, 165, 225), V(130, 165, 65), V(130, 0, 65)}, white);
    addQuad(s, {V(240, 0, 272), V(240, 165, 272), V(82, 165, 225), V(82, 0, 225)}, white);
    addQuad(s, {V(423, 330, 247), V(265, 330, 296), V(314, 330, 456), V(472, 330, 406)}, white);
    addQuad(s, {V(423, 0, 247), V(423, 330, 247), V(472, 330, 406), V(472, 0, 406)}, white);
    addQuad(s, {V(472, 0, 406), V(472, 330, 406), V(314, 330, 456), V(314, 0, 456)}, white);
    addQuad(s, {V(314, 0, 456), V(314, 330, 456), V(265, 330, 296), V(265, 0, 296)}, white);
    addQuad(s, {V(265, 0, 296), V(265, 330, 296), V(423, 330, 247), V(423, 0, 247)}, white);
  }
  s.finalize();
  return s;
}

}  // namespace gspm::test
