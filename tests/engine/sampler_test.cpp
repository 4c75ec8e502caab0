// The camera-path samplers: values in [0, 1), stratified as each promises
// (per-stratum counts, elementary intervals of the (0,2)-sequence), a pure
// function of (seed, pixel, sample, dimension), and the render loop's gather
// weights summing to one per pixel.
#include "engine/sampler.hpp"

#include <gtest/gtest.h>

#include <set>

#include "engine/render_settings.hpp"
#include "engine/renderer.hpp"
#include "tests/support/test_scenes.hpp"

namespace gspm {
namespace {

struct Draw {
  Vec2 pixel;
  std::vector<float> values;  // get1D, get2D.x, get2D.y, get1D, get2D.x, get2D.y ...
};

// Every sampler kind, with its name (render_settings.hpp's table).
std::vector<std::pair<SamplerKind, std::string>> allSamplers() {
  std::vector<std::pair<SamplerKind, std::string>> all;
  for (const std::string_view name : EnumNames<SamplerKind>::names)
    all.emplace_back(*enumFromName<SamplerKind>(name), std::string(name));
  return all;
}

Draw draw(Sampler& s, int x, int y, int index, int pairs) {
  s.startPixelSample(x, y, index);
  Draw d;
  d.pixel = s.getPixel2D();
  for (int i = 0; i < pairs; ++i) {
    d.values.push_back(s.get1D());
    const Vec2 v = s.get2D();
    d.values.push_back(v.x);
    d.values.push_back(v.y);
  }
  return d;
}

TEST(Sampler, ValuesInUnitInterval) {
  for (const auto& [kind, name] : allSamplers()) {
    auto s = makeSampler(kind, 13, 7, 4);
    for (int i = 0; i < 13; ++i) {
      const Draw d = draw(*s, 1, 2, i, 20);  // past the dimension budget too
      EXPECT_GE(d.pixel.x, 0.0f);
      EXPECT_LT(d.pixel.x, 1.0f);
      EXPECT_GE(d.pixel.y, 0.0f);
      EXPECT_LT(d.pixel.y, 1.0f);
      for (float v : d.values) {
        EXPECT_GE(v, 0.0f) << name;
        EXPECT_LT(v, 1.0f) << name;
      }
    }
  }
}

// Each of the n strata of [0, 1) holds exactly one of the n values.
void expectOnePerStratum(const std::vector<float>& v, int n, const std::string& what) {
  std::vector<int> count(n, 0);
  for (float x : v) ++count[std::min(n - 1, int(x * float(n)))];
  for (int i = 0; i < n; ++i) EXPECT_EQ(count[i], 1) << what << " stratum " << i;
}

// Every elementary interval [a/2^i, (a+1)/2^i) x [b/2^j, (b+1)/2^j), i + j = m,
// holds exactly one of the 2^m points.
void expectNet(const std::vector<Vec2>& p, int m, const std::string& what) {
  const int n = 1 << m;
  for (int i = 0; i <= m; ++i) {
    const int nx = 1 << i, ny = 1 << (m - i);
    std::vector<int> count(n, 0);
    for (const Vec2& q : p) ++count[int(q.y * float(ny)) * nx + int(q.x * float(nx))];
    for (int c = 0; c < n; ++c) EXPECT_EQ(count[c], 1) << what << " intervals " << nx << "x" << ny;
  }
}

TEST(Sampler, StratifiedHasOnePointPerStratum) {
  for (int spp : {16, 12, 7}) {
    auto s = makeSampler(SamplerKind::Stratified, spp, 3, 8);
    std::vector<float> pixelX, dim1D, dim2Dx;
    std::vector<Vec2> grid;
    for (int i = 0; i < spp; ++i) {
      const Draw d = draw(*s, 5, 6, i, 3);
      grid.push_back(d.pixel);
      dim1D.push_back(d.values[3]);  // the second get1D
      dim2Dx.push_back(d.values[4]);
    }
    expectOnePerStratum(dim1D, spp, "1D, spp " + std::to_string(spp));
    // 2D: a x b grid, a the largest divisor <= sqrt(spp).
    int a = 1;
    for (int c = 1; c * c <= spp; ++c)
      if (spp % c == 0) a = c;
    const int b = spp / a;
    std::vector<int> count(spp, 0);
    for (const Vec2& q : grid) ++count[int(q.y * float(b)) * a + int(q.x * float(a))];
    for (int c = 0; c < spp; ++c) EXPECT_EQ(count[c], 1) << "2D grid, spp " << spp;
  }
}

TEST(Sampler, SobolPointsAreZeroTwoNets) {
  for (int m : {2, 4, 6}) {
    const int spp = 1 << m;
    auto s = makeSampler(SamplerKind::Sobol, spp, 11, 8);
    for (int pixel = 0; pixel < 3; ++pixel) {
      std::vector<Vec2> pix, padded;
      std::vector<float> oneD;
      for (int i = 0; i < spp; ++i) {
        const Draw d = draw(*s, pixel, 1, i, 2);
        pix.push_back(d.pixel);
        oneD.push_back(d.values[0]);
        padded.push_back({d.values[4], d.values[5]});
      }
      expectNet(pix, m, "pixel position, spp " + std::to_string(spp));
      expectNet(padded, m, "a padded 2D dimension, spp " + std::to_string(spp));
      expectOnePerStratum(oneD, spp, "1D dimension");
    }
  }
  // The first G = 4 of 16 pixel positions (those that gather) are a net too.
  auto s = makeSampler(SamplerKind::Sobol, 16, 11, 8);
  std::vector<Vec2> first;
  for (int i = 0; i < 4; ++i) first.push_back(draw(*s, 3, 3, i, 0).pixel);
  expectNet(first, 2, "first 4 of 16");
}

TEST(Sampler, PixelsDiffer) {
  for (const auto& [kind, name] : allSamplers()) {
    auto s = makeSampler(kind, 8, 1, 8);
    std::set<float> firsts;
    for (int x = 0; x < 8; ++x) firsts.insert(draw(*s, x, 0, 0, 1).values[0]);
    EXPECT_GE(firsts.size(), 7u) << name;
  }
}

TEST(Sampler, ValuesDependOnlyOnSeedPixelSampleAndDimension) {
  for (const auto& [kind, name] : allSamplers()) {
    auto a = makeSampler(kind, 8, 42, 16);
    auto b = makeSampler(kind, 8, 42, 16);
    // a visits pixel (3, 4) after another pixel, b first: the same values.
    for (int i = 0; i < 8; ++i) draw(*a, 9, 9, i, 4);
    for (int i = 0; i < 8; ++i) {
      const Draw da = draw(*a, 3, 4, i, 4), db = draw(*b, 3, 4, i, 4);
      EXPECT_EQ(da.pixel, db.pixel) << name;
      EXPECT_EQ(da.values, db.values) << name;
    }
  }
}

// Returns its sample's gather weight: the pixel is then the mean weight.
class GatherWeightIntegrator : public Integrator {
 public:
  std::string name() const override { return "weights"; }
  Color radiance(const Ray&, Rng&) const override { return Color(1.0f); }
  Color radiance(const Ray&, Sampler& sampler) const override {
    return Color(sampler.gatherWeight());
  }
};

// The exact-weight argument of --gathers-per-pixel: per pixel the weights
// (spp / G at G samples, 0 elsewhere) average to exactly 1, so the pixel's
// gather term is the mean of its G gathers, whose expectation is the gather's
// (every sample of a pixel has the same marginal distribution).
TEST(Sampler, GatherWeightsAverageToOnePerPixel) {
  const Scene scene = test::makeFurnaceBox(0.5f, 1.0f);
  GatherWeightIntegrator integrator;
  for (auto [spp, g] : std::vector<std::pair<int, int>>{
           {16, 4}, {16, 0}, {16, 16}, {16, 99}, {12, 5}, {7, 1}, {1, 1}}) {
    RenderOptions opt;
    opt.spp = spp;
    opt.gathersPerPixel = g;
    opt.quiet = true;
    opt.sampler = SamplerKind::Sobol;
    const Image image = renderImage(Camera(scene, 8, 8), integrator, opt).image;
    for (const Color& c : image.pixels) EXPECT_NEAR(c.r, 1.0f, 1e-6f) << spp << " " << g;
  }
  RenderOptions opt;
  opt.spp = 16;
  opt.gathersPerPixel = 99;
  EXPECT_EQ(effectiveGathersPerPixel(opt), 16);
  opt.gathersPerPixel = 0;
  EXPECT_EQ(effectiveGathersPerPixel(opt), 16);
  opt.gathersPerPixel = 3;
  EXPECT_EQ(effectiveGathersPerPixel(opt), 3);
}

// The names are the setting's choices (one description, engine/render_settings.cpp):
// each one makes the sampler of that name, and another is refused.
TEST(Sampler, NamesAreTheSettingsChoices) {
  const SettingDescription* d = nullptr;
  for (const SettingDescription& e : engineSettingDescriptions())
    if (e.key == "sampler") d = &e;
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->choices.size(), EnumNames<SamplerKind>::names.size());
  for (const auto& [kind, name] : allSamplers())
    EXPECT_EQ(makeSampler(kind, 4, 0, 4)->name(), name);
  SettingValue v;
  EXPECT_FALSE(d->parse("halton", v).empty());
  EXPECT_EQ(nameOf(RenderSettings{}.sampler), "sobol");
}

TEST(Sampling, OwenScrambleIsABijectionOnEachPrefix) {
  // Scrambling permutes the dyadic intervals: 2^k consecutive inputs of the
  // same top bits map to 2^k distinct top-k-bit values.
  for (uint32_t seed : {0u, 1u, 0xdeadbeefu}) {
    std::set<uint32_t> tops;
    for (uint32_t i = 0; i < 256; ++i) tops.insert(sampling::owenScramble(i << 24, seed) >> 24);
    EXPECT_EQ(tops.size(), 256u);
  }
}

TEST(Sampling, PermutationElementIsAPermutation) {
  for (uint32_t n : {1u, 2u, 5u, 16u, 100u}) {
    std::set<uint32_t> seen;
    for (uint32_t i = 0; i < n; ++i) seen.insert(sampling::permutationElement(i, n, 1234u));
    EXPECT_EQ(seen.size(), n);
    EXPECT_LT(*seen.rbegin(), n);
  }
}

}  // namespace
}  // namespace gspm
