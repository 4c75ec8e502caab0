#include "gather/convex_solids.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <unordered_map>

namespace gspm {

namespace {

// Vertices are joined by exact position (the same float bits).
struct PositionKey {
  uint32_t bits[3];
  bool operator==(const PositionKey& o) const {
    return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
  }
};
struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    uint64_t h = 0x9e3779b97f4a7c15ull;
    for (const uint32_t b : k.bits) h = (h ^ b) * 0xff51afd7ed558ccdull;
    return size_t(h ^ (h >> 29));
  }
};

uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

// Every edge run once each way: closed and consistently wound.
bool closedAndWound(std::vector<uint64_t>& edges) {
  std::sort(edges.begin(), edges.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;
  for (const uint64_t e : edges) {
    const uint64_t reverse = (e << 32) | (e >> 32);
    if (!std::binary_search(edges.begin(), edges.end(), reverse)) return false;
  }
  return true;
}

}  // namespace

ConvexSolids findConvexSolids(const std::vector<SoupPolygon>& soup) {
  ConvexSolids out;
  out.solidOf.assign(soup.size(), ConvexSolids::kNone);

  // Each polygon's corners as vertex ids.
  std::unordered_map<PositionKey, uint32_t, PositionHash> idOf;
  std::vector<Vec3> position;
  std::vector<uint32_t> corner(4 * soup.size());
  for (size_t k = 0; k < soup.size(); ++k)
    for (uint32_t j = 0; j < soup[k].count; ++j) {
      PositionKey key;
      std::memcpy(key.bits, &soup[k].vertex[j], sizeof key.bits);
      const auto [it, fresh] = idOf.try_emplace(key, uint32_t(position.size()));
      if (fresh) position.push_back(soup[k].vertex[j]);
      corner[4 * k + j] = it->second;
    }

  // Polygons joined by a shared vertex, grouped.
  std::vector<uint32_t> parent(position.size());
  std::iota(parent.begin(), parent.end(), 0u);
  for (size_t k = 0; k < soup.size(); ++k)
    for (uint32_t j = 1; j < soup[k].count; ++j)
      parent[findRoot(parent, corner[4 * k + j])] = findRoot(parent, corner[4 * k]);
  std::vector<uint32_t> group(soup.size());
  for (size_t k = 0; k < soup.size(); ++k) group[k] = findRoot(parent, corner[4 * k]);
  std::vector<uint32_t> byGroup(soup.size());
  std::iota(byGroup.begin(), byGroup.end(), 0u);
  std::stable_sort(byGroup.begin(), byGroup.end(),
                   [&](uint32_t a, uint32_t b) { return group[a] < group[b]; });

  std::vector<uint64_t> edges;
  std::vector<uint32_t> vertices;
  for (size_t first = 0; first < byGroup.size();) {
    size_t last = first;
    while (last < byGroup.size() && group[byGroup[last]] == group[byGroup[first]]) ++last;
    const size_t polygons = last - first;
    edges.clear();
    vertices.clear();
    for (size_t i = first; i < last; ++i) {
      const uint32_t k = byGroup[i];
      const uint32_t n = soup[k].count;
      for (uint32_t j = 0; j < n; ++j) {
        uint64_t a = corner[4 * k + j], b = corner[4 * k + (j + 1) % n];
        // A quad is stored P, R_A, Q, R_B: against the winding of its
        // triangle A = (P, Q, R_A), whose normal it has; its edges are run
        // the other way, in the winding of a triangle's.
        if (n == 4) std::swap(a, b);
        edges.push_back(a << 32 | b);
        vertices.push_back(uint32_t(a));
      }
    }
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    bool solid = polygons >= 4 && uint64_t(polygons) * vertices.size() <= kMaxSolidWork &&
                 closedAndWound(edges);
    glm::dvec3 lo(position[vertices[0]]), hi = lo;
    for (const uint32_t v : vertices) {
      lo = glm::min(lo, glm::dvec3(position[v]));
      hi = glm::max(hi, glm::dvec3(position[v]));
    }
    // Every vertex behind every plane, up to the rounding of float
    // coordinates and of the planes' normals.
    const double size = glm::length(hi - lo);
    for (size_t i = first; solid && i < last; ++i) {
      const SoupPolygon& poly = soup[byGroup[i]];
      const glm::dvec3 n(poly.normal), p(poly.vertex[poly.planeVertex]);
      const double tolerance = 1e-6 * glm::length(n) * size;
      for (const uint32_t v : vertices)
        if (glm::dot(n, glm::dvec3(position[v]) - p) > tolerance) {
          solid = false;
          break;
        }
    }
    if (solid) {
      const int32_t id = int32_t(out.lo.size());
      out.lo.push_back(Vec3(lo));
      out.hi.push_back(Vec3(hi));
      for (size_t i = first; i < last; ++i) out.solidOf[byGroup[i]] = id;
    }
    first = last;
  }
  return out;
}

}  // namespace gspm
