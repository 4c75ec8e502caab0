// The allowed values of the render settings that both the scene file and the
// command line set (the scene's "render" block and camera resolution; gspm's
// --spp, --k, --photons, --seed, --max-radius, --resolution ...): one table,
// read by the scene loader and by apps/scene_flags.cpp, so that whatever one
// accepts the other accepts too, and both say the same range.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

namespace gspm {

struct IntRange {
  int64_t lo = 0, hi = 0;
  constexpr bool contains(int64_t v) const { return v >= lo && v <= hi; }
  std::string text() const;  // "1..1048576"
};

namespace settings {

inline constexpr IntRange kSpp{1, int64_t(1) << 20};
// gathers_per_pixel: 0 (every sample) or 1..; above spp it means spp.
inline constexpr IntRange kGathersPerPixel{0, int64_t(1) << 20};
inline constexpr IntRange kMaxDepth{1, std::numeric_limits<int32_t>::max()};  // scene file only
inline constexpr IntRange kPhotons{0, int64_t(1) << 34};  // photons and caustic_photons
inline constexpr IntRange kK{1, 100000};
inline constexpr IntRange kResolution{1, 16384};  // width and height each
// seed: every uint64, 0..2^64-1.
inline constexpr uint64_t kSeedMax = std::numeric_limits<uint64_t>::max();
// max_radius: 0 (automatic: 5% of the scene's diagonal) or a positive value
// that stays positive and finite in float (the photon map's type): a value
// below float's smallest normal number used to round to 0, the automatic radius.
inline constexpr double kMaxRadiusLo = double(std::numeric_limits<float>::min());
inline constexpr double kMaxRadiusHi = double(std::numeric_limits<float>::max());

// Emitted radiance, each component, in the scene file ("radiance") and in
// MTL files (Ke). Far above any physical light (the sun is about 2e9 cd/m^2),
// and low enough that a light's power (radiance x area x pi, in float) and a
// pixel's sum of samples stay finite: at 1e38 they overflowed to Inf.
inline constexpr double kRadianceMax = 1e15;

bool maxRadiusAllowed(double r);  // false for NaN
// "0 (automatic) or in [1.17549435e-38, 3.40282347e+38]"
std::string maxRadiusRangeText();
// "0..18446744073709551615"
std::string seedRangeText();

}  // namespace settings

// A setting given as text (a command-line value) read into its value. Each
// returns "" when the text is a value in range, else what is wrong, e.g.
// "must be an integer in 1..1048576, got 'abc'" or "must be in 1..1048576,
// got 0". Integers are decimal; an integral number such as 2e5 is accepted as
// the scene file accepts it.
std::string parseIntSetting(const std::string& text, const IntRange& range, int64_t& out);
std::string parseSeedSetting(const std::string& text, uint64_t& out);
std::string parseMaxRadiusSetting(const std::string& text, double& out);

}  // namespace gspm
