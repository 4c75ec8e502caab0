#include "engine/light_sampler.hpp"

#include <algorithm>

namespace gspm {

LightSampler::LightSampler(const Scene& scene)
    : scene_(scene),
      pick_(scene,
            [&](uint32_t t) {
              const Material& m = scene.materialOf(t);
              if (!m.isEmissive() || scene.triangleArea[t] <= 0.0f) return 0.0;
              // (+1e-30: an emitter of zero luminance stays in the list.)
              return double(luminance(scene.triangleArea[t] * kPi * m.radiance)) + 1e-30;
            }),
      pmfByTri_(scene.triangleCount(), 0.0f) {
  for (size_t k = 0; k < pick_.triangles().size(); ++k) {
    const uint32_t t = pick_.triangle(k);
    totalPower_ += scene.triangleArea[t] * kPi * scene.materialOf(t).radiance;
    pmfByTri_[t] = pick_.pmf(k);
  }
}

LightSample LightSampler::sample(float u0, float u1, float u2) const {
  LightSample s;
  if (pick_.empty()) return s;
  const uint32_t tri = pick_.triangle(pick_.pick(u0));
  const Barycentrics b = uniformTriangleBarycentrics(u1, u2);
  s.triangle = tri;
  s.p = scene_.pointOn(tri, b.b1, b.b2);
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
