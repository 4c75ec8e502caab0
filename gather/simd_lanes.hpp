// The one SIMD dialect of the projection gather: kBlock lanes of a scalar
// and of a same-width integer as GCC's vector extensions (GCC only:
// __builtin_shuffle has no Clang counterpart of the same name; one AVX
// register of floats in the x86-64-v3 kernels, two SSE registers in the
// baseline ones: cpu_isa.hpp), with unaligned loads and stores through memcpy.
#pragma once

#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace gspm::simd {

// Lines (or samples, or box corners) processed together.
inline constexpr int kBlock = 8;

template <typename Real>
struct Lanes;
template <>
struct Lanes<float> {
  typedef float V __attribute__((vector_size(kBlock * sizeof(float))));
  typedef int32_t I __attribute__((vector_size(kBlock * sizeof(int32_t))));
  static V lanes() { return V{0, 1, 2, 3, 4, 5, 6, 7}; }
};
template <>
struct Lanes<double> {
  typedef double V __attribute__((vector_size(kBlock * sizeof(double))));
  typedef int64_t I __attribute__((vector_size(kBlock * sizeof(int64_t))));
  static V lanes() { return V{0, 1, 2, 3, 4, 5, 6, 7}; }
};
typedef int32_t I32 __attribute__((vector_size(kBlock * sizeof(int32_t))));
typedef uint32_t U32 __attribute__((vector_size(kBlock * sizeof(uint32_t))));
typedef float F32 __attribute__((vector_size(kBlock * sizeof(float))));

template <typename T>
inline T load(const void* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <typename T>
inline void store(void* p, const T& v) {
  std::memcpy(p, &v, sizeof v);
}
template <typename I>
inline I32 mask32(const I& m) {
  if constexpr (sizeof(I) == sizeof(I32))
    return m;
  else
    return __builtin_convertvector(m, I32);
}

// a * x + b as one multiply and one add, which GCC fuses into one FMA in the
// x86-64-v3 kernels and nowhere else: one product and one sum leave it no
// choice, so every copy of a formula written with it rounds alike in one ISA
// wherever it is inlined (GCC's contraction of a * u + b * v + c, which
// product it fuses, depends on the context).
template <typename V, typename Real>
inline V fmadd(Real a, const V& x, const V& b) {
  return a * x + b;
}

// Bit q set where lane q of the mask is true: SSE's movemask on each half
// (every x86-64 CPU has it; under GSPM_TARGET_V3 GCC makes it AVX), else a
// loop over the lanes.
template <typename I>
inline unsigned laneBits(const I& m) {
#if defined(__SSE2__)
  if constexpr (sizeof(I) == 32 && sizeof(m[0]) == 4) {
    __m128 half[2];
    std::memcpy(half, &m, sizeof half);
    return unsigned(_mm_movemask_ps(half[0])) | unsigned(_mm_movemask_ps(half[1])) << 4;
  } else
#endif
  {
    unsigned bits = 0u;
    for (int q = 0; q < kBlock; ++q) bits |= unsigned(m[q] != 0) << q;
    return bits;
  }
}

// Smallest and largest lane, by halving (three shuffles).
template <typename V>
inline auto minLane(V x) {
  using I = decltype(x < x);
  x = __builtin_shuffle(x, I{4, 5, 6, 7, 0, 1, 2, 3}) < x
          ? __builtin_shuffle(x, I{4, 5, 6, 7, 0, 1, 2, 3})
          : x;
  x = __builtin_shuffle(x, I{2, 3, 0, 1, 6, 7, 4, 5}) < x
          ? __builtin_shuffle(x, I{2, 3, 0, 1, 6, 7, 4, 5})
          : x;
  x = __builtin_shuffle(x, I{1, 0, 3, 2, 5, 4, 7, 6}) < x
          ? __builtin_shuffle(x, I{1, 0, 3, 2, 5, 4, 7, 6})
          : x;
  return x[0];
}
template <typename V>
inline auto maxLane(V x) {
  using I = decltype(x < x);
  x = __builtin_shuffle(x, I{4, 5, 6, 7, 0, 1, 2, 3}) > x
          ? __builtin_shuffle(x, I{4, 5, 6, 7, 0, 1, 2, 3})
          : x;
  x = __builtin_shuffle(x, I{2, 3, 0, 1, 6, 7, 4, 5}) > x
          ? __builtin_shuffle(x, I{2, 3, 0, 1, 6, 7, 4, 5})
          : x;
  x = __builtin_shuffle(x, I{1, 0, 3, 2, 5, 4, 7, 6}) > x
          ? __builtin_shuffle(x, I{1, 0, 3, 2, 5, 4, 7, 6})
          : x;
  return x[0];
}

}  // namespace gspm::simd
