#include "gather/lambert.hpp"

#include <cmath>

#include "engine/error.hpp"

namespace gspm {

double cosineWeightedSolidAngle(std::span<const glm::dvec3> vertices, const glm::dvec3& normal) {
  constexpr size_t kMax = 64;
  GSPM_CHECK(vertices.size() <= kMax);
  // Clip to dot(q, n) >= 0 (Sutherland-Hodgman, one plane through the origin).
  glm::dvec3 poly[kMax + 1];
  size_t count = 0;
  const size_t nv = vertices.size();
  for (size_t i = 0; i < nv; ++i) {
    const glm::dvec3& p = vertices[i];
    const glm::dvec3& q = vertices[(i + 1) % nv];
    const double fp = glm::dot(p, normal), fq = glm::dot(q, normal);
    if (fp >= 0.0) poly[count++] = p;
    if ((fp >= 0.0) != (fq >= 0.0)) {
      // Interpolate from the endpoint nearer the plane, then put it on the plane.
      glm::dvec3 x = std::abs(fp) <= std::abs(fq) ? p + (fp / (fp - fq)) * (q - p)
                                                  : q + (fq / (fq - fp)) * (p - q);
      x -= glm::dot(x, normal) * normal;
      poly[count++] = x;
    }
    if (count > kMax) break;
  }
  if (count < 3) return 0.0;

  // E = 1/2 |sum_j theta_j (n . g_j)|, g_j the unit normal of the plane
  // through the origin and edge j, theta_j the angle the edge subtends.
  double sum = 0.0;
  for (size_t j = 0; j < count; ++j) {
    const glm::dvec3& a = poly[j];
    const glm::dvec3& b = poly[(j + 1) % count];
    const glm::dvec3 cr = glm::cross(a, b);
    const double len = glm::length(cr);
    if (!(len > 0.0)) continue;  // edge through the viewpoint or of zero length
    const double theta = std::atan2(len, glm::dot(a, b));
    sum += theta * glm::dot(cr, normal) / len;
  }
  return std::min(0.5 * std::abs(sum), M_PI);
}

Color unoccludedEmitterIrradiance(const Scene& scene, const Vec3& x, const Vec3& n) {
  const glm::dvec3 o(x), nn(n);
  glm::dvec3 e(0.0);
  for (uint32_t tri = 0; tri < scene.triangleCount(); ++tri) {
    const Material& m = scene.materialOf(tri);
    if (!m.isEmissive() || !(scene.triangleArea[tri] > 0.0f)) continue;
    const glm::dvec3 q[3] = {glm::dvec3(scene.vertex(tri, 0)) - o,
                             glm::dvec3(scene.vertex(tri, 1)) - o,
                             glm::dvec3(scene.vertex(tri, 2)) - o};
    if (!(glm::dot(glm::dvec3(scene.faceNormal[tri]), -q[0]) > 0.0))
      continue;  // x is behind it: no light
    e += glm::dvec3(m.radiance) * cosineWeightedSolidAngle(std::span<const glm::dvec3>(q, 3), nn);
  }
  return Color(e);
}

}  // namespace gspm
