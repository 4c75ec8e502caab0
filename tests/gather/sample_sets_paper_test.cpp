// The sample sets of the paper's comparison (issue 5): Sillion & Puech,
// random and Poisson disc next to the geodesic dome -- weights, quadrature
// error on constants and cosine lobes, determinism, the Poisson distance,
// and both gathers over each set.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/error.hpp"
#include "gather/gather.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/random_sets.hpp"
#include "gather/sample_set_factory.hpp"
#include "gather/sillion_puech.hpp"
#include "tests/gather/test_scenes.hpp"

namespace gspm {
namespace {

const int kCounts[] = {145, 365, 685, 1301, 2113};

double weightSum(const SampleSet& set) {
  double sum = 0.0;
  for (float w : set.weights()) sum += double(w);
  return sum;
}

// Relative error of sum_i w_i cos^k(theta_i) against 2 pi / (k + 2).
double lobeError(const SampleSet& set, int k) {
  double sum = 0.0;
  for (size_t i = 0; i < set.size(); ++i)
    sum += double(set.weights()[i]) * std::pow(double(set.directions()[i].z), k);
  const double exact = 2.0 * M_PI / (k + 2);
  return (sum - exact) / exact;
}

// Relative standard error of the Monte Carlo estimate (pi/N) sum cos^k over
// N cosine-distributed directions: E[cos^2k] = 1/(k+1) under p = cos/pi.
double randomLobeSigma(int n, int k) {
  const double exact = 2.0 * M_PI / (k + 2);
  const double var = M_PI * M_PI / (k + 1) - exact * exact;
  return std::sqrt(var / n) / exact;
}

TEST(PaperSampleSets, WeightsSumToPi) {
  for (int n : kCounts)
    for (const std::string kind : {"sillion-puech", "random", "poisson", "geodesic"}) {
      const auto set = sampleSetFromSpec(kind + ":" + std::to_string(n));
      EXPECT_NEAR(weightSum(*set), M_PI, 1e-5) << set->name();
      for (float w : set->weights()) ASSERT_GT(w, 0.0f) << set->name();
      for (const Vec3& d : set->directions()) ASSERT_GT(d.z, 0.0f) << set->name();
    }
}

TEST(PaperSampleSets, ConstantIsExact) {
  // E = sum w_i L for constant L: exact up to float rounding of the weights.
  for (const char* spec :
       {"sillion-puech:145", "random:145", "poisson:2113", "sillion-puech:mu=1,mv=1"})
    EXPECT_NEAR(weightSum(*sampleSetFromSpec(spec)) / M_PI, 1.0, 1e-6) << spec;
}

TEST(SillionPuech, GridNearestToThePapersCounts) {
  const int expected[][3] = {
      {145, 5, 6}, {365, 9, 9}, {685, 12, 13}, {1301, 17, 18}, {2113, 22, 23}};
  for (const auto& e : expected) {
    const SillionPuechParams p = sillionPuechNearest(e[0]);
    EXPECT_EQ(p.mu, e[1]) << e[0];
    EXPECT_EQ(p.mv, e[2]) << e[0];
    EXPECT_LE(std::abs(sillionPuechCount(p) - e[0]), 10) << e[0];
    EXPECT_EQ(sampleSetFromSpec("sillion-puech:" + std::to_string(e[0]))->size(),
              size_t(sillionPuechCount(p)));
  }
}

TEST(SillionPuech, LinesAtTangentsOfEvenAngles) {
  const SillionPuechParams p{5, 6};
  const SampleSet set = makeSillionPuech(p);
  ASSERT_TRUE(set.lineOrdered());
  const auto& vertical = set.lines(LineAxis::Vertical).lines;
  EXPECT_TRUE(set.lines(LineAxis::Horizontal).lines.empty());
  ASSERT_EQ(vertical.size(), 11u);
  const double da = M_PI / 11, db = M_PI / 13;
  for (int i = -5; i <= 5; ++i) {
    const SampleLine& line = vertical[size_t(i + 5)];
    EXPECT_FLOAT_EQ(line.position, float(std::tan(i * da)));
    EXPECT_EQ(line.count, 13u);
    EXPECT_EQ(line.step, 0.0f);  // uneven: the gather reads the positions
    for (int j = -6; j <= 6; ++j)
      EXPECT_FLOAT_EQ(set.positions()[line.firstIndex + uint32_t(j + 6)].y,
                      float(std::tan(j * db)));
  }
  // The outermost lines stay short of the horizon; the wider v-grid sets the window.
  EXPECT_FLOAT_EQ(set.window(), float(std::tan(6 * db)));
  EXPECT_TRUE(
      std::isfinite(set.window()));  // 6 db = pi/2 - db/2: the last cell reaches the horizon
  // Four-fold symmetric weights, largest at the zenith cell.
  const auto& w = set.weights();
  const size_t centre = 5 * 13 + 6;
  for (size_t i = 0; i < set.size(); ++i) EXPECT_LE(w[i], w[centre] * (1 + 1e-6f));
  for (int i = 0; i < 11; ++i)
    for (int j = 0; j < 13; ++j) {
      EXPECT_NEAR(w[size_t(i * 13 + j)], w[size_t((10 - i) * 13 + j)], 1e-6f);
      EXPECT_NEAR(w[size_t(i * 13 + j)], w[size_t(i * 13 + 12 - j)], 1e-6f);
    }
}

TEST(SillionPuech, LobesWithTheGridsError) {
  // Exact cell weights: second order in the angular step (measured
  // 0.08-0.14 da^2 for k = 1..16, as small as the dome's at the same count),
  // and it converges with the count.
  double previous[6] = {1, 1, 1, 1, 1, 1};
  for (int n : kCounts) {
    const SampleSet set = makeSillionPuech(sillionPuechNearest(n));
    const double da = M_PI / (2 * sillionPuechNearest(n).mu + 1);
    for (int k = 1, slot = 0; k <= 16; k *= 2, ++slot) {
      const double e = std::abs(lobeError(set, k));
      EXPECT_LT(e, 0.2 * da * da) << set.name() << " k=" << k;
      EXPECT_LT(e, previous[slot] * 1.0001) << set.name() << " k=" << k;
      previous[slot] = e;
    }
  }
}

TEST(UnorderedSets, RandomLobesWithinTheirStandardError) {
  for (int n : kCounts)
    for (int k : {1, 2, 4, 8}) {
      const double sigma = randomLobeSigma(n, k);
      double meanErr = 0.0;
      const int seeds = 16;
      for (int seed = 1; seed <= seeds; ++seed) {
        const SampleSet set = makeUnorderedSet({UnorderedKind::Random, n, uint64_t(seed)});
        const double e = lobeError(set, k);
        EXPECT_LT(std::abs(e), 4.5 * sigma) << set.name() << " k=" << k;
        meanErr += e / seeds;
      }
      EXPECT_LT(std::abs(meanErr), 4.5 * sigma / std::sqrt(double(seeds)))
          << "n=" << n << " k=" << k;  // unbiased
    }
}

TEST(UnorderedSets, PoissonLobesBelowRandomError) {
  // Blue noise: the RMS error over seeds is below the random sets' sigma, and
  // its mean is no bias (t < 4 over the seeds: the disk metric and the
  // process run on past the rim keep p = cos / pi).
  for (int n : kCounts)
    for (int k : {1, 2, 4, 8}) {
      const double sigma = randomLobeSigma(n, k);
      double rms = 0.0, mean = 0.0;
      const int seeds = 32;
      for (int seed = 1; seed <= seeds; ++seed) {
        const double e =
            lobeError(makeUnorderedSet({UnorderedKind::Poisson, n, uint64_t(seed)}), k);
        rms += e * e / seeds;
        mean += e / seeds;
      }
      EXPECT_LT(std::sqrt(rms), 0.75 * sigma) << "n=" << n << " k=" << k;
      const double sd = std::sqrt(std::max(rms - mean * mean, 1e-30) * seeds / (seeds - 1));
      EXPECT_LT(std::abs(mean), 4.0 * sd / std::sqrt(double(seeds))) << "n=" << n << " k=" << k;
    }
}

TEST(UnorderedSets, DeterministicForASeed) {
  for (UnorderedKind kind : {UnorderedKind::Random, UnorderedKind::Poisson}) {
    const SampleSet a = makeUnorderedSet({kind, 365, 7}), b = makeUnorderedSet({kind, 365, 7});
    const SampleSet c = makeUnorderedSet({kind, 365, 8});
    EXPECT_EQ(a.positions(), b.positions()) << a.name();
    EXPECT_NE(a.positions(), c.positions()) << a.name();
    EXPECT_FALSE(a.lineOrdered());
  }
  // Cached per count and seed; a different seed is a different set.
  EXPECT_EQ(sampleSetFromSpec("poisson:145").get(),
            sampleSetFromSpec("poisson:n=145,seed=1").get());
  EXPECT_NE(sampleSetFromSpec("poisson:145").get(), sampleSetFromSpec("poisson:145,seed=2").get());
  EXPECT_EQ(sampleSetFromSpec("random:145,seed=2")->name(), "random:n=145,seed=2");
}

TEST(UnorderedSets, PoissonKeepsItsMinimumDistance) {
  for (int n : kCounts) {
    const double d = poissonMinDistance(n);
    const SampleSet set = makeUnorderedSet({UnorderedKind::Poisson, n, 1});
    ASSERT_EQ(set.size(), size_t(n));
    double minDisk = INFINITY, minAngle = INFINITY;
    for (size_t i = 0; i < set.size(); ++i)
      for (size_t j = i + 1; j < set.size(); ++j) {
        const glm::dvec3 a(set.directions()[i]), b(set.directions()[j]);
        minDisk = std::min(minDisk, glm::length(glm::dvec2(a) - glm::dvec2(b)));
        minAngle = std::min(minAngle, std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)));
      }
    // Float directions: a hair of slack on the disk distance.
    EXPECT_GE(minDisk, d * (1 - 1e-5)) << set.name();
    EXPECT_GE(minAngle, d * (1 - 1e-5)) << set.name();
    // And not far above it: the set is dense, not a sparse random subset.
    EXPECT_LT(minDisk, 1.05 * d) << set.name();
  }
}

