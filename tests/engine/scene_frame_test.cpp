// The scene frame (world = origin + scale * local): ordinary scenes keep their
// coordinates, far ones get a nearby origin, extreme sizes a power-of-two
// scale, and the mapping back to the world is exact.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/scene.hpp"

namespace gspm {
namespace {

TEST(SceneFrame, OrdinaryScenesKeepTheirCoordinates) {
  for (const auto& [lo, hi] : {std::pair{glm::dvec3(0), glm::dvec3(556, 549, 560)},
                               std::pair{glm::dvec3(-1), glm::dvec3(1)},
                               std::pair{glm::dvec3(0, 0, 0), glm::dvec3(1e-4, 1e-4, 1e-4)},
                               std::pair{glm::dvec3(0), glm::dvec3(5.6e8)}})
    EXPECT_TRUE(SceneFrame::around(lo, hi).identity()) << hi.x;
  EXPECT_TRUE(SceneFrame::around(glm::dvec3(0), glm::dvec3(0)).identity());  // a point
}

TEST(SceneFrame, FarScenesGetANearbyOrigin) {
  const glm::dvec3 lo(1e6), hi = lo + glm::dvec3(556, 549, 560);
  const SceneFrame f = SceneFrame::around(lo, hi);
  EXPECT_EQ(f.scale, 1.0);
  const double diagonal = glm::length(hi - lo);
  for (int k = 0; k < 3; ++k) {
    // a multiple of the grid 2^(floor(log2 diagonal) + 3), within a grid step of the centre
    const double grid = std::ldexp(1.0, std::ilogb(diagonal) + 3);
    EXPECT_EQ(std::fmod(f.origin[k], grid), 0.0);
    EXPECT_LE(std::fabs(0.5 * (lo[k] + hi[k]) - f.origin[k]), 0.5 * grid);
    EXPECT_LE(std::fabs(hi[k] - f.origin[k]), 5.0 * diagonal);
  }
  // Corners on float's grid near 1e6 (0.0625) keep finer positions locally.
  const glm::dvec3 p = lo + glm::dvec3(0.3, 0.01, 0.123);
  EXPECT_LT(glm::length(f.toWorld(f.toLocal(p)) - p), 1e-4);
}

TEST(SceneFrame, ExtremeSizesArePowerOfTwoScaled) {
  for (double size : {1e30, 1e12, 1e-12, 1e-30}) {
    const SceneFrame f = SceneFrame::around(glm::dvec3(0), glm::dvec3(size));
    int e = 0;
    EXPECT_EQ(std::frexp(f.scale, &e), 0.5) << size;  // a power of two
    // Large ones down to 2^29..2^30 (products of three coordinates stay in
    // float's range, and small parts beside them stay above its normal
    // range), tiny ones up to 0.5..1.
    const double local = std::sqrt(3.0) * size / f.scale;
    const double lo = size > 1.0 ? std::ldexp(1.0, 29) : 0.5;
    EXPECT_GE(local, lo) << size;
    EXPECT_LT(local, 2.0 * lo) << size;
    // Exact both ways for a float local point.
    const Vec3 q(0.25f, -0.375f, 0.1f);
    EXPECT_EQ(f.toLocal(f.toWorld(q)), q) << size;
  }
}

TEST(SceneFrame, FinalizeStoresLocalCoordinates) {
  Scene s;
  s.materials.push_back(Material{});
  const glm::dvec3 base(1e7, -3e7, 2e7);
  s.addTriangle(base, base + glm::dvec3(1, 0, 0), base + glm::dvec3(0, 1, 0.25), 0, 0);
  s.finalize();
  EXPECT_FALSE(s.frame.identity());
  EXPECT_EQ(s.frame.toWorld(s.vertex(0, 2)), base + glm::dvec3(0, 1, 0.25));  // exact
  EXPECT_LT(glm::length(s.bounds.hi), 10.0f);
  // More triangles after finalize(): the frame is chosen again for all.
  s.addTriangle(glm::dvec3(0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), 0, 0);
  s.finalize();
  EXPECT_EQ(s.frame.toWorld(s.vertex(0, 1)), base + glm::dvec3(1, 0, 0));
  EXPECT_EQ(s.frame.toWorld(s.vertex(1, 1)), glm::dvec3(1, 0, 0));
}

}  // namespace
}  // namespace gspm
