#include "photon/photon_maps.hpp"

#include <cstdio>
#include <string>
#include <utility>

#include "photon/photon_tracer.hpp"
#include "photon/precomputed_irradiance.hpp"

namespace gspm {

namespace {

void warn(const PhotonSettings& s, nlohmann::json& section, const std::string& message) {
  section["warnings"].push_back(message);
  if (!s.quiet) std::fprintf(stderr, "gspm: warning: %s\n", message.c_str());
}

void checkMap(const PhotonSettings& s, nlohmann::json& section, const char* which, size_t stored) {
  if (stored == 0) {
    warn(s, section,
         std::string("no photons were stored in the ") + which +
             " map; its light will be missing (dark)");
  } else if (stored < static_cast<size_t>(s.k)) {
    warn(s, section,
         "k = " + std::to_string(s.k) + " is larger than the " + std::to_string(stored) +
             " photons stored in the " + which +
             " map; estimates use every photon inside the max radius");
  }
}

}  // namespace

void PhotonMaps::report(nlohmann::json& section) const {
  section["emitted"] = emitted;
  section["emitted_caustic"] = emittedCaustic;
  section["stored_global"] = global.size();
  section["stored_caustic"] = caustic.size();
  section["rays_cast"] = raysCast;
}

PhotonMaps buildPhotonMaps(const Scene& scene, const EmbreeScene& embree,
                           const LightSampler& lights, const PassPlan& plan,
                           const PhotonSettings& settings, RenderStats& stats,
                           nlohmann::json& section) {
  PhotonMaps maps;
  PhotonTraceResult globalTrace, causticTrace;
  {
    StageTimer timer(stats, "photon_trace");
    enableFlushToZero();
    if (plan.globalPhotons.run)
      globalTrace = tracePhotons(scene, embree, lights, PhotonPass::Global,
                                 static_cast<uint64_t>(settings.globalPhotons), settings);
    if (plan.causticPhotons.run)
      causticTrace = tracePhotons(scene, embree, lights, PhotonPass::Caustic,
                                  static_cast<uint64_t>(settings.causticPhotons), settings);
  }
  {
    StageTimer timer(stats, "photon_build");
    if (plan.irradiancePrecompute.run)
      maps.precomputeSites =
          PrecomputedIrradiance::everyNth(globalTrace.photons, settings.resolvedPrecomputeStride());
    maps.global.build(std::move(globalTrace.photons));
    maps.litTriangles = std::move(globalTrace.triangleHoldsPhotons);
    maps.caustic.build(std::move(causticTrace.photons));
  }
  maps.emitted = globalTrace.emitted;
  maps.emittedCaustic = causticTrace.emitted;
  maps.raysCast = globalTrace.raysCast + causticTrace.raysCast;
  if (plan.globalPhotons.run) checkMap(settings, section, "global", maps.global.size());
  if (plan.causticPhotons.run) checkMap(settings, section, "caustic", maps.caustic.size());
  return maps;
}

}  // namespace gspm
