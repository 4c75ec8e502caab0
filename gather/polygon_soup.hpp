// The polygons the projection gather projects: the scene's valid triangles
// (finite, of non-zero area), with each of the scene's quads (two coplanar
// triangles sharing an edge, forming a strictly convex quad, whatever their
// shapes and materials: Scene::coplanarPartner, quad_pairs.hpp) as one
// polygon, so a mesh of quads costs half as many polygons
// (gradient_space_gather.hpp says how a sample inside a quad gets the
// triangle on its side of the diagonal).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/math.hpp"
#include "engine/scene.hpp"

namespace gspm {

// A triangle, or a convex quad of two coplanar triangles A = (P, R_A, Q)
// and B = (Q, R_B, P) stored as P, R_A, Q, R_B (diagonal vertex 0 - 2).
struct SoupPolygon {
  Vec3 vertex[4];        // the 4th unused (= the 3rd) for a triangle
  Vec3 normal;           // of triangle A, as Embree forms it (unnormalised)
  uint32_t planeVertex;  // which vertex is triangle A's first: the plane's offset is taken there
  uint32_t id[2];        // scene triangles A and B (B = A for a triangle)
  uint32_t count;        // 3 or 4
};

// In scene order of each polygon's first triangle. O(T).
std::vector<SoupPolygon> buildPolygonSoup(const Scene& scene);

}  // namespace gspm
