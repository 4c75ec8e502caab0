// The scene's quads: pairs of coplanar triangles that share an edge and form
// a strictly convex quad (a quad or box face split along a diagonal, as the
// loaders and most meshes do). Found once, by Scene::finalize(), under one
// test of planarity and convexity and two rules of whom a triangle may pair
// with:
// - one surface (same shape and material): the radiance lookup stores such a
//   pair as one chart, and a chart holds one surface's irradiance;
// - any surfaces: the projection gather projects such a pair as one polygon;
//   it asks only what is seen, and the polygon keeps both triangles' ids.
#pragma once

#include <cstdint>
#include <vector>

namespace gspm {

class Scene;

// For each triangle, the triangle it is paired with, or itself, under each
// rule. Triangles with zero area or a non-finite corner are never paired.
// Greedy in scene order (a triangle takes the first unpaired neighbour
// across its edges 0-1, 1-2, 2-0, in scene order on each), so deterministic;
// O(T log T).
struct QuadPairs {
  std::vector<uint32_t> oneSurface;   // partners of one shape and material
  std::vector<uint32_t> anySurfaces;  // partners whatever their shape and material
};
QuadPairs pairQuads(const Scene& scene);

// Whether triangle `tri` is usable as a polygon at all: finite corners and
// a non-zero normal as Embree forms it (neither gather can hit it otherwise).
bool isProjectableTriangle(const Scene& scene, uint32_t tri);

}  // namespace gspm
