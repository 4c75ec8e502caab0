// Scenes built in code for tests: a closed furnace box, random triangle soups.
#pragma once

#include <cmath>

#include "engine/integrator.hpp"
#include "engine/rng.hpp"
#include "engine/scene.hpp"

namespace gspm::test {

// Quad a-b-c-d as two triangles (a, b, c), (a, c, d); normal by the right-hand rule.
inline void addQuad(Scene& s, Vec3 a, Vec3 b, Vec3 c, Vec3 d, uint32_t material,
                    uint32_t shape = 0) {
  s.addTriangle(a, b, c, material, shape);
  s.addTriangle(a, c, d, material, shape);
}

// Axis-aligned box [lo, hi] with every face's normal pointing inward.
inline void addInwardBox(Scene& s, Vec3 lo, Vec3 hi, uint32_t material) {
  const Vec3 p[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z},
                     {lo.x, hi.y, lo.z}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z},
                     {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  addQuad(s, p[0], p[1], p[2], p[3], material);  // z = lo, normal +z
  addQuad(s, p[5], p[4], p[7], p[6], material);  // z = hi, normal -z
  addQuad(s, p[4], p[0], p[3], p[7], material);  // x = lo, normal +x
  addQuad(s, p[1], p[5], p[6], p[2], material);  // x = hi, normal -x
  addQuad(s, p[4], p[5], p[1], p[0], material);  // y = lo, normal +y
  addQuad(s, p[3], p[2], p[6], p[7], material);  // y = hi, normal -y
}

// The green radiance seen from `p`, averaged over n uniformly random
// directions (fixed streams: the same directions and paths every call), as
// a furnace test reads an integrator.
inline double meanRadianceAround(const Integrator& integrator, Vec3 p, int n) {
  Rng dirs(1, RngDomain::Test, 0);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const float z = 2.0f * dirs.uniform() - 1.0f, phi = 2.0f * kPi * dirs.uniform();
    const float r = std::sqrt(1.0f - z * z);
    Rng rng(2, RngDomain::Pixel, uint64_t(i));
    sum +=
        double(integrator.radiance(Ray{p, Vec3(r * std::cos(phi), r * std::sin(phi), z)}, rng).g);
  }
  return sum / n;
}

// The furnace: a closed box whose every wall emits Le and reflects albedo a.
// Radiance everywhere inside is Le / (1 - a).
inline Scene makeFurnaceBox(float albedo, float Le, float size = 1.0f) {
  Scene s;
  Material m;
  m.name = "furnace";
  m.kind = &materialKind("emissive");
  m.albedo = Color(albedo);
  m.radiance = Color(Le);
  s.materials.push_back(m);
  s.shapeNames.push_back("box");
  addInwardBox(s, Vec3(0.0f), Vec3(size), 0);
  CameraDesc cam;
  cam.position = Vec3(0.5f * size);
  cam.lookAt = Vec3(0.5f * size, 0.5f * size, size);
  cam.fovYDegrees = 60.0f;
  cam.width = cam.height = 16;
  s.camera = cam;
  s.finalize();
  return s;
}

// An empty scene with one grey diffuse material (0) and one shape name (0).
inline Scene sceneWithOneMaterial(const char* shapeName) {
  Scene s;
  Material m;
  m.name = "grey";
  m.albedo = Color(0.5f);
  s.materials.push_back(m);
  s.shapeNames.push_back(shapeName);
  return s;
}

// `count` random triangles in the unit cube, one diffuse material.
inline Scene makeTriangleSoup(int count, uint64_t seed) {
  Scene s = sceneWithOneMaterial("soup");
  Rng rng(seed, RngDomain::Test, 0);
  auto point = [&] { return Vec3(rng.uniform(), rng.uniform(), rng.uniform()); };
  for (int i = 0; i < count; ++i) {
    const Vec3 c = point();
    const float r = 0.05f + 0.1f * rng.uniform();
    auto near = [&] { return c + r * (2.0f * point() - Vec3(1.0f)); };
    s.addTriangle(near(), near(), near(), 0, 0);
  }
  s.finalize();
  return s;
}

}  // namespace gspm::test
