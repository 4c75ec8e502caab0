// Lambert's polygon formula against closed forms and numerical integration.
#include "gather/lambert.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/rng.hpp"

namespace gspm {
namespace {

using glm::dvec3;

// Cosine-weighted solid angle of a triangle by the area integral
// int_T max(cos theta, 0) |N . p| / |p|^3 dA, midpoint rule on m^2 sub-triangles.
double integrateTriangle(const dvec3& a, const dvec3& b, const dvec3& c, const dvec3& n, int m) {
  const dvec3 cr = glm::cross(b - a, c - a);
  const double area = 0.5 * glm::length(cr);
  const dvec3 nn = glm::normalize(cr);
  const double cell = area / (double(m) * m);
  double sum = 0.0;
  auto f = [&](double s, double t) {
    const dvec3 p = a + s * (b - a) + t * (c - a);
    const double r = glm::length(p);
    return std::max(glm::dot(p, n) / r, 0.0) * std::abs(glm::dot(nn, p)) / (r * r * r);
  };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m - i; ++j) {
      sum += f((i + 1.0 / 3) / m, (j + 1.0 / 3) / m);                     // upward cell centroid
      if (j < m - i - 1) sum += f((i + 2.0 / 3) / m, (j + 2.0 / 3) / m);  // downward cell centroid
    }
  return sum * cell;
}

TEST(Lambert, WholeHemisphereIsPi) {
  const double s = 1e7;
  const std::vector<dvec3> square = {{-s, -s, 1}, {s, -s, 1}, {s, s, 1}, {-s, s, 1}};
  EXPECT_NEAR(cosineWeightedSolidAngle(square), M_PI, 1e-6);
  // A plane through the viewpoint, clipped to the upper half: nothing.
  const std::vector<dvec3> vertical = {{1, 0, -1}, {1, 0, 1}, {2, 0, 1}};
  EXPECT_NEAR(cosineWeightedSolidAngle(vertical), 0.0, 1e-15);
}

TEST(Lambert, RectangleAboveACornerMatchesTheClosedForm) {
  // Point below one corner of a parallel a x b rectangle at height c:
  // F = 1/(2 pi) [X/sqrt(1+X^2) atan(Y/sqrt(1+X^2)) + Y/sqrt(1+Y^2) atan(X/sqrt(1+Y^2))].
  for (const auto& [a, b, c] : std::vector<std::tuple<double, double, double>>{
           {1, 1, 1}, {2, 0.5, 1}, {0.01, 0.02, 3}, {50, 70, 0.1}}) {
    const double X = a / c, Y = b / c;
    const double F = (X / std::sqrt(1 + X * X) * std::atan(Y / std::sqrt(1 + X * X)) +
                      Y / std::sqrt(1 + Y * Y) * std::atan(X / std::sqrt(1 + Y * Y))) /
                     (2 * M_PI);
    const std::vector<dvec3> rect = {{0, 0, c}, {a, 0, c}, {a, b, c}, {0, b, c}};
    EXPECT_NEAR(cosineWeightedSolidAngle(rect), M_PI * F, 1e-12 * M_PI)
        << a << " " << b << " " << c;
  }
}

TEST(Lambert, TrianglesMatchNumericalIntegration) {
  Rng rng(1, RngDomain::Test, 0);
  auto r = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniformDouble(); };
  for (int i = 0; i < 24; ++i) {
    // Some above the horizon, some crossing it (clipped), any orientation.
    const double zlo = i % 2 ? -1.0 : 0.2;
    const dvec3 a(r(-2, 2), r(-2, 2), r(zlo, 2)), b(r(-2, 2), r(-2, 2), r(zlo, 2)),
        c(r(-2, 2), r(-2, 2), r(zlo, 2));
    const dvec3 n = glm::normalize(dvec3(r(-0.3, 0.3), r(-0.3, 0.3), 1.0));
    const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
    const double minDist = std::min({glm::length(a), glm::length(b), glm::length(c)});
    if (area < 0.2 || minDist < 0.5)
      continue;  // keep the integrand smooth enough for the midpoint rule
    const dvec3 tri[3] = {a, b, c};
    const double exact = cosineWeightedSolidAngle(tri, n);
    const double numeric = integrateTriangle(a, b, c, n, 500);
    EXPECT_NEAR(exact, numeric, 2e-3 * std::max(numeric, 0.01)) << "triangle " << i;
    const dvec3 reversed[3] = {c, b, a};
    EXPECT_NEAR(cosineWeightedSolidAngle(reversed, n), exact, 1e-13 * exact);
  }
}

}  // namespace
}  // namespace gspm
