#include "engine/sampler.hpp"

#include <cmath>
#include <stdexcept>

namespace gspm {

namespace sampling {

uint32_t sobol0(uint32_t index) {
  uint32_t v = index;  // reversing the bits is the identity matrix's product
  v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
  v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
  v = ((v >> 4) & 0x0F0F0F0Fu) | ((v & 0x0F0F0F0Fu) << 4);
  v = ((v >> 8) & 0x00FF00FFu) | ((v & 0x00FF00FFu) << 8);
  return (v >> 16) | (v << 16);
}

uint32_t sobol1(uint32_t index) {
  // Generator matrix of Sobol's second dimension: columns v_0 = 2^31,
  // v_j = v_{j-1} ^ (v_{j-1} >> 1) (the Pascal matrix mod 2).
  uint32_t r = 0;
  for (uint32_t v = 1u << 31; index != 0; index >>= 1, v ^= v >> 1)
    if (index & 1u) r ^= v;
  return r;
}

uint32_t owenScramble(uint32_t v, uint32_t seed) {
  // Nested uniform scrambling by hashing (Burley 2020, "Practical hash-based
  // Owen scrambling"): in bit-reversed order, adding the seed and xor-ing
  // with products by even constants changes each bit only as a function of
  // the bits below it, i.e. of the bits above it in v. So every dyadic
  // interval's two halves are swapped or not depending on the interval alone:
  // an Owen scramble, at a few operations instead of a loop over 32 bits.
  v = sobol0(v);  // bit reversal
  v += seed;
  v ^= v * 0x6c50b47cu;
  v ^= v * 0xb82f1e52u;
  v ^= v * 0xc7afe638u;
  v ^= v * 0x8d22f6e6u;
  return sobol0(v);
}

uint32_t permutationElement(uint32_t i, uint32_t n, uint32_t p) {
  if (n <= 1) return 0;
  uint32_t w = n - 1;
  w |= w >> 1;
  w |= w >> 2;
  w |= w >> 4;
  w |= w >> 8;
  w |= w >> 16;
  do {  // a bijection on 0..w, cycle-walked until the value is below n
    i ^= p;
    i *= 0xe170893du;
    i ^= p >> 16;
    i ^= (i & w) >> 4;
    i ^= p >> 8;
    i *= 0x0929eb3fu;
    i ^= p >> 23;
    i ^= (i & w) >> 1;
    i *= 1u | p >> 27;
    i *= 0x6935fa69u;
    i ^= (i & w) >> 11;
    i *= 0x74dcb303u;
    i ^= (i & w) >> 2;
    i *= 0x9e501cc3u;
    i ^= (i & w) >> 2;
    i *= 0xc860a3dfu;
    i &= w;
    i ^= i >> 5;
  } while (i >= n);
  return (i + p) % n;
}

}  // namespace sampling

using namespace sampling;

void IndependentSampler::startPixelSample(int x, int y, int index) {
  // One stream per pixel, from the pixel's index, continued across its
  // samples (what the render loop did before the samplers).
  if (index == 0 && rng_ == &own_)
    own_ = Rng(seed_, RngDomain::Pixel, static_cast<uint64_t>(y) * width_ + x);
}

void DimensionSampler::startPixelSample(int x, int y, int index) {
  const uint64_t pixel = static_cast<uint64_t>(y) * width_ + x;
  if (index == 0 || pixel != pixel_) rng_ = Rng(seed_, RngDomain::Pixel, pixel);
  pixel_ = pixel;
  index_ = static_cast<uint32_t>(index);
  dimension_ = 0;
}

uint64_t DimensionSampler::hashOf(int dimension) const {
  return mix64(mix64(seed_ ^ 0x5A4D504Cull) ^ mix64(pixel_ * 64u + uint64_t(dimension)));
}

Vec2 DimensionSampler::getPixel2D() {
  // Always dimensions 0 and 1, whatever was asked before.
  dimension_ = 2;
  return pixel2D(index_, hashOf(0));
}

float DimensionSampler::get1D() {
  if (dimension_ >= kMaxDimensions) return rng_.uniform();
  return sample1D(index_, hashOf(dimension_++));
}

Vec2 DimensionSampler::get2D() {
  if (dimension_ + 1 >= kMaxDimensions) {
    const float a = rng_.uniform(), b = rng_.uniform();
    return {a, b};
  }
  const uint64_t h = hashOf(dimension_);
  dimension_ += 2;
  return sample2D(index_, h);
}

namespace {

// Two strata counts a x b = n, a the largest divisor of n not above sqrt(n).
int gridColumns(int n) {
  int a = static_cast<int>(std::sqrt(double(n)));
  while (a > 1 && n % a != 0) --a;
  return std::max(a, 1);
}

float jitter(uint64_t hash, uint32_t index, uint64_t which) {
  return toUnit(static_cast<uint32_t>(mix64(hash ^ mix64(uint64_t(index) * 4 + which)) >> 32));
}

}  // namespace

float StratifiedSampler::sample1D(uint32_t index, uint64_t hash) const {
  const uint32_t n = static_cast<uint32_t>(spp_);
  const uint32_t stratum = permutationElement(index % n, n, static_cast<uint32_t>(hash));
  return std::min((float(stratum) + jitter(hash, index, 0)) / float(n), 0x1.fffffep-1f);
}

Vec2 StratifiedSampler::sample2D(uint32_t index, uint64_t hash) const {
  const int a = gridColumns(spp_), b = spp_ / a;
  const uint32_t n = static_cast<uint32_t>(spp_);
  const uint32_t stratum = permutationElement(index % n, n, static_cast<uint32_t>(hash));
  const float x = (float(stratum % uint32_t(a)) + jitter(hash, index, 1)) / float(a);
  const float y = (float(stratum / uint32_t(a)) + jitter(hash, index, 2)) / float(b);
  return {std::min(x, 0x1.fffffep-1f), std::min(y, 0x1.fffffep-1f)};
}

float SobolSampler::sample1D(uint32_t index, uint64_t hash) const {
  const uint32_t i = permutationElement(index, static_cast<uint32_t>(spp_), uint32_t(hash));
  return toUnit(owenScramble(sobol0(i), static_cast<uint32_t>(hash >> 32)));
}

Vec2 SobolSampler::sample2D(uint32_t index, uint64_t hash) const {
  const uint32_t i = permutationElement(index, static_cast<uint32_t>(spp_), uint32_t(hash));
  const uint64_t h2 = mix64(hash);
  return {toUnit(owenScramble(sobol0(i), static_cast<uint32_t>(hash >> 32))),
          toUnit(owenScramble(sobol1(i), static_cast<uint32_t>(h2 >> 32)))};
}

Vec2 SobolSampler::pixel2D(uint32_t index, uint64_t hash) const {
  const uint64_t h2 = mix64(hash);
  return {toUnit(owenScramble(sobol0(index), static_cast<uint32_t>(hash >> 32))),
          toUnit(owenScramble(sobol1(index), static_cast<uint32_t>(h2 >> 32)))};
}

std::unique_ptr<Sampler> makeSampler(SamplerKind kind, int spp, uint64_t seed, int width) {
  switch (kind) {
    case SamplerKind::Independent:
      return std::make_unique<IndependentSampler>(seed, width);
    case SamplerKind::Stratified:
      return std::make_unique<StratifiedSampler>(spp, seed, width);
    case SamplerKind::Sobol:
      return std::make_unique<SobolSampler>(spp, seed, width);
  }
  throw std::invalid_argument("makeSampler: not a SamplerKind");
}

}  // namespace gspm
