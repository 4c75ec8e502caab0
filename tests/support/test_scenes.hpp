// Scenes built in code for tests, all through engine/scene_builder.hpp: a
// closed furnace box, closed boxes with and without a light, a Cornell-like
// room, random triangle soups; and a scene together with its BVH and light
// sampler.
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <string_view>

#include "engine/camera.hpp"
#include "engine/embree_scene.hpp"
#include "engine/integrator.hpp"
#include "engine/light_sampler.hpp"
#include "engine/path_tracer.hpp"
#include "engine/renderer.hpp"
#include "engine/rng.hpp"
#include "engine/scene.hpp"
#include "engine/scene_builder.hpp"

namespace gspm::test {

// The corners of the box [lo, hi]: 0-3 around its face z = lo (from lo,
// counter-clockwise seen from +z), 4-7 the same at z = hi.
inline std::array<Vec3, 8> boxCorners(Vec3 lo, Vec3 hi) {
  return {{{lo.x, lo.y, lo.z},
           {hi.x, lo.y, lo.z},
           {hi.x, hi.y, lo.z},
           {lo.x, hi.y, lo.z},
           {lo.x, lo.y, hi.z},
           {hi.x, lo.y, hi.z},
           {hi.x, hi.y, hi.z},
           {lo.x, hi.y, hi.z}}};
}

enum class Facing { Inward, Outward };

// The six faces of the box [lo, hi], -x, +x, -y, +y, -z, +z, face i of
// materials[i] and a shape of its own, their normals pointing inward (a
// room seen from inside) or outward (a mirror or glass object).
inline void addBox(SceneBuilder& b, Vec3 lo, Vec3 hi, const std::array<uint32_t, 6>& materials,
                   Facing facing) {
  // Corners of each face (boxCorners), wound so that its normal points inward.
  static constexpr int kInward[6][4] = {{0, 3, 7, 4}, {1, 5, 6, 2}, {0, 4, 5, 1},
                                        {3, 2, 6, 7}, {0, 1, 2, 3}, {4, 7, 6, 5}};
  const std::array<Vec3, 8> p = boxCorners(lo, hi);
  for (int i = 0; i < 6; ++i) {
    const int* f = kInward[i];
    if (facing == Facing::Inward)
      b.quad(p[f[0]], p[f[1]], p[f[2]], p[f[3]], materials[i]);
    else  // the same corners the other way round
      b.quad(p[f[0]], p[f[3]], p[f[2]], p[f[1]], materials[i]);
  }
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
// Radiance everywhere inside is Le / (1 - a). One shape, and its own
// diagonals and order of faces (not addBox's): the furnace tests' numbers
// come from these triangles.
inline Scene makeFurnaceBox(float albedo, float Le, float size = 1.0f) {
  SceneBuilder b;
  const uint32_t m = b.material("furnace", "emissive", Color(albedo), Color(Le));
  const uint32_t box = b.shape("box");
  const std::array<Vec3, 8> p = boxCorners(Vec3(0.0f), Vec3(size));
  b.quad(p[0], p[1], p[2], p[3], m, box);  // z = lo, normal +z
  b.quad(p[5], p[4], p[7], p[6], m, box);  // z = hi, normal -z
  b.quad(p[4], p[0], p[3], p[7], m, box);  // x = lo, normal +x
  b.quad(p[1], p[5], p[6], p[2], m, box);  // x = hi, normal -x
  b.quad(p[4], p[5], p[1], p[0], m, box);  // y = lo, normal +y
  b.quad(p[3], p[2], p[6], p[7], m, box);  // y = hi, normal -y
  CameraDesc cam;
  cam.position = Vec3(0.5f * size);
  cam.lookAt = Vec3(0.5f * size, 0.5f * size, size);
  cam.fovYDegrees = 60.0f;
  cam.width = cam.height = 16;
  b.scene().camera = cam;
  return b.finish();
}

// An empty scene with one grey diffuse material (0) and one shape (0).
inline Scene sceneWithOneMaterial(const char* shapeName) {
  SceneBuilder b;
  b.material("grey", "diffuse", Color(0.5f));
  b.shape(shapeName);
  return std::move(b.scene());
}

// `count` random triangles in the unit cube, one diffuse material.
inline Scene makeTriangleSoup(int count, uint64_t seed) {
  SceneBuilder b(sceneWithOneMaterial("soup"));
  Rng rng(seed, RngDomain::Test, 0);
  auto point = [&] { return Vec3(rng.uniform(), rng.uniform(), rng.uniform()); };
  for (int i = 0; i < count; ++i) {
    const Vec3 c = point();
    const float r = 0.05f + 0.1f * rng.uniform();
    auto near = [&] { return c + r * (2.0f * point() - Vec3(1.0f)); };
    b.triangle(near(), near(), near(), 0, 0);
  }
  return b.finish();
}

// Closed unit box, seen from inside, every wall of one material; no light.
inline Scene closedBox(std::string_view kind, Color albedo) {
  SceneBuilder b;
  const uint32_t m = b.material("", kind, albedo);
  addBox(b, Vec3(0.0f), Vec3(1.0f), {m, m, m, m, m, m}, Facing::Inward);
  return b.finish();
}

// Closed unit box, every surface of albedo `albedo` (the light too), with a
// downward-facing square light of side `lightSize` just under the ceiling.
inline Scene closedBoxWithLight(Color albedo, Color lightRadiance, float lightSize = 0.3f) {
  SceneBuilder b;
  const uint32_t wall = b.material("", "diffuse", albedo);
  const uint32_t light = b.material("", "emissive", albedo, lightRadiance);
  addBox(b, Vec3(0.0f), Vec3(1.0f), {wall, wall, wall, wall, wall, wall}, Facing::Inward);
  const float h = 0.5f * lightSize, y = 0.999f;
  b.quad(Vec3(0.5f - h, y, 0.5f - h), Vec3(0.5f + h, y, 0.5f - h), Vec3(0.5f + h, y, 0.5f + h),
         Vec3(0.5f - h, y, 0.5f + h), light);  // normal -y
  return b.finish();
}

// A Cornell-like room (red and green side walls, a ceiling light), optionally
// with a glass cube and a mirror cube standing on the floor.
inline Scene cornellRoom(bool specularObjects) {
  SceneBuilder b;
  const uint32_t white = b.material("", "diffuse", Color(0.75f));
  const uint32_t red = b.material("", "diffuse", Color(0.65f, 0.06f, 0.05f));
  const uint32_t green = b.material("", "diffuse", Color(0.12f, 0.45f, 0.09f));
  const uint32_t light = b.material("", "emissive", Color(0.78f), Color(17.0f, 12.0f, 4.0f));
  addBox(b, Vec3(0.0f), Vec3(1.0f), {red, green, white, white, white, white}, Facing::Inward);
  b.quad(Vec3(0.38f, 0.999f, 0.38f), Vec3(0.62f, 0.999f, 0.38f), Vec3(0.62f, 0.999f, 0.62f),
         Vec3(0.38f, 0.999f, 0.62f), light);  // normal -y
  uint32_t first = white, second = white;
  if (specularObjects) {
    first = b.material("", "dielectric", Color(1.0f), Color(0.0f), 1.5f);
    second = b.material("", "mirror", Color(0.95f));
  }
  addBox(b, {0.15f, 0.001f, 0.2f}, {0.4f, 0.3f, 0.45f}, {first, first, first, first, first, first},
         Facing::Outward);
  addBox(b, {0.6f, 0.001f, 0.55f}, {0.85f, 0.5f, 0.8f},
         {second, second, second, second, second, second}, Facing::Outward);
  return b.finish();
}

// cornellRoom(false) seen from just inside its z = 0 wall, toward the point
// (0.5, lookAtY, 1) of the far one, 70 degrees high, `size` pixels square.
inline Scene cornellRoomFromFront(double lookAtY, int size) {
  Scene s = cornellRoom(false);
  CameraDesc cam;
  cam.position = glm::dvec3(0.5, 0.5, 0.02);
  cam.lookAt = glm::dvec3(0.5, lookAtY, 1.0);
  cam.fovYDegrees = 70.0f;
  cam.width = cam.height = size;
  s.camera = cam;
  return s;
}

// How renderPath renders: the image size, spp, path length, seed, and the
// threads of the BVH build and of the render (0: all cores).
struct PathRender {
  int width = 16, height = 16, spp = 16, maxDepth = 64, threads = 1;
  uint64_t seed = 0;
  // The tests' bounds were set with MIS (the path tracer's default then).
  DirectLightMode directLight = DirectLightMode::Mis;
};

// The reference path tracer's image of `scene` (its BVH and light sampler
// built here), no progress bar.
inline RenderResult renderPath(const Scene& scene, const PathRender& r) {
  const EmbreeScene embree(scene, r.threads);
  const LightSampler lights(scene);
  PathTracer pt(scene, embree, lights, r.maxDepth, r.directLight);
  RenderOptions opt;
  opt.spp = r.spp;
  opt.threads = r.threads;
  opt.seed = r.seed;
  opt.quiet = true;
  return renderImage(Camera(scene, r.width, r.height), pt, opt);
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
