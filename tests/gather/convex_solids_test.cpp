// Closed convex solids (gather/convex_solids.hpp): which polygon sets count
// as one, and the walk's skip of their back faces, which must change no hit
// from outside a solid and must not apply from inside one.
#include "gather/convex_solids.hpp"

#include <gtest/gtest.h>

#include "engine/scene_builder.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/gradient_space_gather.hpp"
#include "gather/polygon_soup.hpp"
#include "gather/sample_set_factory.hpp"
#include "tests/support/test_scenes.hpp"

namespace gspm {
namespace {

// The box [lo, hi] with outward normals (test::addBox's faces, in one shape
// so that each face's triangles pair into a quad), or only its first
// `faces` faces: a box left open.
void addOutwardBox(SceneBuilder& b, Vec3 lo, Vec3 hi, int faces = 6) {
  Scene part = test::sceneWithOneMaterial("box");
  SceneBuilder box(std::move(part));
  test::addBox(box, lo, hi, {0, 0, 0, 0, 0, 0}, test::Facing::Outward);
  const Scene s = box.finish();
  for (uint32_t t = 0; t < uint32_t(2 * faces); ++t)
    b.triangle(s.vertex(t, 0), s.vertex(t, 1), s.vertex(t, 2), 0, 0);
}

ConvexSolids solidsOf(SceneBuilder& b) {
  const Scene s = b.finish();
  return findConvexSolids(buildPolygonSoup(s));
}

TEST(ConvexSolids, FindsClosedOutwardConvexSets) {
  {
    SceneBuilder s(test::sceneWithOneMaterial("box"));
    addOutwardBox(s, Vec3(0.0f), Vec3(1.0f, 2.0f, 3.0f));
    const ConvexSolids c = solidsOf(s);
    ASSERT_EQ(c.lo.size(), 1u);
    EXPECT_EQ(c.lo[0], Vec3(0.0f));
    EXPECT_EQ(c.hi[0], Vec3(1.0f, 2.0f, 3.0f));
    for (const int32_t id : c.solidOf) EXPECT_EQ(id, 0);
  }
  {
    SceneBuilder s(test::sceneWithOneMaterial("two boxes and a floor"));
    addOutwardBox(s, Vec3(0.0f), Vec3(1.0f));
    addOutwardBox(s, Vec3(2.0f, 0.0f, 0.0f), Vec3(3.0f, 1.0f, 1.0f));
    s.quad(Vec3(-5, 0, -5), Vec3(-5, 0, 5), Vec3(5, 0, 5), Vec3(5, 0, -5), 0, 0);
    const ConvexSolids c = solidsOf(s);
    EXPECT_EQ(c.lo.size(), 2u);
    EXPECT_EQ(c.solidOf.back(), ConvexSolids::kNone);  // the floor
  }
  {
    // A square pyramid: a quad (the base) and four triangles, one closed
    // surface of polygons of both kinds (as a UV sphere's caps and bands).
    SceneBuilder s(test::sceneWithOneMaterial("pyramid"));
    const uint32_t shape = s.shape();
    const Vec3 apex(0.5f, 1.0f, 0.5f), c[4] = {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}};
    s.quad(c[0], c[1], c[2], c[3], 0, shape);  // normal -y
    for (int k = 0; k < 4; ++k) s.triangle(c[k], apex, c[(k + 1) % 4], 0, shape);
    const Scene scene = s.finish();
    const std::vector<SoupPolygon> soup = buildPolygonSoup(scene);
    ASSERT_EQ(soup.size(), 5u);
    EXPECT_EQ(soup[0].count, 4u);
    const ConvexSolids c2 = findConvexSolids(soup);
    EXPECT_EQ(c2.lo.size(), 1u) << "a quad's edges run in its triangles' winding";
  }
  {
    SceneBuilder s(test::sceneWithOneMaterial("inward"));
    test::addBox(s, Vec3(0.0f), Vec3(1.0f), {0, 0, 0, 0, 0, 0}, test::Facing::Inward);
    EXPECT_TRUE(solidsOf(s).lo.empty()) << "normals inward: a room, not a solid";
  }
  {
    SceneBuilder s(test::sceneWithOneMaterial("open"));
    addOutwardBox(s, Vec3(0.0f), Vec3(1.0f), 5);
    EXPECT_TRUE(solidsOf(s).lo.empty()) << "an open box shows its inside";
  }
  {
    // A closed, outward, concave solid: a prism of height 1 over an L of
    // three unit squares (its outline through every square's corner, so
    // that every edge is shared by two faces).
    SceneBuilder s(test::sceneWithOneMaterial("L"));
    const Vec3 o[8] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 0, 1},
                       {1, 0, 1}, {1, 0, 2}, {0, 0, 2}, {0, 0, 1}};
    const Vec3 up(0, 1, 0), x(1, 0, 0), z(0, 0, 1);
    for (int k = 0; k < 8; ++k) {
      const Vec3 a = o[k], b = o[(k + 1) % 8];
      s.quad(a, a + up, b + up, b, 0, 0);  // the sides, outward
    }
    for (const Vec3 c : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 1)}) {
      s.quad(c, c + x, c + x + z, c + z, 0, 0);                      // bottom, -y
      s.quad(c + up, c + z + up, c + x + z + up, c + x + up, 0, 0);  // top, +y
    }
    EXPECT_TRUE(solidsOf(s).lo.empty()) << "concave";
  }
}