TEST(PaperSampleSets, BadSpecs) {
  for (const char* spec :
       {"sillion-puech", "sillion-puech:145,mu=3", "sillion-puech:mu=3", "sillion-puech:mu=0,mv=2",
        "random", "random:0", "random:145,seed=-1", "random:145,mu=2", "poisson:145,n=146",
        "poisson:x", "random:145,seed=1,seed=2"}) {
    try {
      sampleSetFromSpec(spec);
      ADD_FAILURE() << spec << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(spec), std::string::npos) << e.what();
    }
  }
}

// Both gathers take every kind: the ray gather any set, the projection the
// line-ordered ones (unordered ones once its bin-grid path is in).
TEST(PaperSampleSets, BothGathersOnTheCornellBox) {
  enableFlushToZero();
  const Scene scene = test::cornellBox();
  const EmbreeScene embree(scene, 1);
  const std::vector<GatherPoint> points = randomSurfacePoints(scene, 200, 3);
  for (const char* spec :
       {"sillion-puech:145", "sillion-puech:1301", "random:365", "poisson:365"}) {
    const auto set = sampleSetFromSpec(spec);
    const auto rays = makeGather("rays", embree, set);
    std::unique_ptr<Gather> projection;
    try {
      projection = makeGather("projection", embree, set);
    } catch (const InternalError&) {
      ASSERT_FALSE(set->lineOrdered())
          << spec;  // only unordered sets may be refused, and only for now
    }
    GatherContext cr, cp;
    uint64_t same = 0, total = 0, hits = 0;
    for (const GatherPoint& p : points) {
      const GatherFrame f = GatherFrame::at(p.x, p.n, scene.surfaceOffsetBound(), p.phi);
      rays->gather(f, cr);
      for (uint32_t t : cr.hits.triangle) hits += t != kNoTriangle;
      if (!projection) continue;
      projection->gather(f, cp);
      for (size_t i = 0; i < set->size(); ++i) {
        ++total;
        same += cp.hits.triangle[i] == cr.hits.triangle[i];
      }
    }
    EXPECT_GT(hits, 0u) << spec;
    if (projection) {
      EXPECT_GT(double(same) / double(total), 0.999) << spec;
    }
  }
}

}  // namespace
}  // namespace gspm
