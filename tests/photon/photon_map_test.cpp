// Photon map: packed records, kd-tree queries against brute force, estimates.
#include "photon/photon_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "engine/rng.hpp"

namespace gspm {
namespace {

Vec3 randomUnit(Rng& rng) {
  const float z = 2.0f * rng.uniform() - 1.0f, phi = 2.0f * kPi * rng.uniform();
  const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

std::vector<Photon> randomPhotons(int n, uint64_t seed) {
  Rng rng(seed, RngDomain::Test, 1);
  std::vector<Photon> out(static_cast<size_t>(n));
  for (Photon& p : out) {
    p.position = Vec3(rng.uniform(), rng.uniform(), rng.uniform());
    p.power = Color(rng.uniform(), rng.uniform(), rng.uniform());
    p.setDirection(randomUnit(rng));
    p.setNormalAndPath(randomUnit(rng), static_cast<PhotonPath>(rng.below(3)), 1 + rng.below(5));
  }
  return out;
}

bool accepted(const Photon& p, const PhotonFilter& f) {
  if (!(f.pathMask & PhotonFilter::bit(p.path()))) return false;
  return !f.useNormal || glm::dot(p.normal(), f.normal) >= f.normalCosine;
}

std::vector<uint32_t> bruteKnn(const std::vector<Photon>& ph, const Vec3& q, int k, float maxR,
                               const PhotonFilter& f) {
  std::vector<std::pair<float, uint32_t>> all;
  for (uint32_t i = 0; i < ph.size(); ++i) {
    const Vec3 d = ph[i].position - q;
    const float d2 = glm::dot(d, d);
    if (d2 < maxR * maxR && accepted(ph[i], f)) all.emplace_back(d2, i);
  }
  std::sort(all.begin(), all.end());
  std::vector<uint32_t> out;
  for (size_t i = 0; i < all.size() && i < size_t(k); ++i) out.push_back(all[i].second);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Photon, PacksDirectionNormalAndPath) {
  Rng rng(1, RngDomain::Test, 2);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 d = randomUnit(rng), n = randomUnit(rng);
    Photon p;
    p.setDirection(d);
    p.setNormalAndPath(n, PhotonPath::Caustic, 7);
    EXPECT_GT(glm::dot(p.direction(), d), 0.99999f);
    EXPECT_GT(glm::dot(p.normal(), n), 0.9999f);
    EXPECT_EQ(p.path(), PhotonPath::Caustic);
    EXPECT_EQ(p.bounce(), 7u);
  }
}

TEST(PhotonMap, KnnMatchesBruteForce) {
  const PhotonMap map(randomPhotons(3000, 7));
  const std::vector<Photon>& photons = map.photons();  // in the map's own order
  ASSERT_EQ(map.size(), 3000u);
  Rng rng(3, RngDomain::Test, 3);
  std::vector<PhotonNeighbor> out(128);
  for (int q = 0; q < 300; ++q) {
    const Vec3 p(rng.uniform() * 1.2f - 0.1f, rng.uniform() * 1.2f - 0.1f,
                 rng.uniform() * 1.2f - 0.1f);
    const int k = std::vector<int>{1, 8, 50, 128}[size_t(q % 4)];
    const float maxR = std::vector<float>{0.05f, 0.2f, 10.0f}[size_t(q % 3)];
    PhotonFilter f;
    if (q % 2) {
      f.useNormal = true;
      f.normal = randomUnit(rng);
      f.normalCosine = 0.3f;
    }
    if (q % 5 == 0) f.pathMask = PhotonFilter::kIndirectOnly;
    const int count = map.nearest(p, k, maxR, f, out.data());
    std::vector<uint32_t> got;
    for (int i = 0; i < count; ++i) got.push_back(out[size_t(i)].index);
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, bruteKnn(photons, p, k, maxR, f))
        << "query " << q << " k " << k << " r " << maxR;
  }
}

TEST(PhotonMap, RadiusSearchMatchesBruteForce) {
  const PhotonMap map(randomPhotons(3000, 11));
  const std::vector<Photon>& photons = map.photons();
  Rng rng(4, RngDomain::Test, 4);
  std::vector<PhotonNeighbor> found;
  for (int q = 0; q < 200; ++q) {
    const Vec3 p(rng.uniform(), rng.uniform(), rng.uniform());
    const float r = 0.02f + 0.2f * rng.uniform();
    map.withinRadius(p, r, found);
    std::vector<uint32_t> got;
    for (const PhotonNeighbor& nb : found) got.push_back(nb.index);
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, bruteKnn(photons, p, 1 << 30, r, PhotonFilter{}));
  }
}

