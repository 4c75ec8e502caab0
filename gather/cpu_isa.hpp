// Which instruction set the projection gather and the radiance lookup run
// with, chosen once per process from the CPU (as Embree picks its ISA):
// their kernels are compiled twice, for x86-64 (SSE2, every x86-64 CPU) and
// for x86-64-v3 (AVX2, FMA; GSPM_TARGET_V3 on the function), and the
// entry points branch on activeIsa(). GSPM_ISA=x86-64 in the environment
// forces the baseline (how CI tests it); GSPM_ISA=x86-64-v3 insists on AVX2.
#pragma once

#include <string_view>

namespace gspm {

enum class Isa { X86_64, X86_64_V3 };

// The ISA in use: the best the CPU has, unless GSPM_ISA says otherwise;
// throws (naming GSPM_ISA) on an unknown value or one the CPU lacks.
Isa activeIsa();
std::string_view isaName(Isa isa);  // "x86-64", "x86-64-v3"
bool cpuHas(Isa isa);               // whether this CPU (and build) can run it

// Checks GSPM_ISA up front, so that a bad value is a clear error at start.
void checkIsaEnvironment();

}  // namespace gspm

// The attribute that compiles one function for x86-64-v3 in a baseline
// translation unit. ISA flags only, no arch=: GCC then inlines baseline
// inline functions (glm, std, our headers) into it, where they get AVX2 too,
// while their out-of-line copies, shared with the rest of the program, stay
// baseline. Elsewhere than x86-64 there is only the baseline.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define GSPM_HAVE_V3 1
#define GSPM_TARGET_V3 \
  __attribute__((target("avx,avx2,fma,bmi,bmi2,f16c,lzcnt,movbe,popcnt,sse4.1,sse4.2,ssse3")))
#else
#define GSPM_HAVE_V3 0
#define GSPM_TARGET_V3
#endif
