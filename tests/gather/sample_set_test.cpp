// Sample sets: the geodesic dome's counts, lines, window and weights, and the
// spec parser.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/error.hpp"
#include "gather/geodesic_dome.hpp"
#include "gather/sample_set_factory.hpp"

namespace gspm {
namespace {

const int kFrequencies[] = {9, 14, 19, 26, 33};
const int kCounts[] = {145, 365, 685, 1301, 2113};

TEST(GeodesicDome, CountsAreThePapers) {
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(geodesicDomeCount(kFrequencies[i]), kCounts[i]);
    EXPECT_EQ(geodesicDomeFrequency(kCounts[i]), kFrequencies[i]);
    const auto set = sampleSetFromSpec("geodesic:" + std::to_string(kCounts[i]));
    EXPECT_EQ(set->size(), size_t(kCounts[i]));
  }
  EXPECT_FALSE(geodesicDomeFrequency(146).has_value());
}

TEST(GeodesicDome, LinesWindowAndDirections) {
  const int n = 9;
  const double a = 1.0 / std::sqrt(2.0);
  const SampleSet set = makeGeodesicDome({n, a, DomeWeights::Exact});
  ASSERT_TRUE(set.lineOrdered());
  EXPECT_FLOAT_EQ(set.window(), float(a * (n - 1)));
  const auto& vertical = set.lines(LineAxis::Vertical).lines;
  const auto& horizontal = set.lines(LineAxis::Horizontal).lines;
  EXPECT_EQ(vertical.size(), size_t(2 * n - 1));
  EXPECT_EQ(horizontal.size(), size_t(2 * (n - 2)));
  for (const SampleLine& l : vertical) {  // only where |v| <= |u|, corners included
    EXPECT_FLOAT_EQ(set.positions()[l.firstIndex].y, -std::abs(l.position));
    EXPECT_FLOAT_EQ(set.positions()[l.firstIndex + l.count - 1].y, std::abs(l.position));
  }
  for (const SampleLine& l : horizontal)  // strictly inside the corner diagonals
    EXPECT_LT(std::abs(set.positions()[l.firstIndex].x), std::abs(l.position));
  for (size_t i = 0; i < set.size(); ++i) {
    const Vec3 d = set.directions()[i];
    EXPECT_NEAR(glm::length(d), 1.0f, 1e-6f);
    EXPECT_GT(d.z, 0.0f);
    EXPECT_NEAR(d.x / d.z, set.positions()[i].x, 1e-4f * (1.0f + std::abs(set.positions()[i].x)));
  }
  // The line through the apex is one sample at (0, 0).
  const SampleLine& apex = vertical[size_t(n - 1)];
  EXPECT_EQ(apex.count, 1u);
  EXPECT_EQ(set.positions()[apex.firstIndex], Vec2(0.0f));
}

TEST(GeodesicDome, WeightsSumToPiAndAreSymmetric) {
  for (DomeWeights kind : {DomeWeights::Exact, DomeWeights::Plain})
    for (int n : kFrequencies) {
      const SampleSet set = makeGeodesicDome({n, 1.0 / std::sqrt(2.0), kind});
      double sum = 0.0, quadrant[4] = {0, 0, 0, 0};
      for (size_t i = 0; i < set.size(); ++i) {
        sum += double(set.weights()[i]);
        const Vec2 p = set.positions()[i];
        if (p.x > 0 && p.y >= 0) quadrant[0] += double(set.weights()[i]);
        if (p.y > 0 && p.x <= 0) quadrant[1] += double(set.weights()[i]);
        if (p.x < 0 && p.y <= 0) quadrant[2] += double(set.weights()[i]);
        if (p.y < 0 && p.x >= 0) quadrant[3] += double(set.weights()[i]);
      }
      EXPECT_NEAR(sum, M_PI, 1e-5) << "n=" << n;
      for (int q = 1; q < 4; ++q) EXPECT_NEAR(quadrant[q], quadrant[0], 1e-5) << "n=" << n;
    }
}

// sum_i w_i cos^k(theta_i) against the exact integral of cos^k cos d omega = 2 pi / (k + 2).
double lobeError(const SampleSet& set, int k) {
  double sum = 0.0;
  for (size_t i = 0; i < set.size(); ++i)
    sum += double(set.weights()[i]) * std::pow(double(set.directions()[i].z), k);
  const double exact = 2.0 * M_PI / (k + 2);
  return std::abs(sum - exact) / exact;
}

TEST(GeodesicDome, ExactWeightsIntegrateCosineLobes) {
  for (int n : kFrequencies) {
    const SampleSet exact = makeGeodesicDome({n, 1.0 / std::sqrt(2.0), DomeWeights::Exact});
    const SampleSet plain = makeGeodesicDome({n, 1.0 / std::sqrt(2.0), DomeWeights::Plain});
    for (int k = 1; k <= 16; k *= 2) {
      const double e = lobeError(exact, k);
      // Second order in the cell size (measured: 0.6/n^2 for k = 1).
      EXPECT_LT(e, 1.0 / (n * n)) << "n=" << n << " k=" << k;
      if (k <= 4) {
        EXPECT_LT(e, lobeError(plain, k)) << "n=" << n << " k=" << k;
      }
    }
  }
}

TEST(GeodesicDome, ShapeParameterKeepsInvariants) {
  for (double a : {0.4, 0.7, 1.0, 1.5}) {
    const SampleSet set = makeGeodesicDome({14, a, DomeWeights::Exact});
    EXPECT_EQ(set.size(), 365u);
    EXPECT_NEAR(set.window(), a * 13, 1e-5 * a * 13);
    EXPECT_LT(lobeError(set, 2), 0.01) << "a=" << a;
  }
}

// Issue 14: the whole documented range builds (n = 369 .. 1000 and a up to
// 100 ended in "evenly spaced line disagrees with its positions").
TEST(GeodesicDome, WholeRangeBuilds) {
  EXPECT_EQ(sampleSetFromSpec("geodesic:n=369")->size(), size_t(geodesicDomeCount(369)));
  EXPECT_EQ(sampleSetFromSpec("geodesic:n=1000,weights=plain")->size(), 1998001u);
  for (const char* spec :
       {"geodesic:n=2,a=100", "geodesic:n=26,a=100", "geodesic:n=26,a=100,weights=plain",
        "geodesic:n=200,a=100,weights=plain", "geodesic:n=200,a=0.01"})
    EXPECT_NO_THROW(sampleSetFromSpec(spec)) << spec;
}

TEST(SampleSetFactory, SpecsAndCache) {
  const auto a = sampleSetFromSpec("geodesic:2113");
  const auto b = sampleSetFromSpec("geodesic:n=33");
  EXPECT_EQ(a.get(), b.get());  // one canonical set, built once
  const auto plain = sampleSetFromSpec("geodesic:2113,weights=plain");
  EXPECT_NE(plain.get(), a.get());
  const auto shaped = sampleSetFromSpec("geodesic:n=9,a=0.6");
  EXPECT_NEAR(shaped->window(), 0.6f * 8, 1e-5f);
  EXPECT_EQ(sampleSetFromSpec(shaped->name()).get(), shaped.get());
}

TEST(SampleSetFactory, BadSpecsSayWhatIsWrong) {
  for (const char* spec :
       {"geodesic:100", "geodesic", "geodesic:", "hammersley:145", "geodesic:145,x=1",
        "geodesic:145,weights=fancy", "geodesic:n=1", "geodesic:145,a=-1", "geodesic:145,n=10",
        "geodesic:14x", "geodesic:a=0.5"}) {
    try {
      sampleSetFromSpec(spec);
      ADD_FAILURE() << spec << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(spec), std::string::npos) << e.what();
    }
  }
  try {
    sampleSetFromSpec("geodesic:150");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("145 and 181"), std::string::npos) << e.what();
  }
}

