// The emitter mask on scenes/cornell-box.json against the light's rectangle
// intersected by hand: the camera (278, 273, -800) looks down +z with up +y,
// so right is -x, and the light is the ceiling's x 213..343, z 227..332 at
// y 548.8, seen at the top centre of the image.
#include "verify/emitter_mask.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/scene_loader.hpp"
#include "photon/render_settings_table.hpp"

namespace gspm {
namespace {

constexpr double kLightX0 = 213, kLightX1 = 343, kLightZ0 = 227, kLightZ1 = 332, kCeiling = 548.8;

// Where the camera ray through pixel coordinates (px, py) meets the ceiling
// plane, in world coordinates (x, z); the pinhole of engine/camera.cpp in double.
std::pair<double, double> ceilingPoint(const Scene& scene, int w, int h, double px, double py) {
  const CameraDesc& c = *scene.camera;
  const double tanHalf = std::tan(0.5 * double(c.fovYDegrees) * M_PI / 180.0);
  const double sx = (2.0 * px / w - 1.0) * tanHalf * double(w) / h;
  const double sy = (1.0 - 2.0 * py / h) * tanHalf;
  const double t = (kCeiling - c.position.y) / sy;  // direction (-sx, sy, 1): right is -x
  return {c.position.x - t * sx, c.position.z + t};
}

// +1 inside the light, -1 outside, 0 within `margin` mm of its edge (too
// close to call in float).
int lightSide(std::pair<double, double> p, double margin) {
  const auto [x, z] = p;
  const double inside =
      std::min({x - kLightX0, kLightX1 - x, z - kLightZ0, kLightZ1 - z});  // > 0 inside
  if (std::abs(inside) < margin) return 0;
  return inside > 0 ? 1 : -1;
}

class CornellBoxMask : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(CornellBoxMask, LeavesOutExactlyThePixelsWhoseCentreOrCornerSeesTheLight) {
  const Scene scene = loadScene(std::string(GSPM_SOURCE_DIR) + "/scenes/cornell-box.json",
                                renderSettingDescriptions());
  ASSERT_TRUE(scene.camera);
  ASSERT_EQ(scene.camera->position, glm::dvec3(278, 273, -800)) << "the test's camera";
  const auto [w, h] = GetParam();
  const PixelMask mask = emitterMask(scene, w, h);
  ASSERT_EQ(mask.width, w);
  ASSERT_EQ(mask.height, h);
  size_t checked = 0, centreInside = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double px = x, py = y;
      const double points[5][2] = {
          {px + 0.5, py + 0.5}, {px, py}, {px + 1.0, py}, {px, py + 1.0}, {px + 1.0, py + 1.0}};
      bool anyInside = false, anyUnsure = false;
      for (const auto& p : points) {
        const int side = lightSide(ceilingPoint(scene, w, h, p[0], p[1]), 0.05);
        anyInside = anyInside || side > 0;
        anyUnsure = anyUnsure || side == 0;
      }
      if (anyInside || !anyUnsure) {
        EXPECT_EQ(mask.at(x, y), anyInside) << "pixel (" << x << ", " << y << ")";
        ++checked;
      }
      centreInside += lightSide(ceilingPoint(scene, w, h, x + 0.5, y + 0.5), 0.0) > 0;
    }
  EXPECT_GT(checked, size_t(w) * h * 99 / 100);
  // The corners matter: the pixels along the light's edges are left out too.
  EXPECT_GT(mask.count(), centreInside);
  EXPECT_GT(centreInside, 0u);
}

INSTANTIATE_TEST_SUITE_P(Resolutions, CornellBoxMask,
                         ::testing::Values(std::pair{64, 64}, std::pair{96, 48}));

TEST(EmitterMask, LightAtTheTopCentreAndNotOnTheWalls) {
  const Scene scene = loadScene(std::string(GSPM_SOURCE_DIR) + "/scenes/cornell-box.json",
                                renderSettingDescriptions());
  const int w = 64, h = 64;
  const PixelMask mask = emitterMask(scene, w, h);
  EXPECT_TRUE(mask.at(32, 9)) << "the light, top centre";
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (mask.at(x, y)) {
        EXPECT_LT(y, h / 4) << x << ", " << y;
        EXPECT_LT(std::abs(x - w / 2), w / 8) << x << ", " << y;
      }
  // Red wall, green wall, back wall, floor, ceiling beside the light.
  for (auto [x, y] : {std::pair{3, 32}, {60, 32}, {32, 32}, {32, 60}, {10, 3}})
    EXPECT_FALSE(mask.at(x, y)) << x << ", " << y;
  EXPECT_LT(mask.count(), size_t(w) * h / 20);
}

}  // namespace
}  // namespace gspm
