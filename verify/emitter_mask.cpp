#include "verify/emitter_mask.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "engine/camera.hpp"
#include "engine/surface.hpp"

namespace gspm {

PixelMask emitterMask(const Scene& scene, const EmbreeScene& embree, int width, int height) {
  const Camera camera(scene, width, height);
  PixelMask mask(width, height);
  const auto seesLight = [&](float x, float y) {
    const Ray r = camera.generateRay(x, y);
    const RayHit h = embree.intersect(r);
    return h.hit() && maxComponent(makeSurfaceHit(scene, r, h).emitted()) > 0.0f;
  };
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    enableFlushToZero();  // Embree wants it in every thread that traces
    for (int y = rows.begin(); y < rows.end(); ++y)
      for (int x = 0; x < width; ++x) {
        const float fx = static_cast<float>(x), fy = static_cast<float>(y);
        const bool out = seesLight(fx + 0.5f, fy + 0.5f) || seesLight(fx, fy) ||
                         seesLight(fx + 1.0f, fy) || seesLight(fx, fy + 1.0f) ||
                         seesLight(fx + 1.0f, fy + 1.0f);
        mask.leftOut[static_cast<size_t>(y) * width + x] = out ? 1 : 0;
      }
  });
  return mask;
}

PixelMask emitterMask(const Scene& scene, int width, int height) {
  const EmbreeScene embree(scene);
  return emitterMask(scene, embree, width, height);
}

}  // namespace gspm
