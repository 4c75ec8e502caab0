// The final gather's radiance lookup, built from a plan's global photon map:
// the precomputed irradiance (points at every stride-th photon) and its
// atlas (texels as far apart as the points, over the triangles that hold
// photons), with the counts they report in the stats' "photons" section.
// The photon integrator composes it after buildPhotonMaps.
#pragma once

#include <nlohmann/json.hpp>

#include "engine/scene.hpp"
#include "photon/photon_maps.hpp"
#include "photon/photon_settings.hpp"
#include "photon/precomputed_irradiance.hpp"

namespace gspm {

// Builds `pre` and `lookup` from maps.global (its precompute sites are
// consumed) estimated with `params`; writes precomputed_points,
// lookup_texels and lookup_texel_size into `section`.
void buildIrradianceLookup(const Scene& scene, PhotonMaps& maps, const PhotonSettings& settings,
                           const EstimateParams& params, PrecomputedIrradiance& pre,
                           RadianceLookup& lookup, nlohmann::json& section);

}  // namespace gspm
