#include "gather/cpu_isa.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace gspm {

bool cpuHas(Isa isa) {
  if (isa == Isa::X86_64) return true;
#if GSPM_HAVE_V3
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
         __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") &&
         __builtin_cpu_supports("popcnt") && __builtin_cpu_supports("sse4.2");
#else
  return false;
#endif
}

namespace {

Isa chooseIsa() {
  const bool v3 = cpuHas(Isa::X86_64_V3);
  const char* forced = std::getenv("GSPM_ISA");
  if (forced == nullptr || *forced == '\0') return v3 ? Isa::X86_64_V3 : Isa::X86_64;
  const std::string name = forced;
  if (name == isaName(Isa::X86_64)) return Isa::X86_64;
  if (name == isaName(Isa::X86_64_V3)) {
    if (!v3)
      throw std::runtime_error(
          "GSPM_ISA=x86-64-v3, but this CPU lacks AVX2/FMA (or this build "
          "is not for x86-64): unset it or use x86-64");
    return Isa::X86_64_V3;
  }
  throw std::runtime_error("GSPM_ISA=" + name + ": unknown; use x86-64 or x86-64-v3 (or unset it)");
}

}  // namespace

Isa activeIsa() {
  static const Isa isa = chooseIsa();
  return isa;
}

std::string_view isaName(Isa isa) {
  return isa == Isa::X86_64_V3 ? "x86-64-v3" : "x86-64";
}

void checkIsaEnvironment() {
  activeIsa();
}

}  // namespace gspm
