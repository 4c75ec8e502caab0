// The Embree adapter against a brute-force double-precision ray/triangle test.
#include "engine/embree_scene.hpp"

#include <gtest/gtest.h>

#include "tests/support/test_scenes.hpp"

namespace gspm {
namespace {

// Moeller-Trumbore in double; returns t or +inf.
double bruteForceHit(const Scene& s, uint32_t tri, const glm::dvec3& o, const glm::dvec3& d,
                     double& b1, double& b2) {
  const glm::dvec3 a(s.vertex(tri, 0)), b(s.vertex(tri, 1)), c(s.vertex(tri, 2));
  const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(d, e2);
  const double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-300) return std::numeric_limits<double>::infinity();
  const glm::dvec3 tv = o - a;
  b1 = glm::dot(tv, p) / det;
  const glm::dvec3 q = glm::cross(tv, e1);
  b2 = glm::dot(d, q) / det;
  if (b1 < 0 || b2 < 0 || b1 + b2 > 1) return std::numeric_limits<double>::infinity();
  const double t = glm::dot(e2, q) / det;
  return t > 0 ? t : std::numeric_limits<double>::infinity();
}

struct BruteHit {
  uint32_t tri = kNoTriangle;
  double t = std::numeric_limits<double>::infinity(), b1 = 0, b2 = 0;
};

BruteHit bruteForce(const Scene& s, const Ray& r) {
  BruteHit best;
  for (uint32_t i = 0; i < s.triangleCount(); ++i) {
    double b1 = 0, b2 = 0;
    const double t = bruteForceHit(s, i, glm::dvec3(r.origin), glm::dvec3(r.dir), b1, b2);
    if (t < best.t) best = {i, t, b1, b2};
  }
  return best;
}

TEST(EmbreeScene, ClosestHitMatchesBruteForceOnRandomRays) {
  enableFlushToZero();
  const Scene scene = test::makeTriangleSoup(300, 7);
  EmbreeScene embree(scene, 1);
  Rng rng(1, RngDomain::Test, 1);
  int same = 0, hits = 0;
  const int n = 5000;
  for (int i = 0; i < n; ++i) {
    Ray r;
    r.origin = Vec3(rng.uniform(), rng.uniform(), rng.uniform()) * 1.4f - Vec3(0.2f);
    r.dir = glm::normalize(Vec3(rng.uniform(), rng.uniform(), rng.uniform()) * 2.0f - Vec3(1.0f));
    const RayHit h = embree.intersect(r);
    const BruteHit b = bruteForce(scene, r);
    hits += b.tri != kNoTriangle;
    if (h.triangle == b.tri) {
      ++same;
      if (h.hit()) {
        EXPECT_NEAR(h.t, b.t, 1e-4 * b.t + 1e-6);
        EXPECT_NEAR(h.b1, b.b1, 1e-3);
        EXPECT_NEAR(h.b2, b.b2, 1e-3);
      }
    }
  }
  EXPECT_GT(hits, n / 6);  // the test must exercise hits, not only misses
  EXPECT_GE(same, n - n / 1000) << "hit triangle differs from brute force on too many rays";
}

TEST(EmbreeScene, OcclusionAgreesWithClosestHit) {
  enableFlushToZero();
  const Scene scene = test::makeTriangleSoup(200, 11);
  EmbreeScene embree(scene, 1);
  Rng rng(2, RngDomain::Test, 2);
  for (int i = 0; i < 2000; ++i) {
    Ray r;
    r.origin = Vec3(rng.uniform(), rng.uniform(), rng.uniform());
    r.dir = glm::normalize(Vec3(rng.uniform(), rng.uniform(), rng.uniform()) - Vec3(0.5f));
    r.tfar = 0.3f;
    const RayHit h = embree.intersect(r);
    EXPECT_EQ(embree.occluded(r), h.hit()) << "ray " << i;
  }
}

TEST(EmbreeScene, PacketsFromOneOriginMatchSingleRays) {
  enableFlushToZero();
  const Scene scene = test::makeTriangleSoup(200, 13);
  EmbreeScene embree(scene, 1);
  Rng rng(3, RngDomain::Test, 3);
  const Vec3 origin(0.5f);
  std::vector<Vec3> dirs(101);  // not a multiple of 16: the tail packet is partial
  for (auto& d : dirs) d = Vec3(rng.uniform(), rng.uniform(), rng.uniform()) * 2.0f - Vec3(1.0f);
  std::vector<RayHit> hits(dirs.size());
  embree.intersectFromOrigin(origin, dirs.data(), int(dirs.size()), 0.0f, hits.data());
  for (size_t i = 0; i < dirs.size(); ++i) {
    const RayHit single = embree.intersect(Ray{origin, dirs[i]});
    EXPECT_EQ(hits[i].triangle, single.triangle);
    if (single.hit()) {
      EXPECT_FLOAT_EQ(hits[i].t, single.t);
    }
  }
}

TEST(EmbreeScene, EmptySceneMissesEverything) {
  Scene scene;
  scene.finalize();
  EmbreeScene embree(scene, 1);
  EXPECT_FALSE(embree.intersect(Ray{Vec3(0.0f), Vec3(0, 0, 1)}).hit());
  EXPECT_FALSE(embree.occluded(Ray{Vec3(0.0f), Vec3(0, 0, 1)}));
}

}  // namespace
}  // namespace gspm
