#include "engine/bsdf.hpp"

#include <algorithm>
#include <cmath>

namespace gspm {

Color Bsdf::f(const SurfaceHit&) const {
  return Color(0.0f);
}

float fresnelDielectric(float cosI, float etaI, float etaT) {
  cosI = std::clamp(cosI, 0.0f, 1.0f);
  const float sinT = etaI / etaT * std::sqrt(std::max(0.0f, 1.0f - cosI * cosI));
  if (sinT >= 1.0f) return 1.0f;  // total internal reflection
  const float cosT = std::sqrt(std::max(0.0f, 1.0f - sinT * sinT));
  const float rs = (etaI * cosI - etaT * cosT) / (etaI * cosI + etaT * cosT);
  const float rp = (etaT * cosI - etaI * cosT) / (etaT * cosI + etaI * cosT);
  return 0.5f * (rs * rs + rp * rp);
}

}  // namespace gspm
