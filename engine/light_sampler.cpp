#include "engine/light_sampler.hpp"

#include <algorithm>

namespace gspm {

LightSampler::LightSampler(const Scene& scene)
    : scene_(scene), pmfByTri_(scene.triangleCount(), 0.0f) {
  std::vector<double> weight;
  double total = 0.0;
  for (uint32_t t = 0; t < scene.triangleCount(); ++t) {
    const Material& m = scene.materialOf(t);
    if (!m.isEmissive() || scene.triangleArea[t] <= 0.0f) continue;
    const Color power = scene.triangleArea[t] * kPi * m.radiance;
    totalPower_ += power;
    emitters_.push_back(t);
    weight.push_back(static_cast<double>(luminance(power)) + 1e-30);
    total += weight.back();
  }
  double run = 0.0;
  for (size_t i = 0; i < emitters_.size(); ++i) {
    run += weight[i];
    cdf_.push_back(static_cast<float>(run / total));
    pmfByTri_[emitters_[i]] = static_cast<float>(weight[i] / total);
  }
  if (!cdf_.empty()) cdf_.back() = 1.0f;
}

LightSample LightSampler::sample(float u0, float u1, float u2) const {
  LightSample s;
  if (emitters_.empty()) return s;
  const size_t i = std::min<size_t>(std::upper_bound(cdf_.begin(), cdf_.end(), u0) - cdf_.begin(),
                                    emitters_.size() - 1);
  const uint32_t tri = emitters_[i];
  // Uniform point on the triangle (square-root parametrisation).
  const float su = std::sqrt(u1);
  const float b1 = su * (1.0f - u2), b2 = su * u2;
  s.triangle = tri;
  s.p = scene_.pointOn(tri, b1, b2);
  s.n = scene_.faceNormal[tri];
  s.radiance = scene_.materialOf(tri).radiance;
  s.pmf = pmfByTri_[tri];
  s.pdfArea = s.pmf / scene_.triangleArea[tri];
  return s;
}

float LightSampler::pdfArea(uint32_t tri) const {
  if (tri >= pmfByTri_.size() || pmfByTri_[tri] == 0.0f) return 0.0f;
  return pmfByTri_[tri] / scene_.triangleArea[tri];
}

}  // namespace gspm
