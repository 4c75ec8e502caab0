#include "gather/polygon_soup.hpp"

#include "engine/quad_pairs.hpp"

namespace gspm {

std::vector<SoupPolygon> buildPolygonSoup(const Scene& scene) {
  const std::vector<uint32_t>& partner = scene.coplanarPartner;
  std::vector<SoupPolygon> polygons;
  polygons.reserve(scene.triangleCount());
  for (uint32_t t = 0; t < scene.triangleCount(); ++t) {
    // Zero-area and non-finite triangles can be hit by neither gather; the
    // second triangle of a quad is in its first's polygon.
    if (partner[t] < t || !isProjectableTriangle(scene, t)) continue;
    const Vec3 a = scene.vertex(t, 0), b = scene.vertex(t, 1), c = scene.vertex(t, 2);
    SoupPolygon poly{};
    // The plane's normal as Embree forms it, so that a plane through o gives
    // c = 0 exactly in both gathers (o on a wall's plane: the wall is edge-on).
    const glm::dvec3 da(a), db(b), dc(c);
    poly.normal = Vec3(glm::cross(db - da, dc - da));
    poly.id[0] = poly.id[1] = t;
    poly.count = 3;
    poly.planeVertex = 0;
    poly.vertex[0] = a;
    poly.vertex[1] = b;
    poly.vertex[2] = poly.vertex[3] = c;
    if (const uint32_t u = partner[t]; u != t) {
      // Triangles A = t and B = u share the edge P-Q of A; stored as P, R_A, Q, R_B.
      auto inB = [&](const Vec3& p) {
        return p == scene.vertex(u, 0) || p == scene.vertex(u, 1) || p == scene.vertex(u, 2);
      };
      const Vec3 A[3] = {a, b, c};
      int k = 0;
      while (!(inB(A[k]) && inB(A[(k + 1) % 3]))) ++k;
      const Vec3 P = A[k], Q = A[(k + 1) % 3];
      Vec3 RB = scene.vertex(u, 0);
      for (int j = 0; j < 3; ++j)
        if (scene.vertex(u, j) != P && scene.vertex(u, j) != Q) RB = scene.vertex(u, j);
      poly.vertex[0] = P;
      poly.vertex[1] = A[(k + 2) % 3];
      poly.vertex[2] = Q;
      poly.vertex[3] = RB;
      poly.id[1] = u;
      poly.count = 4;
      // Where triangle A's first corner went: vertex 0 (k = 0), 2 (k = 2) or 1.
      poly.planeVertex = k == 0 ? 0u : k == 2 ? 2u : 1u;
    }
    polygons.push_back(poly);
  }
  return polygons;
}

}  // namespace gspm
