// The photon mapper's knobs, resolved from the render settings: the photon
// part's (photon_render_settings.hpp: --photons, --caustic-photons, --k,
// --max-radius) and the engine's seed and max depth.
#pragma once

#include <cstdint>

#include "engine/scene.hpp"
#include "photon/photon_render_settings.hpp"
#include "photon/precomputed_irradiance.hpp"

namespace gspm {

struct PhotonSettings {
  int64_t globalPhotons = 200000;   // emitted in the global pass
  int64_t causticPhotons = 100000;  // emitted in the caustic pass
  int k = 64;                       // photons per estimate
  float maxRadius = 0.0f;           // search radius cap, scene-frame units (resolved, > 0)
  // Photons whose stored normal is further than this from the query normal
  // are rejected (cos 25 deg): keeps a wall's photons off the floor at corners.
  float normalCosine = 0.9f;
  // Photons must also lie near the query's tangent plane, within half the
  // normal test's angle (EstimateParams::planeTest): keeps a parallel surface
  // a step away (a stair, a slab's top) out of the estimate.
  bool planeTest = true;
  // How the radiance lookup's atlas is filled (precomputed_irradiance.hpp).
  TexelFill texelFill = TexelFill::Estimate;
  // Jensen's cone filter constant: weight 1 - d / (coneK r).
  float coneK = 1.1f;
  int maxDepth = 64;  // path length cap; Russian roulette ends most paths first
  uint64_t seed = 0;
  // Photons per batch: fixed, independent of the thread count, so the map is
  // the same for any number of threads.
  int batchSize = 4096;
  // Christensen's precomputation: irradiance at one photon in `precomputeStride`.
  // 0 picks it from k (one per k/4 photons: the estimate's footprint holds k
  // photons, so the precomputed points stay several per footprint).
  int precomputeStride = 0;
  bool quiet = false;

  // Default max radius: 5% of the scene's bounding-box diagonal. In a room-sized
  // scene that lets k = 64 photons be found on lit surfaces from ~1e4 photons
  // up, while capping the blur (and corner leaks) where photons are sparse and
  // bounding the cost of searches in dark regions.
  static constexpr float kDefaultRadiusFraction = 0.05f;

  static PhotonSettings fromRender(const RenderSettings& rs, const Scene& scene,
                                   bool quiet = false) {
    // No clamping here: the values are in the ranges of their descriptions
    // (photon_render_settings.cpp), which the scene file and the flags both check.
    const PhotonRenderSettings& photon = rs.parts.get<PhotonRenderSettings>();
    PhotonSettings s;
    s.globalPhotons = photon.photons;
    s.causticPhotons = photon.causticPhotons;
    s.k = photon.k;
    // The setting is in world units, the photon map in the scene's frame.
    s.maxRadius = photon.maxRadius > 0.0f ? float(double(photon.maxRadius) / scene.frame.scale)
                                          : defaultMaxRadius(scene);
    s.maxDepth = rs.maxDepth;
    s.seed = rs.seed;
    s.quiet = quiet;
    return s;
  }
  static float defaultMaxRadius(const Scene& scene) {
    const float size = scene.size();
    return size > 0.0f ? kDefaultRadiusFraction * size : 1.0f;
  }
  int resolvedPrecomputeStride() const {
    if (precomputeStride > 0) return precomputeStride;
    return k / 4 < 1 ? 1 : k / 4;
  }
};

}  // namespace gspm
