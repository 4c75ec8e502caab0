#include "gather/polygon_soup.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <unordered_map>

namespace gspm {

namespace {

// Two triangles merge into a quad only if the fourth vertex lies this close
// to the first triangle's plane, relative to the quad's size, or within the
// rounding of float coordinates of its magnitude (a small quad far from the
// origin, such as a fine sphere's, is planar only to that rounding).
constexpr double kCoplanarTolerance = 1e-6;
constexpr double kCoordinateRoundings = 8.0;

struct Tri {
  uint32_t v[3];  // welded vertex indices
  Vec3 normal;
  uint32_t id;
};

// Bit pattern of a position, with -0 taken as +0 (they are the same point).
struct PositionKey {
  uint32_t bits[3];
  bool operator==(const PositionKey& o) const { return std::memcmp(bits, o.bits, 12) == 0; }
};
struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    uint64_t h = 0x9E3779B97F4A7C15ull;
    for (uint32_t b : k.bits) h = (h ^ b) * 0xBF58476D1CE4E5B9ull;
    return size_t(h ^ (h >> 31));
  }
};
PositionKey keyOf(const Vec3& p) {
  PositionKey k;
  for (int i = 0; i < 3; ++i) {
    const float x = p[i] == 0.0f ? 0.0f : p[i];
    std::memcpy(&k.bits[i], &x, 4);
  }
  return k;
}

}  // namespace

std::vector<SoupPolygon> buildPolygonSoup(const Scene& scene) {
  // Distinct vertex positions, and the valid triangles on them.
  std::vector<Tri> tris;
  std::vector<Vec3> verts;
  std::unordered_map<PositionKey, uint32_t, PositionHash> vertexIndex;
  vertexIndex.reserve(scene.triangleCount());
  auto vertexOf = [&](const Vec3& p) {
    const auto [it, inserted] = vertexIndex.try_emplace(keyOf(p), uint32_t(verts.size()));
    if (inserted) verts.push_back(p);
    return it->second;
  };
  tris.reserve(scene.triangleCount());
  for (uint32_t i = 0; i < scene.triangleCount(); ++i) {
    const Vec3 a = scene.vertex(i, 0), b = scene.vertex(i, 1), c = scene.vertex(i, 2);
    // Zero-area and non-finite triangles can be hit by neither gather.
    if (!(scene.triangleArea[i] > 0.0f) || !isFinite(a) || !isFinite(b) || !isFinite(c)) continue;
    // The plane's normal as Embree forms it, so that a plane through o gives
    // c = 0 exactly in both gathers (o on a wall's plane: the wall is edge-on).
    const glm::dvec3 da(a), db(b), dc(c);
    const Vec3 normal(glm::cross(db - da, dc - da));
    if (!(glm::length(normal) > 0.0f) || !isFinite(normal)) continue;
    tris.push_back(Tri{{vertexOf(a), vertexOf(b), vertexOf(c)}, normal, i});
  }

  // Every triangle's edges, sorted by edge and then by triangle: the
  // triangles on an edge are one range, in scene order.
  struct EdgeUse {
    uint64_t edge;
    uint32_t tri;
  };
  std::vector<EdgeUse> uses;
  uses.reserve(3 * tris.size());
  auto edgeKey = [](uint32_t p, uint32_t q) {
    return uint64_t(std::min(p, q)) << 32 | uint64_t(std::max(p, q));
  };
  for (uint32_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) uses.push_back({edgeKey(tris[t].v[k], tris[t].v[(k + 1) % 3]), t});
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& a, const EdgeUse& b) {
    return a.edge != b.edge ? a.edge < b.edge : a.tri < b.tri;
  });

  // Merge pairs sharing an edge (greedily, in scene order) where the fourth
  // vertex is on the first triangle's plane and the quad is strictly convex:
  // its diagonals P-Q and R_A-R_B cross.
  std::vector<SoupPolygon> polygons;
  polygons.reserve(tris.size());
  std::vector<bool> merged(tris.size(), false);
  for (uint32_t t = 0; t < tris.size(); ++t) {
    if (merged[t]) continue;
    const Tri& A = tris[t];
    uint32_t vertex[4] = {A.v[0], A.v[1], A.v[2], A.v[2]};
    SoupPolygon poly{};
    poly.normal = A.normal;
    poly.count = 3;
    poly.id[0] = poly.id[1] = A.id;
    merged[t] = true;
    for (int k = 0; k < 3 && poly.count == 3; ++k) {
      const uint32_t p = A.v[k], q = A.v[(k + 1) % 3], r = A.v[(k + 2) % 3];
      const uint64_t key = edgeKey(p, q);
      auto it = std::lower_bound(uses.begin(), uses.end(), key,
                                 [](const EdgeUse& e, uint64_t k2) { return e.edge < k2; });
      for (; it != uses.end() && it->edge == key; ++it) {
        const uint32_t u = it->tri;
        if (merged[u]) continue;
        const Tri& B = tris[u];
        uint32_t s = UINT32_MAX;
        for (uint32_t w : B.v)
          if (w != p && w != q) s = w;
        if (s == UINT32_MAX || s == r) continue;
        const glm::dvec3 P(verts[p]), Q(verts[q]), RA(verts[r]), RB(verts[s]);
        const glm::dvec3 n = glm::normalize(glm::cross(Q - P, RA - P));
        const double size =
            std::max({glm::length(Q - P), glm::length(RA - P), glm::length(RB - P)});
        const double magnitude = std::max({std::abs(P.x), std::abs(P.y), std::abs(P.z),
                                           std::abs(RB.x), std::abs(RB.y), std::abs(RB.z)});
        const double tolerance =
            kCoplanarTolerance * size +
            kCoordinateRoundings * double(std::numeric_limits<float>::epsilon()) * magnitude;
        if (!(std::abs(glm::dot(n, RB - P)) <= tolerance)) continue;
        // Opposite sides of the diagonal P-Q, and P, Q on opposite sides of R_A-R_B.
        const double sideA = glm::dot(n, glm::cross(Q - P, RA - P)),
                     sideB = glm::dot(n, glm::cross(Q - P, RB - P));
        const double sideP = glm::dot(n, glm::cross(RB - RA, P - RA)),
                     sideQ = glm::dot(n, glm::cross(RB - RA, Q - RA));
        if (!(sideA * sideB < 0.0) || !(sideP * sideQ < 0.0)) continue;
        vertex[0] = p;
        vertex[1] = r;
        vertex[2] = q;
        vertex[3] = s;
        poly.id[1] = B.id;
        poly.count = 4;
        merged[u] = true;
        break;
      }
    }
    for (int k = 0; k < 4; ++k) {
      poly.vertex[k] = verts[vertex[k]];
      if (vertex[k] == A.v[0]) poly.planeVertex = uint32_t(k);
    }
    if (poly.count == 3) poly.planeVertex = 0;
    polygons.push_back(poly);
  }
  return polygons;
}

}  // namespace gspm
