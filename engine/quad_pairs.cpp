#include "engine/quad_pairs.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <unordered_map>

#include "engine/scene.hpp"

namespace gspm {

namespace {

// Two triangles pair only if the fourth vertex lies this close to the first
// triangle's plane, relative to the quad's size, or within the rounding of
// float coordinates of its magnitude (a small quad far from the origin, such
// as a fine sphere's, is planar only to that rounding).
constexpr double kCoplanarTolerance = 1e-6;
constexpr double kCoordinateRoundings = 8.0;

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

bool isProjectableTriangle(const Scene& scene, uint32_t i) {
  const Vec3 a = scene.vertex(i, 0), b = scene.vertex(i, 1), c = scene.vertex(i, 2);
  if (!(scene.triangleArea[i] > 0.0f) || !isFinite(a) || !isFinite(b) || !isFinite(c)) return false;
  const glm::dvec3 da(a), db(b), dc(c);
  const Vec3 normal(glm::cross(db - da, dc - da));
  return glm::length(normal) > 0.0f && isFinite(normal);
}

std::vector<uint32_t> pairQuads(const Scene& scene) {
  const auto count = static_cast<uint32_t>(scene.triangleCount());
  std::vector<uint32_t> partner(count);
  for (uint32_t t = 0; t < count; ++t) partner[t] = t;

  // Distinct vertex positions (welded by bit pattern), and the valid
  // triangles' corners on them.
  std::vector<Vec3> verts;
  std::vector<glm::uvec3> corner(count);
  std::vector<uint32_t> valid;
  std::unordered_map<PositionKey, uint32_t, PositionHash> vertexIndex;
  vertexIndex.reserve(count);
  valid.reserve(count);
  auto vertexOf = [&](const Vec3& p) {
    const auto [it, inserted] = vertexIndex.try_emplace(keyOf(p), uint32_t(verts.size()));
    if (inserted) verts.push_back(p);
    return it->second;
  };
  for (uint32_t i = 0; i < count; ++i) {
    if (!isProjectableTriangle(scene, i)) continue;
    corner[i] = {vertexOf(scene.vertex(i, 0)), vertexOf(scene.vertex(i, 1)),
                 vertexOf(scene.vertex(i, 2))};
    valid.push_back(i);
  }

  // Every valid triangle's edges, sorted by edge and then by triangle: the
  // triangles on an edge are one range, in scene order.
  struct EdgeUse {
    uint64_t edge;
    uint32_t tri;
  };
  std::vector<EdgeUse> uses;
  uses.reserve(3 * valid.size());
  auto edgeKey = [](uint32_t p, uint32_t q) {
    return uint64_t(std::min(p, q)) << 32 | uint64_t(std::max(p, q));
  };
  for (uint32_t t : valid)
    for (int k = 0; k < 3; ++k) uses.push_back({edgeKey(corner[t][k], corner[t][(k + 1) % 3]), t});
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& a, const EdgeUse& b) {
    return a.edge != b.edge ? a.edge < b.edge : a.tri < b.tri;
  });

  // Pair triangles of the same shape and material sharing an edge (greedily,
  // in scene order) where the fourth vertex is on the first triangle's plane and the quad is
  // strictly convex: its diagonals P-Q and R_A-R_B cross.
  std::vector<bool> taken(count, false);
  for (uint32_t t : valid) {
    if (taken[t]) continue;
    taken[t] = true;
    const glm::uvec3 A = corner[t];
    for (int k = 0; k < 3 && partner[t] == t; ++k) {
      const uint32_t p = A[k], q = A[(k + 1) % 3], r = A[(k + 2) % 3];
      const uint64_t key = edgeKey(p, q);
      auto it = std::lower_bound(uses.begin(), uses.end(), key,
                                 [](const EdgeUse& e, uint64_t k2) { return e.edge < k2; });
      for (; it != uses.end() && it->edge == key; ++it) {
        const uint32_t u = it->tri;
        if (taken[u] || scene.triangleMaterial[u] != scene.triangleMaterial[t] ||
            scene.triangleShape[u] != scene.triangleShape[t])
          continue;
        uint32_t s = UINT32_MAX;
        for (int j = 0; j < 3; ++j)
          if (corner[u][j] != p && corner[u][j] != q) s = corner[u][j];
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
        partner[t] = u;
        partner[u] = t;
        taken[u] = true;
        break;
      }
    }
  }
  return partner;
}

}  // namespace gspm
