// The scene's quads: each pair of coplanar triangles of one shape and one
// material that share an edge and form a strictly convex quad (a quad or box face split along a
// diagonal, as the loaders and most meshes do). Found once, by Scene::finalize(); the projection
// gather projects such a pair as one polygon and the radiance lookup stores it as one chart.
#pragma once

#include <cstdint>
#include <vector>

namespace gspm {

class Scene;

// The triangle each triangle is paired with, or itself. Triangles with zero
// area or a non-finite corner are never paired. Greedy in scene order (a
// triangle takes the first unpaired neighbour across its edges 0-1, 1-2,
// 2-0, in scene order on each), so deterministic; O(T log T).
std::vector<uint32_t> pairQuads(const Scene& scene);

// Whether triangle `tri` is usable as a polygon at all: finite corners and
// a non-zero normal as Embree forms it (neither gather can hit it otherwise).
bool isProjectableTriangle(const Scene& scene, uint32_t tri);

}  // namespace gspm