// Issue 14: geodesic:2147483647 looped for ever (2n(n-1)+1 overflowed int on
// the way to the count). Every number of every kind is range-checked before
// anything is computed from it, and the message states the range.
TEST(SampleSetFactory, EveryParameterIsRangeCheckedFirst) {
  EXPECT_FALSE(geodesicDomeFrequency(std::numeric_limits<int>::max()).has_value());
  const std::pair<const char*, const char*> cases[] = {
      {"geodesic:2147483647", "sample count must be in 5..1998001 (2n(n-1)+1 for n = 2..1000)"},
      {"geodesic:99999999999999999999", "sample count must be in 5..1998001"},
      {"geodesic:4", "sample count must be in 5..1998001"},
      {"geodesic:-145", "sample count must be in 5..1998001"},
      {"geodesic:n=2147483648", "n must be in 2..1000, got 2147483648"},
      {"geodesic:n=1001", "n must be in 2..1000"},
      {"geodesic:n=x", "n must be an integer in 2..1000, got \"x\""},
      {"geodesic:145,a=1e300", "a must be a number in [0.01, 100]"},
      {"geodesic:145,a=0", "a must be a number in [0.01, 100]"},
      {"geodesic:145,a=1e-30", "a must be a number in [0.01, 100]"},
      {"geodesic:145,a=nan", "a must be a number in [0.01, 100]"},
      {"sillion-puech:2147483647", "sample count must be in 9..1000000"},
      {"sillion-puech:8", "sample count must be in 9..1000000"},
      {"sillion-puech:mu=2001,mv=1", "mu must be in 1..2000"},
      {"sillion-puech:mu=1,mv=99999999999", "mv must be in 1..2000"},
      {"random:1000001", "sample count must be in 1..1000000"},
      {"random:n=0", "n must be in 1..1000000"},
      {"poisson:2147483648", "sample count must be in 1..1000000"},
      {"poisson:145,seed=-1", "seed must be an integer in 0..18446744073709551615"},
      {"poisson:145,seed=18446744073709551616",
       "seed must be an integer in 0..18446744073709551615"},
  };
  for (const auto& [spec, expected] : cases) {
    try {
      sampleSetFromSpec(spec);
      ADD_FAILURE() << spec << " accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::string("sample set \"") + spec + "\""), std::string::npos) << what;
      EXPECT_NE(what.find(expected), std::string::npos) << spec << ": " << what;
    }
  }
}

}  // namespace
}  // namespace gspm
