// Deterministic random numbers. Every stream is derived from a global index
// (seed, purpose, pixel or photon number), never from thread identity, so an
// image or a photon map is the same for any thread count.
#pragma once

#include <cstdint>

namespace gspm {

inline uint64_t mix64(uint64_t x) {  // splitmix64 finaliser
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// What a stream is for, so that two purposes never share numbers.
enum class RngDomain : uint64_t {
  Pixel = 1,
  Photon = 2,
  CausticPhoton = 3,
  GatherPoints = 4,
  Test = 5
};

// PCG32 (O'Neill 2014): small state, good statistics, cheap to seed per index.
class Rng {
 public:
  Rng(uint64_t seed, RngDomain domain, uint64_t index) {
    const uint64_t stream = mix64(seed ^ mix64(static_cast<uint64_t>(domain) * 0x100000001B3ull));
    inc_ = (mix64(stream + index) << 1u) | 1u;
    state_ = 0;
    next();
    state_ += mix64(index ^ stream);
    next();
  }

  uint32_t next() {
    const uint64_t old = state_;
    state_ = old * 6364136223846793005ull + inc_;
    const uint32_t xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
    const uint32_t rot = static_cast<uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((-rot) & 31u));
  }
  // Uniform in [0, 1), never 1.
  float uniform() { return static_cast<float>(next() >> 8) * 0x1.0p-24f; }
  double uniformDouble() {
    const uint64_t hi = next(), lo = next();
    return static_cast<double>(((hi << 32) | lo) >> 11) * 0x1.0p-53;
  }
  uint32_t below(uint32_t n) {
    return static_cast<uint32_t>((static_cast<uint64_t>(next()) * n) >> 32);
  }

 private:
  uint64_t state_ = 0;
  uint64_t inc_ = 1;
};

}  // namespace gspm
