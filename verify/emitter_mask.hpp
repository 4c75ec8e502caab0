// Which pixels see a light directly. Their anti-aliased edges hold the
// largest errors of any render and dominate RMSE, so the metrics also score
// the image without them.
#pragma once

#include "engine/embree_scene.hpp"
#include "engine/scene.hpp"
#include "verify/image_metrics.hpp"

namespace gspm {

// A pixel is left out when any of five primary rays (its centre and its four
// corners) first hits the front, emitting face of an emissive surface: a
// pixel half covered by a light's edge is left out too, and so are its
// neighbours across a light edge that runs along a pixel border. Rays are the
// camera's at width x height (the render's --resolution). No specular bounce
// is followed: a light seen in a mirror stays in.
PixelMask emitterMask(const Scene& scene, const EmbreeScene& embree, int width, int height);
// The same, building the scene's BVH itself.
PixelMask emitterMask(const Scene& scene, int width, int height);

}  // namespace gspm
