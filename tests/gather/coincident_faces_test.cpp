// Coincident faces with opposite normals (issue 14): boxes standing on a
// floor, their bottom faces in the floor's plane facing down. The rule
// (engine/embree_scene.hpp): at equal depth the face whose front side faces
// the origin wins. The projection and the ray gather must agree beside such
// boxes as well as elsewhere, a bottom face must never win over the floor
// seen from above, and camera rays follow the same rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>

#include "engine/embree_scene.hpp"
#include "engine/rng.hpp"
#include "engine/scene_builder.hpp"
#include "gather/gather.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/sample_set_factory.hpp"
#include "tests/support/test_scenes.hpp"

namespace gspm {
namespace {

struct BoxesOnAFloor {
  Scene scene;
  std::vector<uint32_t> bottoms;  // the boxes' bottom triangles (facing down, in the floor's plane)
  std::vector<uint32_t> floor;    // the floor's triangles
  std::vector<uint32_t> trayWalls;
};

// A box on the floor y = 0, outward normals; without a top it is a tray.
void box(SceneBuilder& s, BoxesOnAFloor& b, Vec3 lo, Vec3 hi, uint32_t mat, bool top) {
  const std::array<Vec3, 8> p = test::boxCorners(lo, hi);
  for (uint32_t t : s.quad(p[0], p[1], p[5], p[4], mat)) b.bottoms.push_back(t);   // -y
  if (top) s.quad(p[3], p[7], p[6], p[2], mat);                                    // +y
  const std::array<uint32_t, 2> walls[4] = {s.quad(p[0], p[3], p[2], p[1], mat),   // -z
                                            s.quad(p[4], p[5], p[6], p[7], mat),   // +z
                                            s.quad(p[0], p[4], p[7], p[3], mat),   // -x
                                            s.quad(p[1], p[2], p[6], p[5], mat)};  // +x
  if (!top)
    for (const auto& w : walls) b.trayWalls.insert(b.trayWalls.end(), w.begin(), w.end());
}

// A closed room [0, 1]^3 (inward normals) with a ceiling light, a closed box
// and an open tray standing on its floor.
BoxesOnAFloor boxesOnAFloor() {
  BoxesOnAFloor b;
  SceneBuilder s("boxes on a floor (in code)");
  const uint32_t white = s.material("white", "diffuse", Color(0.75f));
  const uint32_t red = s.material("red", "diffuse", Color(0.65f, 0.06f, 0.05f));
  const uint32_t light = s.material("light", "emissive", Color(0.78f), Color(17.0f, 12.0f, 4.0f));
  for (uint32_t t : s.quad({0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}, white)) b.floor.push_back(t);
  s.quad({0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}, white);  // ceiling
  s.quad({0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}, red);    // x = 0
  s.quad({1, 0, 0}, {1, 0, 1}, {1, 1, 1}, {1, 1, 0}, white);  // x = 1
  s.quad({0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}, white);  // z = 1
  s.quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, white);  // z = 0
  s.quad({0.38f, 0.999f, 0.38f}, {0.62f, 0.999f, 0.38f}, {0.62f, 0.999f, 0.62f},
         {0.38f, 0.999f, 0.62f}, light);  // facing down
  box(s, b, {0.15f, 0.0f, 0.2f}, {0.45f, 0.12f, 0.5f}, red, false);
  box(s, b, {0.6f, 0.0f, 0.55f}, {0.85f, 0.5f, 0.8f}, white, true);
  b.scene = s.finish();
  return b;
}

bool contains(const std::vector<uint32_t>& v, uint32_t x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

TEST(CoincidentFaces, TheSceneIsBuiltAsMeant) {
  const BoxesOnAFloor b = boxesOnAFloor();
  for (uint32_t t : b.bottoms) {
    EXPECT_EQ(b.scene.faceNormal[t], Vec3(0, -1, 0));
    for (int k = 0; k < 3; ++k) EXPECT_EQ(b.scene.vertex(t, k).y, 0.0f);
  }
  for (uint32_t t : b.floor) EXPECT_EQ(b.scene.faceNormal[t], Vec3(0, 1, 0));
}

// Single rays (camera rays, the path tracer's and the photon tracer's, which
// all go through EmbreeScene::intersect) into the tray, from above and from
// its inner walls across its bottom: the floor, never the bottom face.
TEST(CoincidentFaces, RaysFromAboveSeeTheFloorNotTheBottomFace) {
  const BoxesOnAFloor b = boxesOnAFloor();
  enableFlushToZero();
  const EmbreeScene embree(b.scene, 1);
  Rng rng(5, RngDomain::Test, 0);
  int floorHits = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Vec3 target(0.16f + 0.28f * rng.uniform(), 0.0f, 0.21f + 0.28f * rng.uniform());
    Vec3 from(rng.uniform(), 0.05f + 0.9f * rng.uniform(), rng.uniform());
    if (i % 2) {  // from a point of an inner wall, lifted as a bounce would be
      const uint32_t t = b.trayWalls[size_t(i / 2) % b.trayWalls.size()];
      float b1 = rng.uniform(), b2 = rng.uniform();
      if (b1 + b2 > 1.0f) b1 = 1.0f - b1, b2 = 1.0f - b2;
      from = b.scene.pointOn(t, b1, b2) - b.scene.surfaceOffset(t) * b.scene.faceNormal[t];
    }
    const RayHit h = embree.intersect(Ray{from, target - from});
    ASSERT_TRUE(h.hit());
    EXPECT_FALSE(contains(b.bottoms, h.triangle)) << "ray " << i << " hit a bottom face from above";
    floorHits += contains(b.floor, h.triangle);
  }
  EXPECT_GT(floorHits, n / 2);
}

// Gather points on the tray's inner walls (looking into the tray, across
// its bottom) and on the floor beside both boxes.
std::vector<GatherPoint> pointsBesideTheBoxes(const BoxesOnAFloor& b, size_t count) {
  std::vector<GatherPoint> points;
  Rng rng(9, RngDomain::Test, 1);
  for (size_t i = 0; i < count; ++i) {
    GatherPoint p;
    if (i % 2 == 0) {
      const uint32_t t =
          b.trayWalls[size_t(rng.uniform() * float(b.trayWalls.size())) % b.trayWalls.size()];
      float b1 = rng.uniform(), b2 = rng.uniform();
      if (b1 + b2 > 1.0f) b1 = 1.0f - b1, b2 = 1.0f - b2;
      p.x = b.scene.pointOn(t, b1, b2);
      p.n = -b.scene.faceNormal[t];  // the inside of the tray
      p.triangle = t;
    } else {
      p.x = Vec3(0.1f + 0.8f * rng.uniform(), 0.0f, 0.1f + 0.8f * rng.uniform());
      const uint32_t t = b.floor[p.x.z > p.x.x ? 0 : 1];
      p.n = Vec3(0, 1, 0);
      p.triangle = t;
    }
    p.phi = 2.0f * kPi * rng.uniform();
    points.push_back(p);
  }
  return points;
}

// Both gathers, sample for sample, and the bottom faces never seen from above.
TEST(CoincidentFaces, GathersAgreeBesideBoxesOnAFloor) {
  const BoxesOnAFloor b = boxesOnAFloor();
  enableFlushToZero();
  const EmbreeScene embree(b.scene, 1);
  for (const char* spec : {"geodesic:145", "geodesic:2113"}) {
    const auto set = sampleSetFromSpec(spec);
    const auto projection = makeGather("projection", embree, set);
    const auto rays = makeGather("rays", embree, set);
    GatherContext pc, rc;
    uint64_t compared = 0, differing = 0, bottomSeen = 0, floorSeen = 0;
    for (const GatherPoint& p : pointsBesideTheBoxes(b, 400)) {
      const GatherFrame f = GatherFrame::at(p.x, p.n, b.scene.surfaceOffset(p.triangle), p.phi);
      projection->gather(f, pc);
      rays->gather(f, rc);
      for (size_t s = 0; s < set->size(); ++s) {
        ++compared;
        differing += pc.hits.triangle[s] != rc.hits.triangle[s];
        for (const GatherContext* c : {&pc, &rc}) {
          bottomSeen += contains(b.bottoms, c->hits.triangle[s]);
          floorSeen += contains(b.floor, c->hits.triangle[s]);
        }
      }
    }
    const double agreement = 1.0 - double(differing) / double(compared);
    std::printf("%s: agreement %.7f (%llu of %llu samples differ), floor seen %llu times\n", spec,
                agreement, static_cast<unsigned long long>(differing),
                static_cast<unsigned long long>(compared),
                static_cast<unsigned long long>(floorSeen));
    // At most one hit in 500,000 samples (both gathers counted): a ray from the foot of a tray
    // wall grazing the floor, where the two planes' rounded depths differ by
    // more than the relative tolerance (1 of 845200 at 2113, none at 145).
    EXPECT_LE(bottomSeen * 500000, compared) << spec << ": a bottom face won over the floor";
    EXPECT_GT(floorSeen, compared / 20) << spec;
    // The level of scenes without contacts (docs/stability.md: >= 0.99999).
    EXPECT_GE(agreement, 0.99999) << spec;
  }
}

// The same through `gspm compare`'s own points (area-weighted over every
// diffuse surface, the boxes' bottoms and the floor under them included).
TEST(CoincidentFaces, CompareAgreementOverTheWholeScene) {
  const BoxesOnAFloor b = boxesOnAFloor();
  const EmbreeScene embree(b.scene, 1);
  const GatherComparison c = compareGathers(embree, sampleSetFromSpec("geodesic:2113"),
                                            randomSurfacePoints(b.scene, 2000, 4));
  std::printf("compare: agreement %.7f, emission max relative difference %.3g\n", c.agreement,
              c.emission.max);
  EXPECT_EQ(c.nonFinite, 0u);
  EXPECT_GE(c.agreement, 0.99999);
}

}  // namespace
}  // namespace gspm
