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

// The valid triangles' corners welded by bit pattern, and their edges
// sorted by edge and then by triangle: the triangles on an edge are one
// range, in scene order.
struct EdgeUse {
  uint64_t edge;
  uint32_t tri;
};
uint64_t edgeKey(uint32_t p, uint32_t q) {
  return uint64_t(std::min(p, q)) << 32 | uint64_t(std::max(p, q));
}
struct WeldedMesh {
  std::vector<Vec3> verts;
  std::vector<glm::uvec3> corner;  // per scene triangle; only valid ones set
  std::vector<uint32_t> valid;     // projectable triangles, in scene order
  std::vector<EdgeUse> uses;
};

WeldedMesh weld(const Scene& scene) {
  const auto count = static_cast<uint32_t>(scene.triangleCount());
  WeldedMesh m;
  m.corner.resize(count);
  m.valid.reserve(count);
  std::unordered_map<PositionKey, uint32_t, PositionHash> vertexIndex;
  vertexIndex.reserve(count);
  auto vertexOf = [&](const Vec3& p) {
    const auto [it, inserted] = vertexIndex.try_emplace(keyOf(p), uint32_t(m.verts.size()));
    if (inserted) m.verts.push_back(p);
    return it->second;
  };
  for (uint32_t i = 0; i < count; ++i) {
    if (!isProjectableTriangle(scene, i)) continue;
    m.corner[i] = {vertexOf(scene.vertex(i, 0)), vertexOf(scene.vertex(i, 1)),
                   vertexOf(scene.vertex(i, 2))};
    m.valid.push_back(i);
  }
  m.uses.reserve(3 * m.valid.size());
  for (uint32_t t : m.valid)
    for (int k = 0; k < 3; ++k)
      m.uses.push_back({edgeKey(m.corner[t][k], m.corner[t][(k + 1) % 3]), t});
  std::sort(m.uses.begin(), m.uses.end(), [](const EdgeUse& a, const EdgeUse& b) {
    return a.edge != b.edge ? a.edge < b.edge : a.tri < b.tri;
  });
  return m;
}

// Whether triangle A = (P, Q, R_A) and the triangle B across its edge P-Q,
// whose third corner is R_B, form a quad: R_B on A's plane and the quad
// strictly convex (its diagonals P-Q and R_A-R_B cross).
bool formQuad(const glm::dvec3& P, const glm::dvec3& Q, const glm::dvec3& RA,
              const glm::dvec3& RB) {
  const glm::dvec3 n = glm::normalize(glm::cross(Q - P, RA - P));
  const double size = std::max({glm::length(Q - P), glm::length(RA - P), glm::length(RB - P)});
  const double magnitude = std::max({std::abs(P.x), std::abs(P.y), std::abs(P.z), std::abs(RB.x),
                                     std::abs(RB.y), std::abs(RB.z)});
  const double tolerance =
      kCoplanarTolerance * size +
      kCoordinateRoundings * double(std::numeric_limits<float>::epsilon()) * magnitude;
  if (!(std::abs(glm::dot(n, RB - P)) <= tolerance)) return false;
  // Opposite sides of the diagonal P-Q, and P, Q on opposite sides of R_A-R_B.
  const double sideA = glm::dot(n, glm::cross(Q - P, RA - P)),
               sideB = glm::dot(n, glm::cross(Q - P, RB - P));
  const double sideP = glm::dot(n, glm::cross(RB - RA, P - RA)),
               sideQ = glm::dot(n, glm::cross(RB - RA, Q - RA));
  return sideA * sideB < 0.0 && sideP * sideQ < 0.0;
}

// The greedy pairing of quad_pairs.hpp, of one shape and material only if
// `oneSurface`.
std::vector<uint32_t> pairGreedily(const Scene& scene, const WeldedMesh& m, bool oneSurface) {
  const auto count = static_cast<uint32_t>(scene.triangleCount());
  std::vector<uint32_t> partner(count);
  for (uint32_t t = 0; t < count; ++t) partner[t] = t;
  auto mayPair = [&](uint32_t t, uint32_t u) {
    return !oneSurface || (scene.triangleMaterial[u] == scene.triangleMaterial[t] &&
                           scene.triangleShape[u] == scene.triangleShape[t]);
  };
  std::vector<bool> taken(count, false);
  for (uint32_t t : m.valid) {
    if (taken[t]) continue;
    taken[t] = true;
    const glm::uvec3 A = m.corner[t];
    for (int k = 0; k < 3 && partner[t] == t; ++k) {
      const uint32_t p = A[k], q = A[(k + 1) % 3], r = A[(k + 2) % 3];
      const uint64_t key = edgeKey(p, q);
      auto it = std::lower_bound(m.uses.begin(), m.uses.end(), key,
                                 [](const EdgeUse& e, uint64_t k2) { return e.edge < k2; });
      for (; it != m.uses.end() && it->edge == key; ++it) {
        const uint32_t u = it->tri;
        if (taken[u] || !mayPair(t, u)) continue;
        uint32_t s = UINT32_MAX;
        for (int j = 0; j < 3; ++j)
          if (m.corner[u][j] != p && m.corner[u][j] != q) s = m.corner[u][j];
        if (s == UINT32_MAX || s == r) continue;
        if (!formQuad(glm::dvec3(m.verts[p]), glm::dvec3(m.verts[q]), glm::dvec3(m.verts[r]),
                      glm::dvec3(m.verts[s])))
          continue;
        partner[t] = u;
        partner[u] = t;
        taken[u] = true;
        break;
      }
    }
  }
  return partner;
}

}  // namespace

bool isProjectableTriangle(const Scene& scene, uint32_t i) {
  const Vec3 a = scene.vertex(i, 0), b = scene.vertex(i, 1), c = scene.vertex(i, 2);
  if (!(scene.triangleArea[i] > 0.0f) || !isFinite(a) || !isFinite(b) || !isFinite(c)) return false;
  const glm::dvec3 da(a), db(b), dc(c);
  const Vec3 normal(glm::cross(db - da, dc - da));
  return glm::length(normal) > 0.0f && isFinite(normal);
}

QuadPairs pairQuads(const Scene& scene) {
  const WeldedMesh mesh = weld(scene);
  return QuadPairs{pairGreedily(scene, mesh, true), pairGreedily(scene, mesh, false)};
}

}  // namespace gspm
