#include "photon/photon_radiance_source.hpp"

#include "engine/renderer.hpp"

namespace gspm {

PhotonRadianceSource preparePhotonRadiance(const Scene& scene, const EmbreeScene& embree,
                                           const LightSampler& lights, RenderSettings settings,
                                           int threads, bool quiet, RenderStats& stats) {
  settings.integrator = IntegratorKind::Photon;
  settings.parts.get<PhotonRenderSettings>().indirect = IndirectMode::Photons;
  // Any final gather makes the plan precompute irradiance for the lookup,
  // and the lookup does not depend on which. The integrator builds that
  // gather for itself and it goes unused here: rays, because they cost
  // nothing to set up (the projection gather copies and merges the scene's
  // polygons).
  settings.parts.get<GatherSettings>().method = GatherMethod::Rays;
  PhotonRadianceSource out;
  out.integrator = std::make_unique<PhotonIntegrator>(scene, embree, lights, settings, quiet);
  runWithThreads(threads, [&] { out.integrator->prepare(stats); });
  if (!out.integrator->radianceLookup().empty())
    out.radiance = std::make_unique<PhotonMapRadiance>(out.integrator->radianceLookup());
  return out;
}

}  // namespace gspm
