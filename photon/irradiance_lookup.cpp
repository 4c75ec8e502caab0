#include "photon/irradiance_lookup.hpp"

#include <utility>

namespace gspm {

void buildIrradianceLookup(const Scene& scene, PhotonMaps& maps, const PhotonSettings& settings,
                           const EstimateParams& params, PrecomputedIrradiance& pre,
                           RadianceLookup& lookup, nlohmann::json& section) {
  // The texels' own estimates need the points only to say where photons are.
  pre.build(maps.global, params, std::move(maps.precomputeSites),
            settings.texelFill == TexelFill::NearestPoint);
  const float texel = RadianceLookup::texelSizeFor(scene, maps.global.size(), settings.k,
                                                   settings.resolvedPrecomputeStride(),
                                                   settings.maxRadius, &maps.litTriangles);
  lookup.build(scene, maps.global, pre, params, texel, settings.texelFill);
  section["precomputed_points"] = pre.size();
  section["lookup_texels"] = lookup.texelCount();
  section["lookup_texel_size"] = lookup.texelSize();
}

}  // namespace gspm
