// Small math vocabulary shared by every gspm library: vectors, rays, frames.
#pragma once

#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <limits>

namespace gspm {

using Vec2 = glm::vec2;
using Vec3 = glm::vec3;
using Color = glm::vec3;  // linear RGB radiance or power

inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kInvPi = 1.0f / kPi;
inline constexpr float kInfinity = std::numeric_limits<float>::infinity();
inline constexpr uint32_t kNoTriangle = 0xFFFFFFFFu;

struct Ray {
  Vec3 origin{0.0f};
  Vec3 dir{0.0f, 0.0f, 1.0f};  // need not be unit length; t is in units of |dir|
  float tnear = 0.0f;
  float tfar = kInfinity;
};

inline float luminance(const Color& c) {
  return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}
inline float maxComponent(const Color& c) {
  return std::max(c.r, std::max(c.g, c.b));
}
inline bool isFinite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Orthonormal frame (t, b, n). Built without branches on the sign of n.z
// (Duff et al. 2017), so nearby normals give nearby frames.
template <typename T>
struct BasicFrame {
  using V = glm::vec<3, T>;
  V t, b, n;

  static BasicFrame fromNormal(const V& normal) {
    BasicFrame f;
    f.n = normal;
    const T sign = std::copysign(T(1), normal.z);
    const T a = T(-1) / (sign + normal.z);
    const T c = normal.x * normal.y * a;
    f.t = V(T(1) + sign * normal.x * normal.x * a, sign * c, -sign * normal.x);
    f.b = V(c, sign + normal.y * normal.y * a, -normal.y);
    return f;
  }
  // The same frame turned by angle phi about n (the gather's anti-aliasing rotation).
  BasicFrame rotated(T phi) const {
    const T c = std::cos(phi), s = std::sin(phi);
    BasicFrame f;
    f.n = n;
    f.t = c * t + s * b;
    f.b = -s * t + c * b;
    return f;
  }
  V toLocal(const V& w) const { return V(glm::dot(w, t), glm::dot(w, b), glm::dot(w, n)); }
  V toWorld(const V& l) const { return l.x * t + l.y * b + l.z * n; }
};
using Frame = BasicFrame<float>;

// Cosine-distributed direction in local coordinates (z up); pdf = cos(theta)/pi.
inline Vec3 cosineHemisphere(float u1, float u2) {
  const float r = std::sqrt(u1);
  const float phi = 2.0f * kPi * u2;
  return Vec3(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1.0f - u1)));
}

}  // namespace gspm
