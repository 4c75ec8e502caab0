// The photon passes of a plan: tracing the global and caustic photons, then
// building their kd-tree maps, with the warnings and counts they report in
// the stats' "photons" section. The photon integrator composes them with the
// precomputed irradiance and the gather.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "engine/embree_scene.hpp"
#include "engine/light_sampler.hpp"
#include "engine/scene.hpp"
#include "engine/stats.hpp"
#include "photon/pass_plan.hpp"
#include "photon/photon.hpp"
#include "photon/photon_map.hpp"
#include "photon/photon_settings.hpp"

namespace gspm {

struct PhotonMaps {
  PhotonMap global, caustic;  // empty where the plan skips the pass
  // Photons 0, stride, 2 stride, ... of the global pass in tracing order,
  // where the irradiance is precomputed; empty unless the plan precomputes it.
  std::vector<Photon> precomputeSites;
  // Per scene triangle, whether the global map holds photons on it (sizes
  // the lookup's texels by the lit triangles only).
  std::vector<uint8_t> litTriangles;
  uint64_t emitted = 0, emittedCaustic = 0;
  uint64_t raysCast = 0;  // both passes' Embree intersect calls

  // The counts into `section`: emitted, emitted_caustic, stored_global,
  // stored_caustic, rays_cast.
  void report(nlohmann::json& section) const;
};

// Traces the passes that `plan` runs and builds their maps, timed as
// "photon_trace" and "photon_build" in `stats`; warns in section["warnings"]
// (and on stderr unless settings.quiet) of a map that ran and stored no
// photons, or fewer than k.
PhotonMaps buildPhotonMaps(const Scene& scene, const EmbreeScene& embree,
                           const LightSampler& lights, const PassPlan& plan,
                           const PhotonSettings& settings, RenderStats& stats,
                           nlohmann::json& section);

}  // namespace gspm
