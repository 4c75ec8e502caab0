// Where a camera path's random numbers come from (in the spirit of pbrt-v4's
// Sampler). The render loop starts each pixel sample; the integrators then ask
// for 1D and 2D values in a fixed order (pixel position, then per diffuse
// vertex the light sample and the gather rotation, ...), and each request is
// its own dimension. The i-th sample of a pixel takes the i-th point of that
// pixel's point set in every dimension, so the spp values a dimension gets in
// one pixel are stratified as the sampler promises. Whatever draws beyond the
// dimension budget, or has no fixed place in the order (the gather's own
// choices), comes from rng(): the pixel's independent stream.
//
// Every value is a function of (seed, pixel, sample index, dimension): images
// do not depend on the thread count.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/math.hpp"
#include "engine/render_settings.hpp"
#include "engine/rng.hpp"

namespace gspm {

class Sampler {
 public:
  virtual ~Sampler() = default;
  virtual std::string name() const = 0;
  // Begins sample `index` (0..spp-1) of pixel (x, y); resets the dimension.
  virtual void startPixelSample(int x, int y, int index) = 0;
  // The position inside the pixel, in [0, 1)^2: always the first two dimensions.
  virtual Vec2 getPixel2D() = 0;
  // The next dimension, in [0, 1).
  virtual float get1D() = 0;
  // The next two dimensions, stratified jointly, in [0, 1)^2.
  virtual Vec2 get2D() = 0;
  // The pixel's independent stream, for what has no dimension of its own.
  virtual Rng& rng() = 0;

  // Weight of the final gather at this sample (the render loop sets it):
  // spp / G at the G samples of a pixel that gather, 0 at the others, 1 when
  // every sample gathers. The pixel is the mean of its samples, so the gather
  // term of the pixel is the mean of the G gathers: the same expectation as
  // the mean over all spp (each sample's marginal distribution is the same).
  float gatherWeight() const { return gatherWeight_; }
  void setGatherWeight(float w) { gatherWeight_ = w; }

 private:
  float gatherWeight_ = 1.0f;
};

// Today's sampler: every value is the next number of an Rng (its own, or one
// the caller owns).
class IndependentSampler : public Sampler {
 public:
  IndependentSampler(uint64_t seed, int width)
      : seed_(seed), width_(width), own_(seed, RngDomain::Pixel, 0) {}
  // Draws from `rng` (not owned), as code that has only an Rng does.
  explicit IndependentSampler(Rng& rng) : own_(0, RngDomain::Pixel, 0), rng_(&rng) {}

  std::string name() const override { return "independent"; }
  void startPixelSample(int x, int y, int index) override;
  Vec2 getPixel2D() override { return get2D(); }
  float get1D() override { return rng_->uniform(); }
  Vec2 get2D() override {
    const float a = rng_->uniform(), b = rng_->uniform();
    return {a, b};
  }
  Rng& rng() override { return *rng_; }

 private:
  uint64_t seed_ = 0;
  int width_ = 0;
  Rng own_;
  Rng* rng_ = &own_;
};

// Shared by the stratified and the Sobol sampler: per-dimension hashes of
// (seed, pixel, dimension), a dimension budget, and rng() for the rest.
class DimensionSampler : public Sampler {
 public:
  // Dimensions beyond this many come from rng() (deep paths gain nothing).
  static constexpr int kMaxDimensions = 32;

  DimensionSampler(int spp, uint64_t seed, int width)
      : spp_(spp), seed_(seed), width_(width), rng_(seed, RngDomain::Pixel, 0) {}
  void startPixelSample(int x, int y, int index) override;
  Vec2 getPixel2D() override;
  float get1D() override;
  Vec2 get2D() override;
  Rng& rng() override { return rng_; }

 protected:
  // The value of `dimension` (and, for 2D, dimension + 1) at sample `index`
  // of the pixel; `hash` is the pixel's and the dimension's.
  virtual float sample1D(uint32_t index, uint64_t hash) const = 0;
  virtual Vec2 sample2D(uint32_t index, uint64_t hash) const = 0;
  // The pixel position's index is not permuted, so that the first G samples
  // of a pixel (those that gather) are themselves well spread over it.
  virtual Vec2 pixel2D(uint32_t index, uint64_t hash) const { return sample2D(index, hash); }
  uint64_t hashOf(int dimension) const;

  int spp_;
  uint64_t seed_;
  int width_;
  uint64_t pixel_ = 0;
  uint32_t index_ = 0;
  int dimension_ = 0;
  Rng rng_;
};

// Jittered strata, shuffled independently per dimension: in 1D, spp strata;
// in 2D a grid of a x b = spp strata (a the largest divisor of spp not above
// sqrt(spp): 4 x 4 at 16, 1 x p for a prime p).
class StratifiedSampler : public DimensionSampler {
 public:
  using DimensionSampler::DimensionSampler;
  std::string name() const override { return "stratified"; }

 protected:
  float sample1D(uint32_t index, uint64_t hash) const override;
  Vec2 sample2D(uint32_t index, uint64_t hash) const override;
};

// Padded Owen-scrambled Sobol' (pbrt-v4's PaddedSobolSampler with Owen
// scrambling): each 1D or 2D dimension is the first one or two Sobol'
// dimensions (a (0,2)-sequence), nested-uniformly scrambled with the
// dimension's own seed, and the sample index permuted per dimension so that
// dimensions are not correlated with one another. Any 2^m first points of a
// pixel are stratified in every elementary interval of area 2^-m.
class SobolSampler : public DimensionSampler {
 public:
  using DimensionSampler::DimensionSampler;
  std::string name() const override { return "sobol"; }

 protected:
  float sample1D(uint32_t index, uint64_t hash) const override;
  Vec2 sample2D(uint32_t index, uint64_t hash) const override;
  Vec2 pixel2D(uint32_t index, uint64_t hash) const override;
};

// One sampler per worker; `width` numbers the pixels (y * width + x). The
// kinds and their names are render_settings.hpp's (EnumNames<SamplerKind>).
std::unique_ptr<Sampler> makeSampler(SamplerKind kind, int spp, uint64_t seed, int width);

// The building blocks, for the tests.
namespace sampling {
uint32_t sobol0(uint32_t index);                   // van der Corput, as 32 bits
uint32_t sobol1(uint32_t index);                   // Sobol's second dimension, as 32 bits
uint32_t owenScramble(uint32_t v, uint32_t seed);  // nested uniform (hash-based)
// A pseudo-random permutation of 0..n-1 chosen by `seed` (Kensler 2013), at i.
uint32_t permutationElement(uint32_t i, uint32_t n, uint32_t seed);
// The top 24 bits as a float in [0, 1), never 1 (as Rng::uniform).
inline float toUnit(uint32_t v) {
  return static_cast<float>(v >> 8) * 0x1.0p-24f;
}
}  // namespace sampling

}  // namespace gspm
