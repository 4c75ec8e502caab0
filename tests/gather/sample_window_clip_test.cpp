// Clipping to the sample window's frustum: snapped vertices inside the
// window, nothing lost at the border, no NaN for grazing or horizon-touching
// triangles in float.
#include "gather/sample_window_clip.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/rng.hpp"

namespace gspm {
namespace {

template <typename Real>
void expectInsideWindow(const glm::vec<3, Real>* poly, int n, Real wide, const char* what) {
  for (int k = 0; k < n; ++k) {
    const auto& p = poly[k];
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << what;
    ASSERT_GE(p.z, Real(0)) << what;
    if (p.z > Real(0)) {
      const Real u = p.x / p.z, v = p.y / p.z;
      EXPECT_LE(std::abs(u), wide * (Real(1) + Real(2) * std::numeric_limits<Real>::epsilon()))
          << what;
      EXPECT_LE(std::abs(v), wide * (Real(1) + Real(2) * std::numeric_limits<Real>::epsilon()))
          << what;
    }
  }
}

TEST(SampleWindowClip, RandomTrianglesStayInsideAndSnap) {
  Rng rng(2, RngDomain::Test, 0);
  const float wide = widenedWindow(22.627417f);
  int clippedCount = 0;
  for (int i = 0; i < 20000; ++i) {
    glm::vec3 tri[3];
    for (auto& p : tri)
      p = glm::vec3(rng.uniform() * 200 - 100, rng.uniform() * 200 - 100, rng.uniform() * 20 - 5);
    glm::vec3 out[kMaxClippedVertices];
    const int n = clipToSampleWindow(tri, 3, wide, out);
    ASSERT_TRUE(n == 0 || (n >= 3 && n <= kMaxClippedVertices));
    expectInsideWindow(out, n, wide, "random");
    clippedCount += n > 0;
  }
  EXPECT_GT(clippedCount, 1000);
}

TEST(SampleWindowClip, SnappedVerticesLieOnThePlanes) {
  const float wide = widenedWindow(8 / std::sqrt(2.0f));
  // A big triangle around the apex: clipped by all four planes.
  const glm::vec3 tri[3] = {{-1000, -1000, 1}, {1000, -1000, 1}, {0, 3000, 1}};
  glm::vec3 out[kMaxClippedVertices];
  const int n = clipToSampleWindow(tri, 3, wide, out);
  ASSERT_GE(n, 4);
  for (int k = 0; k < n; ++k) {
    const float u = out[k].x / out[k].z, v = out[k].y / out[k].z;
    const bool onX = std::abs(std::abs(u) - wide) <= 2e-7f * wide;
    const bool onY = std::abs(std::abs(v) - wide) <= 2e-7f * wide;
    EXPECT_TRUE(onX || onY) << u << " " << v;
  }
}

template <typename Real>
void grazing() {
  using V = glm::vec<3, Real>;
  const Real wide = widenedWindow(Real(22.627417));
  auto range = [](const V* poly, int n, int axis) {
    Real lo = std::numeric_limits<Real>::max(), hi = -lo;
    for (int k = 0; k < n; ++k) {
      lo = std::min(lo, poly[k][axis] / poly[k].z);
      hi = std::max(hi, poly[k][axis] / poly[k].z);
    }
    return std::pair(lo, hi);
  };
  for (Real angle = Real(1e-3); angle >= Real(1e-30); angle *= Real(0.1)) {
    const Real s = std::sin(angle), c = std::cos(angle);
    V out[kMaxClippedVertices];
    // (a) Seen edge-on: a plane through the horizon line x = 1, tilted by
    // `angle` so that it passes over o at height ~angle; only its part near
    // u = 0 is inside the window.
    const V grazingTri[3] = {{1, -1, 0}, {1, 1, 0}, {1 - 2 * c, 0, 2 * s}};
    int n = clipToSampleWindow(grazingTri, 3, wide, out);
    ASSERT_GE(n, 3) << "angle " << double(angle);
    expectInsideWindow(out, n, wide, "grazing");
    // (b) A low wall touching the horizon: below the window's lowest ring.
    const V lowWall[3] = {{1, -1, 0}, {1, 1, 0}, {1, 0, s}};
    n = clipToSampleWindow(lowWall, 3, wide, out);
    EXPECT_EQ(n, 0) << "angle " << double(angle);
    // (c) Far away and nearly flat overhead (u, v up to 1/angle before the
    // clip): covers the whole window.
    const V far[3] = {{-1, -1, s}, {1, -1, s}, {0, 1, 2 * s}};
    n = clipToSampleWindow(far, 3, wide, out);
    ASSERT_GE(n, 4) << "angle " << double(angle);
    expectInsideWindow(out, n, wide, "far");
    EXPECT_NEAR(double(range(out, n, 0).first), -double(wide), 4e-7 * double(wide));
    EXPECT_NEAR(double(range(out, n, 1).second), double(wide), 4e-7 * double(wide));
  }
  // A wall whose bottom edge lies on the horizon keeps its part down to the
  // window's border (the outermost ring of samples).
  const V wall[3] = {{1, -1, 0}, {1, 1, 0}, {1, 0, 1}};
  V out[kMaxClippedVertices];
  const int n = clipToSampleWindow(wall, 3, wide, out);
  ASSERT_GE(n, 3);
  expectInsideWindow(out, n, wide, "wall");
  EXPECT_NEAR(double(range(out, n, 0).second), double(wide), 4e-7 * double(wide));
}

TEST(SampleWindowClip, GrazingTrianglesFloat) {
  grazing<float>();
}
TEST(SampleWindowClip, GrazingTrianglesDouble) {
  grazing<double>();
}

TEST(SampleWindowClip, EntirelyOutsideOrBelowGivesNothing) {
  const float wide = widenedWindow(10.0f);
  const glm::vec3 below[3] = {{0, 0, -1}, {1, 0, -1}, {0, 1, -2}};
  const glm::vec3 beside[3] = {{100, 0, 1}, {101, 0, 1}, {100, 1, 1}};
  glm::vec3 out[kMaxClippedVertices];
  EXPECT_EQ(clipToSampleWindow(below, 3, wide, out), 0);
  EXPECT_EQ(clipToSampleWindow(beside, 3, wide, out), 0);
}

}  // namespace
}  // namespace gspm
