// Lambert's polygon formula (DESIGN.md 3.4): the cosine-weighted solid angle
// of a polygon seen from a point, i.e. the irradiance of a polygon of unit
// radiance. Exact; used for the dome's cell weights and as the analytic
// ground truth of the gather tests. Double precision throughout.
#pragma once

#include <glm/glm.hpp>
#include <span>

#include "engine/scene.hpp"

namespace gspm {

// Integral of max(cos theta, 0) d omega over the directions through the
// polygon `vertices` (relative to the viewpoint), around unit normal
// `normal`. The polygon is clipped to the upper half-space (dot(q, n) >= 0)
// first; any winding. Planar convex or star-shaped polygons of up to 64
// vertices. Returns a value in [0, pi].
double cosineWeightedSolidAngle(std::span<const glm::dvec3> vertices,
                                const glm::dvec3& normal = glm::dvec3(0.0, 0.0, 1.0));

// Exact irradiance at x (unit normal n) from the scene's emitters, by
// Lambert's polygon formula over every emitter triangle whose front face x
// sees: E = sum L_t * (cosine-weighted solid angle of t). It is the true
// irradiance where nothing occludes the emitters, as everywhere on the
// floor of scenes/paper/figure6.json and in the stability suite's
// emitter-only cases.
Color unoccludedEmitterIrradiance(const Scene& scene, const Vec3& x, const Vec3& n);

}  // namespace gspm
