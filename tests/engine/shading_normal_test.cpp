// Shading normals: interpolated from the mesh's, turned with the surface by
// transforms, used for the cosines and mirror directions only, and never
// letting light through a surface whatever they say.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "engine/bsdf.hpp"
#include "engine/camera.hpp"
#include "engine/direct_light.hpp"
#include "engine/path_tracer.hpp"
#include "engine/renderer.hpp"
#include "engine/scene_loader.hpp"
#include "tests/support/test_scenes.hpp"

namespace gspm {
namespace {

const Vec3 kUp(0.0f, 1.0f, 0.0f);

Material diffuse(float albedo) {
  Material m;
  m.name = "grey";
  m.albedo = Color(albedo);
  return m;
}

Material light(float radiance) {
  Material m;
  m.name = "light";
  m.kind = &materialKind("emissive");
  m.radiance = Color(radiance);
  return m;
}

glm::mat3 normals(Vec3 a, Vec3 b, Vec3 c) {
  return glm::mat3(glm::normalize(a), glm::normalize(b), glm::normalize(c));
}

Scene::Corners withNormals(const glm::mat3& n) {
  Scene::Corners c;
  c.normals = n;
  return c;
}

TEST(ShadingNormal, InterpolatesTheCornersAndFallsBackToTheFaceNormal) {
  Scene s = test::sceneWithOneMaterial("t");
  // In y = 0 with face normal +y (a, b, c counter-clockwise seen from above).
  const glm::dvec3 a(0, 0, 0), b(0, 0, 1), c(1, 0, 0);
  const glm::mat3 n = normals({0, 1, 0}, {1, 1, 0}, {0, 1, 1});
  s.addTriangle(a, b, c, withNormals(n), 0, 0);
  s.addTriangle(a, b, c, 0, 0);  // no normals
  s.finalize();
  ASSERT_EQ(s.cornerNormal.size(), 6u);
  const float b1 = 0.2f, b2 = 0.5f;
  const Vec3 expected = glm::normalize(0.3f * n[0] + b1 * n[1] + b2 * n[2]);
  const Vec3 got = s.shadingNormal(0, b1, b2);
  EXPECT_NEAR(glm::length(got - expected), 0.0f, 1e-6f);
  EXPECT_EQ(s.shadingNormal(1, b1, b2), s.faceNormal[1]);
  EXPECT_EQ(s.faceNormal[0], kUp);
}

TEST(ShadingNormal, SurfaceHitTurnsItToTheSideSeen) {
  Scene s = test::sceneWithOneMaterial("t");
  s.addTriangle({0, 0, 0}, {0, 0, 1}, {1, 0, 0},
                withNormals(normals({1, 1, 0}, {1, 1, 0}, {1, 1, 0})), 0, 0);
  s.finalize();
  const EmbreeScene embree(s, 1);
  for (const float dy : {-1.0f, 1.0f}) {
    const Ray ray{Vec3(0.25f, -dy, 0.25f), Vec3(0.0f, dy, 0.0f)};
    const RayHit hit = embree.intersect(ray);
    ASSERT_TRUE(hit.hit());
    const SurfaceHit h = makeSurfaceHit(s, ray, hit);
    EXPECT_EQ(h.n, -dy * kUp);
    EXPECT_NEAR(glm::length(h.ns - glm::normalize(-dy * Vec3(1, 1, 0))), 0.0f, 1e-6f);
  }
}

// A floor triangle in y = 0 (normal +y) and a small light at `lightY`
// (facing the floor's plane) off to +x; the point on the floor's long edge,
// so a shadow ray that dives below the floor passes beside it, not through it.
struct FloorAndLight {
  Scene scene;
  SurfaceHit hit;
  explicit FloorAndLight(float lightY) {
    scene.materials = {diffuse(0.5f), light(10.0f)};
    scene.shapeNames = {"floor", "light"};
    scene.addTriangle({0, 0, 0}, {0, 0, 1}, {1, 0, 0}, 0, 0);
    const double y = lightY;
    const glm::dvec3 p0(3, y, 0.4), p1(3.2, y, 0.4), p2(3.2, y, 0.6), p3(3, y, 0.6);
    if (lightY < 0) {  // facing up
      scene.addTriangle(p0, p2, p1, 1, 1);
      scene.addTriangle(p0, p3, p2, 1, 1);
    } else {  // facing down
      scene.addTriangle(p0, p1, p2, 1, 1);
      scene.addTriangle(p0, p2, p3, 1, 1);
    }
    scene.finalize();
    hit.p = Vec3(0.5f, 0.0f, 0.5f);
    hit.n = kUp;
    hit.wo = kUp;
    hit.triangle = 0;
    hit.offset = scene.surfaceOffset(0);
    hit.material = &scene.materials[0];
  }
};

TEST(ShadingNormalGuards, NoDirectLightFromBelowTheGeometricSurface) {
  FloorAndLight below(-1.0f);
  EXPECT_GT(below.scene.faceNormal[1].y, 0.0f) << "the light faces up, toward the floor's back";
  const EmbreeScene embree(below.scene, 1);
  const LightSampler lights(below.scene);
  const float eps = below.hit.offset;
  // Tilted toward the light below the floor: it "sees" it at cos > 0.
  below.hit.ns = glm::normalize(Vec3(1.0f, 0.3f, 0.0f));
  int unoccluded = 0;
  for (int i = 0; i < 64; ++i) {
    const float u1 = (i % 8 + 0.5f) / 8.0f, u2 = (i / 8 + 0.5f) / 8.0f;
    const LightSample ls = lights.sample(0.5f, u1, u2);
    const Vec3 origin = below.hit.p + eps * below.hit.n;
    const Vec3 wi = glm::normalize(ls.p - origin);
    ASSERT_GT(glm::dot(below.hit.ns, wi), 0.0f);
    ASSERT_LT(glm::dot(below.hit.n, wi), 0.0f);
    // Only the guard stops it: the shadow ray passes beside the floor.
    unoccluded += !embree.occluded(Ray{origin, wi, 0.0f, 0.999f * glm::length(ls.p - origin)});
    EXPECT_EQ(directLight(embree, lights, below.hit, 0.5f, u1, u2), Color(0.0f));
  }
  EXPECT_EQ(unoccluded, 64);
}

TEST(ShadingNormalGuards, DirectLightTakesTheShadingNormalsCosine) {
  FloorAndLight above(1.0f);
  const EmbreeScene embree(above.scene, 1);
  const LightSampler lights(above.scene);
  const Color flat = directLight(embree, lights, above.hit, 0.5f, 0.3f, 0.6f);
  ASSERT_GT(flat.g, 0.0f);
  const LightSample ls = lights.sample(0.5f, 0.3f, 0.6f);
  const Vec3 wi = glm::normalize(ls.p - above.hit.p);
  for (const Vec3 tilt : {Vec3(1, 1, 0), Vec3(-1, 2, 0), Vec3(0, 1, 1)}) {
    above.hit.ns = glm::normalize(tilt);
    const Color smooth = directLight(embree, lights, above.hit, 0.5f, 0.3f, 0.6f);
    const float ratio = std::max(0.0f, glm::dot(above.hit.ns, wi)) / glm::dot(above.hit.n, wi);
    EXPECT_NEAR(smooth.g, flat.g * ratio, 1e-5f * flat.g) << tilt.x << " " << tilt.y;
  }
}

TEST(ShadingNormalGuards, DiffuseAndMirrorDirectionsNeverGoBelowTheGeometricSurface) {
  const Material grey = diffuse(0.5f);
  Material mirror;
  mirror.kind = &materialKind("mirror");
  mirror.albedo = Color(1.0f);
  Rng rng(1, RngDomain::Test, 0);
  int diffuseValid = 0, diffuseTotal = 0;
  for (int i = 0; i < 4000; ++i) {
    SurfaceHit s;
    s.n = kUp;
    s.ns = glm::normalize(Vec3(2.0f * rng.uniform() - 1.0f, 0.2f, 2.0f * rng.uniform() - 1.0f));
    s.wo = glm::normalize(cosineHemisphere(rng.uniform(), rng.uniform()));
    s.wo = Vec3(s.wo.x, s.wo.z, s.wo.y);  // z-up to y-up
    s.material = &grey;
    const BsdfSample d = sampleBsdf(s, rng);
    ++diffuseTotal;
    if (d.valid) {
      ++diffuseValid;
      ASSERT_GT(glm::dot(d.wi, s.n), 0.0f);
    }
    s.material = &mirror;
    const BsdfSample m = sampleBsdf(s, rng);
    ASSERT_TRUE(m.valid);
    ASSERT_GT(glm::dot(m.wi, s.n), 0.0f) << "a mirror reflects above its surface";
  }
  // The tilt puts a real part of the cosine lobe below the surface: refused, not bent.
  EXPECT_GT(diffuseValid, diffuseTotal / 4);
  EXPECT_LT(diffuseValid, diffuseTotal);
}

// A closed box, light outside: whatever the walls' shading normals, no light gets in.
TEST(ShadingNormalGuards, ABoxWithWildNormalsStaysDarkWithALightOutside) {
  Scene s;
  s.materials = {diffuse(0.8f), light(100.0f)};
  s.shapeNames = {"box", "light"};
  const Scene inward = test::makeFurnaceBox(0.8f, 0.0f);  // only its walls' triangles are read
  Rng rng(2, RngDomain::Test, 1);
  for (uint32_t t = 0; t < inward.triangleCount(); ++t) {
    glm::mat3 n;
    for (int k = 0; k < 3; ++k) {
      const Vec3 random(2.0f * rng.uniform() - 1.0f, 2.0f * rng.uniform() - 1.0f,
                        2.0f * rng.uniform() - 1.0f);
      n[k] = glm::normalize(inward.faceNormal[t] + 3.0f * random);
    }
    s.addTriangle(glm::dvec3(inward.vertex(t, 0)), glm::dvec3(inward.vertex(t, 1)),
                  glm::dvec3(inward.vertex(t, 2)), withNormals(n), 0, 0);
  }
  // A light above the box, facing down onto its lid and a floor around it,
  // where a ray that leaked out through a wall would find light.
  s.addTriangle({-3, 3, -3}, {4, 3, -3}, {4, 3, 4}, 1, 1);
  s.addTriangle({-3, 3, -3}, {4, 3, 4}, {-3, 3, 4}, 1, 1);
  s.addTriangle({-5, -0.5, -5}, {-5, -0.5, 6}, {6, -0.5, 6}, 0, 0);
  s.addTriangle({-5, -0.5, -5}, {6, -0.5, 6}, {6, -0.5, -5}, 0, 0);
  CameraDesc cam;
  cam.position = {0.5, 0.5, 0.5};
  cam.lookAt = {0.5, 1.0, 0.6};
  cam.fovYDegrees = 90.0f;
  cam.width = cam.height = 16;
  s.camera = cam;
  s.finalize();
  const RenderResult r = test::renderPath(s, {.spp = 16, .maxDepth = 64});
  for (const Color& c : r.image.pixels) ASSERT_EQ(c, Color(0.0f));
}

TEST(ShadingNormal, ObjNormalsTurnWithANonUniformScaleAndAMirror) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("gspm-shading-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // Triangle in y = 0, normal +y; its vertex normals lean to +x by 45 degrees.
  std::ofstream(dir / "lean.obj") << "v 0 0 0\nv 0 0 1\nv 1 0 0\nvn 1 1 0\nf 1//1 2//1 3//1\n";
  const std::string scene = R"({"camera": {"position": [0, 5, 0.1], "look_at": [0, 0, 0]},
    "materials": {"w": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
    "shapes": [{"type": "mesh", "file": "lean.obj", "material": "w",
                "transform": {"scale": [-2, 1, 1]}}]})";
  const Scene s = parseScene(scene, "scene.json", dir.string(), engineSettingDescriptions());
  // Inverse transpose of diag(-2, 1, 1) on (1, 1, 0): (-1/2, 1, 0).
  const Vec3 expected = glm::normalize(Vec3(-0.5f, 1.0f, 0.0f));
  EXPECT_NEAR(glm::length(s.shadingNormal(0, 0.2f, 0.2f) - expected), 0.0f, 1e-6f);
  EXPECT_NEAR(s.faceNormal[0].y, 1.0f, 1e-6f) << "the mirror keeps the face's side";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gspm
