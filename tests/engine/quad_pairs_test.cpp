// The scene's one quad detector (engine/quad_pairs.hpp): which triangle pairs
// the projection gather takes as one polygon and the lookup as one chart.
#include "engine/quad_pairs.hpp"

#include <gtest/gtest.h>

#include "engine/scene_builder.hpp"
#include "engine/scene_loader.hpp"
#include "photon/render_settings_table.hpp"
#include "tests/support/test_scenes.hpp"

namespace gspm {
namespace {

Scene twoMaterials() {
  Scene s = test::sceneWithOneMaterial("a");
  s.materials.push_back(s.materials[0]);
  s.materials[1].name = "other";
  s.shapeNames.push_back("b");
  return s;
}

TEST(QuadPairs, AQuadSplitAlongItsDiagonalIsOnePair) {
  SceneBuilder b(twoMaterials());
  b.quad(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), 0, 0);
  const Scene s = b.finish();
  EXPECT_EQ(s.quadPartner, (std::vector<uint32_t>{1, 0}));
}

TEST(QuadPairs, OneSurfaceNotAcrossMaterialsOrShapesAndNeitherRuleAcrossAFold) {
  // The same square over and over: the second triangle of another material,
  // of another shape, folded out of the plane, and concave. Partners of
  // triangle 0 under each rule: {one surface, any surfaces}.
  auto pair = [](uint32_t material, uint32_t shape, glm::dvec3 fourth) {
    Scene s = twoMaterials();
    s.addTriangle(glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(1, 1, 0), 0, 0);
    s.addTriangle(glm::dvec3(0, 0, 0), glm::dvec3(1, 1, 0), fourth, material, shape);
    s.finalize();
    return std::pair{s.quadPartner[0], s.coplanarPartner[0]};
  };
  using P = std::pair<uint32_t, uint32_t>;
  EXPECT_EQ(pair(0, 0, {0, 1, 0}), P(1, 1));
  EXPECT_EQ(pair(0, 0, {0.2, 0.8, 0}), P(1, 1));  // convex, not a parallelogram
  EXPECT_EQ(pair(1, 0, {0, 1, 0}), P(0, 1));
  EXPECT_EQ(pair(0, 1, {0, 1, 0}), P(0, 1));
  EXPECT_EQ(pair(1, 1, {0, 1, 1e-3}), P(0, 0));
  EXPECT_EQ(pair(0, 0, {0, 1, 1e-3}), P(0, 0));
  EXPECT_EQ(pair(0, 0, {2, 3, 0}), P(0, 0));  // concave: R_A-R_B crosses the diagonal's line past Q
}

TEST(QuadPairs, DegenerateTrianglesArePairedWithNothing) {
  SceneBuilder b(twoMaterials());
  b.triangle(glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(2, 0, 0), 0, 0);
  b.quad(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), 0, 0);
  const Scene s = b.finish();
  EXPECT_EQ(s.quadPartner, (std::vector<uint32_t>{0, 2, 1}));
  EXPECT_EQ(s.coplanarPartner, (std::vector<uint32_t>{0, 2, 1}));
  EXPECT_FALSE(isProjectableTriangle(s, 0));
}

TEST(QuadPairs, TheCornellBoxIsQuadsAndOnlyTheGathersJoinItsLightToTheCeiling) {
  const Scene s =
      loadScene(GSPM_SOURCE_DIR "/scenes/cornell-box.json", renderSettingDescriptions());
  size_t paired = 0, lightWithCeiling = 0;
  auto isLight = [&](uint32_t t) { return s.shapeNames[s.triangleShape[t]] == "light"; };
  for (uint32_t t = 0; t < s.triangleCount(); ++t) {
    const uint32_t u = s.quadPartner[t], v = s.coplanarPartner[t];
    EXPECT_EQ(s.quadPartner[u], t);
    EXPECT_EQ(s.coplanarPartner[v], t);
    EXPECT_EQ(s.triangleMaterial[u], s.triangleMaterial[t]);
    EXPECT_EQ(s.triangleShape[u], s.triangleShape[t]);
    EXPECT_GT(glm::dot(s.faceNormal[t], s.faceNormal[v]), 0.99999f);
    paired += u != t;
    lightWithCeiling += isLight(t) != isLight(v);
  }
  // One surface: every face of the box and its blocks is a quad; the
  // ceiling has a hole for the light, so two of its triangles stay single.
  EXPECT_EQ(paired, s.triangleCount() - 2);
  // Any surfaces: the ceiling's four quads and the light are one plane
  // sharing edges, and the greedy pass in scene order pairs across them, as
  // the projection gather always has (its images depend on that grouping).
  EXPECT_GT(lightWithCeiling, 0u);
}

}  // namespace
}  // namespace gspm
