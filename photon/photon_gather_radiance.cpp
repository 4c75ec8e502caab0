#include "photon/photon_gather_radiance.hpp"

#include <vector>

namespace gspm {

namespace {

// Per-thread views of the triangles met in the current gather, stamped with
// a generation number so nothing is cleared between gather points.
struct ViewCache {
  std::vector<RadianceLookup::GatherView> views;
  std::vector<uint32_t> stamp;
  uint32_t generation = 0;
};

}  // namespace

Color PhotonMapRadiance::irradiance(const GatherFrame& frame, const SampleSet& samples,
                                    const GatherHits& hits, Rng&) const {
  thread_local ViewCache cache;
  const size_t triangles = lookup_.triangleCount();
  if (cache.stamp.size() != triangles) {
    cache.views.assign(triangles, {});
    cache.stamp.assign(triangles, 0);
    cache.generation = 0;
  }
  if (++cache.generation == 0) {  // wrapped: forget every stamp
    std::fill(cache.stamp.begin(), cache.stamp.end(), 0u);
    cache.generation = 1;
  }
  const Vec2* uv = samples.positions().data();
  const float* weight = samples.weights().data();
  Color sum(0.0f);
  for (size_t i = 0, n = samples.size(); i < n; ++i) {
    const uint32_t tri = hits.triangle[i];
    if (tri == kNoTriangle) continue;
    if (cache.stamp[tri] != cache.generation) {
      cache.views[tri] = lookup_.viewFrom(tri, frame.origin, frame.frame);
      cache.stamp[tri] = cache.generation;
    }
    const RadianceLookup::GatherView& g = cache.views[tri];
    if (g.res == 0) continue;
    sum += weight[i] * RadianceLookup::outgoing(g, uv[i].x, uv[i].y, hits.height[i]);
  }
  return sum;
}

}  // namespace gspm