// N photons spread uniformly on the unit square z = 0, total power P: the
// irradiance in the middle is P / 1.
TEST(PhotonMap, IrradianceOfUniformPhotonsOnAPlane) {
  const int n = 200000;
  Rng rng(5, RngDomain::Test, 5);
  std::vector<Photon> photons(n);
  for (Photon& p : photons) {
    p.position = Vec3(rng.uniform(), rng.uniform(), 0.0f);
    p.power = Color(3.0f / n, 2.0f / n, 1.0f / n);
    p.setDirection(Vec3(0, 0, 1));
    p.setNormalAndPath(Vec3(0, 0, 1), PhotonPath::Direct, 1);
  }
  const PhotonMap map(std::move(photons));
  EstimateParams params;
  params.k = 200;
  params.maxRadius = 0.2f;
  Color sum(0.0f);
  const int queries = 400;
  for (int i = 0; i < queries; ++i)
    sum += map.irradiance(Vec3(0.3f + 0.4f * rng.uniform(), 0.3f + 0.4f * rng.uniform(), 0.0f),
                          Vec3(0, 0, 1), params);
  sum /= float(queries);
  EXPECT_NEAR(sum.r, 3.0f, 0.06f);
  EXPECT_NEAR(sum.g, 2.0f, 0.04f);
  // Seen from the other side (normal rejected) the plane receives nothing.
  EXPECT_EQ(map.irradiance(Vec3(0.5f, 0.5f, 0.0f), Vec3(0, 0, -1), params), Color(0.0f));
}

TEST(PhotonMap, KLargerThanStoredUsesAllInsideMaxRadius) {
  std::vector<Photon> photons(10);
  for (int i = 0; i < 10; ++i) {
    photons[size_t(i)].position = Vec3(0.5f + 0.01f * float(i), 0.5f, 0.0f);
    photons[size_t(i)].power = Color(1.0f);
    photons[size_t(i)].setNormalAndPath(Vec3(0, 0, 1), PhotonPath::Direct, 1);
  }
  const PhotonMap map(std::move(photons));
  EstimateParams params;
  params.k = 64;
  params.maxRadius = 1.0f;
  std::vector<PhotonNeighbor> out(64);
  EXPECT_EQ(map.nearest(Vec3(0.5f, 0.5f, 0.0f), 64, 1.0f, PhotonFilter{}, out.data()), 10);
  const Color e = map.irradiance(Vec3(0.5f, 0.5f, 0.0f), Vec3(0, 0, 1), params);
  EXPECT_TRUE(isFinite(e));
  EXPECT_GT(e.r, 0.0f);
  EXPECT_LT(e.r, 10.0f / (kPi * (1.0f - 2.0f / 3.3f)) + 1e-3f);  // all 10 over the max-radius disc
}

TEST(PhotonMap, EmptyMapIsDarkNotACrash) {
  PhotonMap map;
  map.build({});
  EXPECT_TRUE(map.empty());
  EstimateParams params;
  EXPECT_EQ(map.irradiance(Vec3(0.0f), Vec3(0, 0, 1), params), Color(0.0f));
  std::vector<PhotonNeighbor> out(4);
  EXPECT_EQ(map.nearest(Vec3(0.0f), 4, 1.0f, PhotonFilter{}, out.data()), 0);
  std::vector<PhotonNeighbor> found;
  map.withinRadius(Vec3(0.0f), 1.0f, found);
  EXPECT_TRUE(found.empty());
}

}  // namespace
}  // namespace gspm
