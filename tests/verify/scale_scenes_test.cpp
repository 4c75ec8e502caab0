// The generated scenes of `gspm bench gather`: the sphere has the triangle
// count the bench reports and faces outward; the files --write-scenes writes
// load into the very scene the bench times; the boxes of the occlusion scene
// stay off the walls and out of the blocks.
#include "verify/scale_scenes.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "engine/scene_loader.hpp"
#include "photon/render_settings_table.hpp"

namespace gspm {
namespace {

namespace fs = std::filesystem;

const std::string kCornell = std::string(GSPM_SOURCE_DIR) + "/scenes/cornell-box.json";

TEST(ScaleScenes, SphereSceneHasTheReportedTriangleCount) {
  const size_t cornell = loadScene(kCornell, renderSettingDescriptions()).triangleCount();
  for (const auto& [name, reported] :
       {std::pair{"sphere-1k", "= 960 triangles"}, std::pair{"sphere-10k", "= 10,000 triangles"}}) {
    const ScaleSceneSpec& spec = scaleSceneSpec(name);
    const ScaleScene s = makeScaleScene(spec, kCornell);
    const size_t expected = uvSphereTriangleCount(spec.slices, spec.stacks);
    EXPECT_EQ(s.meshTriangles, expected) << name;
    EXPECT_EQ(s.scene.triangleCount(), cornell + expected) << name;
    EXPECT_NE(s.description.find(reported), std::string::npos) << s.description;
  }
  EXPECT_EQ(uvSphereTriangleCount(32, 16), 960u);
}

TEST(ScaleScenes, SphereCountsAreNearTheirNames) {
  for (const auto& [name, target] : {std::pair{"sphere-1k", 1e3}, std::pair{"sphere-10k", 1e4},
                                     std::pair{"sphere-100k", 1e5}, std::pair{"sphere-1m", 1e6}}) {
    const ScaleSceneSpec& spec = scaleSceneSpec(name);
    const double n = double(uvSphereTriangleCount(spec.slices, spec.stacks));
    EXPECT_NEAR(n / target, 1.0, 0.05) << name;
  }
}

TEST(ScaleScenes, SphereFacesOutwardAndLiesOnItsRadius) {
  const Vec3 c(278.0f, 120.0f, 150.0f);
  const GeneratedMesh m = uvSphere(c, 100.0f, 32, 16);
  ASSERT_EQ(m.faces.size(), 960u);
  for (const Vec3& v : m.vertices) EXPECT_NEAR(glm::length(v - c), 100.0f, 1e-3f);
  for (const glm::uvec3& f : m.faces) {
    const Vec3 a = m.vertices[f.x], b = m.vertices[f.y], d = m.vertices[f.z];
    const Vec3 n = glm::cross(b - a, d - a);
    EXPECT_GT(glm::length(n), 0.0f) << "degenerate face";
    EXPECT_GT(glm::dot(n, (a + b + d) / 3.0f - c), 0.0f) << "inward face";
  }
}

TEST(ScaleScenes, WrittenFilesLoadIntoTheSameScene) {
  const fs::path dir = fs::temp_directory_path() / ("gspm-scale-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* name : {"cornell", "sphere-1k", "occlusion"}) {
    const ScaleSceneSpec& spec = scaleSceneSpec(name);
    const std::vector<std::string> files = writeScaleScene(spec, kCornell, dir.string());
    ASSERT_FALSE(files.empty());
    const Scene loaded =
        loadScene((dir / (std::string(name) + ".json")).string(), renderSettingDescriptions());
    const ScaleScene made = makeScaleScene(spec, kCornell);
    ASSERT_EQ(loaded.triangleCount(), made.scene.triangleCount()) << name;
    for (uint32_t t = 0; t < loaded.triangleCount(); ++t) {
      for (int k = 0; k < 3; ++k)
        ASSERT_EQ(loaded.vertex(t, k), made.scene.vertex(t, k)) << name << " triangle " << t;
      ASSERT_EQ(loaded.triangleMaterial[t], made.scene.triangleMaterial[t]) << name;
    }
  }
  fs::remove_all(dir);
}

TEST(ScaleScenes, OcclusionBoxesStayInsideTheRoomAndOutOfTheBlocks) {
  const Scene cornell = loadScene(kCornell, renderSettingDescriptions());
  const ScaleScene s = makeScaleScene(scaleSceneSpec("occlusion"), kCornell);
  EXPECT_EQ(s.meshTriangles % 12, 0u);
  EXPECT_GE(s.meshTriangles / 12, 2000u) << "a few thousand boxes";
  EXPECT_LE(s.meshTriangles / 12, 5000u);
  // Every box vertex strictly inside the room (the slanted left wall is at
  // x >= 549.6) and outside both blocks' bounds.
  Bounds shortBlock, tallBlock;
  for (uint32_t t = 0; t < cornell.triangleCount(); ++t) {
    const std::string& shape = cornell.shapeNames[cornell.triangleShape[t]];
    for (int k = 0; k < 3; ++k) {
      if (shape.rfind("short-block", 0) == 0) shortBlock.extend(cornell.vertex(t, k));
      if (shape.rfind("tall-block", 0) == 0) tallBlock.extend(cornell.vertex(t, k));
    }
  }
  ASSERT_FALSE(shortBlock.empty());
  ASSERT_FALSE(tallBlock.empty());
  auto inside = [](const Bounds& b, const Vec3& p) {
    return p.x >= b.lo.x && p.x <= b.hi.x && p.y >= b.lo.y && p.y <= b.hi.y && p.z >= b.lo.z &&
           p.z <= b.hi.z;
  };
  for (uint32_t t = uint32_t(cornell.triangleCount()); t < s.scene.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = Vec3(s.scene.frame.toWorld(s.scene.vertex(t, k)));
      ASSERT_TRUE(p.x > 0.0f && p.x < 549.6f && p.y > 0.0f && p.y < 548.8f && p.z > 0.0f &&
                  p.z < 559.2f)
          << p.x << " " << p.y << " " << p.z;
      ASSERT_FALSE(inside(shortBlock, p) || inside(tallBlock, p))
          << p.x << " " << p.y << " " << p.z;
    }
}

TEST(ScaleScenes, UnknownNameListsTheNames) {
  try {
    scaleSceneSpec("sphere-2k");
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("sphere-100k"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gspm
