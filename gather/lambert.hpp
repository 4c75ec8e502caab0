// Lambert's polygon formula (DESIGN.md 3.4): the cosine-weighted solid angle
// of a polygon seen from a point, i.e. the irradiance of a polygon of unit
// radiance. Exact; used for the dome's cell weights and as the analytic
// ground truth of the gather tests. Double precision throughout.
#pragma once

#include <glm/glm.hpp>
#include <span>

namespace gspm {

// Integral of max(cos theta, 0) d omega over the directions through the
// polygon `vertices` (relative to the viewpoint), around unit normal
// `normal`. The polygon is clipped to the upper half-space (dot(q, n) >= 0)
// first; any winding. Planar convex or star-shaped polygons of up to 64
// vertices. Returns a value in [0, pi].
double cosineWeightedSolidAngle(std::span<const glm::dvec3> vertices,
                                const glm::dvec3& normal = glm::dvec3(0.0, 0.0, 1.0));

}  // namespace gspm