TEST(ConvexSolids, BackFacesSkippedOnlyWhereTheyCannotBeSeen) {
  SceneBuilder build(test::sceneWithOneMaterial("boxes on a floor"));
  build.quad(Vec3(-10, 0, -10), Vec3(-10, 0, 10), Vec3(10, 0, 10), Vec3(10, 0, -10), 0, 0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Vec3 lo(-6.0f + 3.0f * float(i), float((i + j) % 2), -6.0f + 3.0f * float(j));
      addOutwardBox(build, lo, lo + Vec3(1.5f, 1.0f + 0.5f * float(j), 1.5f));
    }
  const Scene s = build.finish();
  const auto set = sampleSetFromSpec("geodesic:365");
  using Walk = GradientSpaceGather<float>::Walk;
  const GradientSpaceGather<float> culled(s, set, Walk::Culled), unculled(s, set, Walk::Unculled);
  EXPECT_EQ(culled.solidCount(), 16u);
  // Outside every box (random points on the floor and on the boxes), and
  // inside boxes: on the floor under the boxes that stand on it, and
  // floating in the middle of each box.
  std::vector<GatherPoint> points = randomSurfacePoints(s, 200, 5);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Vec3 c(-5.25f + 3.0f * float(i), float((i + j) % 2), -5.25f + 3.0f * float(j));
      points.push_back({c, Vec3(0, 1, 0), 0.3f * float(i + 4 * j)});
      points.push_back({c + Vec3(0.1f, 0.4f, 0.2f), glm::normalize(Vec3(0.3f, 1.0f, -0.2f)),
                        0.7f * float(i + 4 * j)});
    }
  GatherContext a, b;
  size_t differing = 0, seenInside = 0;
  double projectedOutside = 0.0, unculledOutside = 0.0;
  for (size_t k = 0; k < points.size(); ++k) {
    const GatherPoint& p = points[k];
    const GatherFrame f = GatherFrame::at(p.x, p.n, gatherOffset(s, p), p.phi);
    culled.gather(f, a);
    unculled.gather(f, b);
    for (size_t i = 0; i < set->size(); ++i)
      differing += a.hits.triangle[i] != b.hits.triangle[i] || a.hits.height[i] != b.hits.height[i];
    if (k >= 200) {
      // From inside, every polygon of the box faces away, and it is all
      // that is seen.
      for (size_t i = 0; i < set->size(); ++i) seenInside += a.hits.triangle[i] != kNoTriangle;
    } else {
      projectedOutside += double(a.work.polygonsProjected);
      unculledOutside += double(b.work.polygonsProjected);
    }
  }
  EXPECT_EQ(differing, 0u);
  EXPECT_EQ(seenInside, 32 * set->size());
  EXPECT_LT(projectedOutside, unculledOutside);
}

}  // namespace
}  // namespace gspm
