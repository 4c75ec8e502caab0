// The photon map's Lo at a gather's hits, built outside a render: one photon
// pass with a scene's settings and the precomputed-irradiance lookup that the
// final gather reads (PhotonMapRadiance). What `gspm compare` and `gspm bench
// gather` gather with, so both measure the renderer's own lookup.
#pragma once

#include <memory>

#include "engine/embree_scene.hpp"
#include "engine/light_sampler.hpp"
#include "engine/scene.hpp"
#include "engine/stats.hpp"
#include "photon/photon_gather_radiance.hpp"
#include "photon/photon_integrator.hpp"

namespace gspm {

struct PhotonRadianceSource {
  std::unique_ptr<PhotonIntegrator> integrator;  // owns the maps and the lookup
  // Null when no lookup was built (no emitters, --photons 0, no photon stored).
  std::unique_ptr<PhotonMapRadiance> radiance;
};

// Traces the global (and caustic) photons of `settings` on `threads` workers
// (0: all cores) and builds the lookup; the settings' integrator, indirect
// and gather are overridden to what a photon final gather needs. Stage
// times and the plan go to `stats`. The scene, BVH and lights must outlive
// the result.
PhotonRadianceSource preparePhotonRadiance(const Scene& scene, const EmbreeScene& embree,
                                           const LightSampler& lights, RenderSettings settings,
                                           int threads, bool quiet, RenderStats& stats);

}  // namespace gspm
