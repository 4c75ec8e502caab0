// The one SIMD dialect of the projection gather: kBlock lanes of a scalar
// and of a same-width integer as GCC/Clang vector extensions (one AVX
// register of floats where the library is built for x86-64-v3, two SSE
// registers otherwise), with unaligned loads and stores through memcpy.
#pragma once

#include <cstdint>
#include <cstring>

#if defined(__AVX__)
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

// a * x + b rounded once where the CPU has FMA, else twice; the same
// wherever it is inlined (the compiler's own contraction of a * x + b
// depends on the context, and two copies of one formula must agree to the
// bit).
template <typename V, typename Real>
inline V fmadd(Real a, const V& x, const V& b) {
#if defined(__FMA__)
  if constexpr (sizeof(V) == 32 && sizeof(x[0]) == 4) {
    __m256 xv, bv;
    std::memcpy(&xv, &x, sizeof xv);
    std::memcpy(&bv, &b, sizeof bv);
    const __m256 r = _mm256_fmadd_ps(_mm256_set1_ps(float(a)), xv, bv);
    V out;
    std::memcpy(&out, &r, sizeof out);
    return out;
  } else if constexpr (sizeof(V) == 64 && sizeof(x[0]) == 8) {
    __m256d xv[2], bv[2], r[2];
    std::memcpy(xv, &x, sizeof xv);
    std::memcpy(bv, &b, sizeof bv);
    const __m256d av = _mm256_set1_pd(double(a));
    r[0] = _mm256_fmadd_pd(av, xv[0], bv[0]);
    r[1] = _mm256_fmadd_pd(av, xv[1], bv[1]);
    V out;
    std::memcpy(&out, r, sizeof out);
    return out;
  } else
#endif
  {
    return a * x + b;
  }
}

// Bit q set where lane q of the mask is true (one instruction with AVX;
// without it a loop over the lanes).
template <typename I>
inline unsigned laneBits(const I& m) {
#if defined(__AVX__)
  if constexpr (sizeof(I) == 32 && sizeof(m[0]) == 4) {
    __m256i x;
    std::memcpy(&x, &m, sizeof x);
    return unsigned(_mm256_movemask_ps(_mm256_castsi256_ps(x)));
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
