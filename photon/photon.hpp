// The stored photon: one diffuse hit of a light path, 32 bytes. Position and
// power stay float (the map's sums must conserve power exactly); the incoming
// direction and the surface normal are octahedral-packed unit vectors, and
// the normal word also carries the path tag and the diffuse-bounce count.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "engine/math.hpp"

namespace gspm {

// What kind of light path delivered a photon, relative to the surface it is
// stored on. Direct + Caustic + Indirect is all the light at a diffuse point;
// the photon integrator computes the first by light sampling, reads the second
// from the caustic map and only the third from the global map.
enum class PhotonPath : uint8_t {
  Direct = 0,    // light -> this surface (first hit)
  Caustic = 1,   // light -> specular+ -> this surface
  Indirect = 2,  // at least one diffuse bounce before this surface
};

namespace octahedral {

// Unit vector -> point of [-1, 1]^2 (Meyer et al. 2010).
inline Vec2 encode(const Vec3& v) {
  const float l1 = std::abs(v.x) + std::abs(v.y) + std::abs(v.z);
  Vec2 p(v.x / l1, v.y / l1);
  if (v.z < 0.0f) {
    const Vec2 folded((1.0f - std::abs(p.y)) * (p.x >= 0.0f ? 1.0f : -1.0f),
                      (1.0f - std::abs(p.x)) * (p.y >= 0.0f ? 1.0f : -1.0f));
    p = folded;
  }
  return p;
}
inline Vec3 decode(const Vec2& e) {
  Vec3 v(e.x, e.y, 1.0f - std::abs(e.x) - std::abs(e.y));
  const float t = std::max(-v.z, 0.0f);
  v.x += v.x >= 0.0f ? -t : t;
  v.y += v.y >= 0.0f ? -t : t;
  return glm::normalize(v);
}
// Quantise a [-1, 1] coordinate to `bits` bits, rounding to nearest.
inline uint32_t quantise(float x, int bits) {
  const float scale = static_cast<float>((1u << bits) - 1u);
  return static_cast<uint32_t>((std::clamp(x, -1.0f, 1.0f) * 0.5f + 0.5f) * scale + 0.5f);
}
inline float dequantise(uint32_t q, int bits) {
  const float scale = static_cast<float>((1u << bits) - 1u);
  return static_cast<float>(q) / scale * 2.0f - 1.0f;
}

}  // namespace octahedral

struct Photon {
  Vec3 position{0.0f};
  Color power{0.0f};
  uint32_t packedDirection = 0;  // 16:16 octahedral: unit vector back toward where it came from
  uint32_t packedNormal = 0;     // 12:12 octahedral normal | 2-bit path tag | 6-bit bounce

  static constexpr int kNormalBits = 12;
  static constexpr uint32_t kMaxBounce = 63;

  void setDirection(const Vec3& wi) {
    const Vec2 e = octahedral::encode(wi);
    packedDirection = octahedral::quantise(e.x, 16) | (octahedral::quantise(e.y, 16) << 16);
  }
  Vec3 direction() const {
    return octahedral::decode(Vec2(octahedral::dequantise(packedDirection & 0xFFFFu, 16),
                                   octahedral::dequantise(packedDirection >> 16, 16)));
  }
  // n: the surface normal on the side the photon arrived from; bounce: the
  // number of the diffuse hit along the path (1 = first surface hit).
  void setNormalAndPath(const Vec3& n, PhotonPath path, uint32_t bounce) {
    const Vec2 e = octahedral::encode(n);
    packedNormal = octahedral::quantise(e.x, kNormalBits) |
                   (octahedral::quantise(e.y, kNormalBits) << kNormalBits) |
                   (static_cast<uint32_t>(path) << 24) | (std::min(bounce, kMaxBounce) << 26);
  }
  Vec3 normal() const {
    constexpr uint32_t mask = (1u << kNormalBits) - 1u;
    return octahedral::decode(
        Vec2(octahedral::dequantise(packedNormal & mask, kNormalBits),
             octahedral::dequantise((packedNormal >> kNormalBits) & mask, kNormalBits)));
  }
  PhotonPath path() const { return static_cast<PhotonPath>((packedNormal >> 24) & 3u); }
  uint32_t bounce() const { return packedNormal >> 26; }
};
static_assert(sizeof(Photon) == 32, "photons are stored compactly");

}  // namespace gspm
