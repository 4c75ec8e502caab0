#include "apps/integrators.hpp"

#include "engine/error.hpp"
#include "engine/path_tracer.hpp"
#include "photon/photon_integrator.hpp"

namespace gspm::app {

std::unique_ptr<Integrator> makeIntegrator(const Scene& scene, const EmbreeScene& embree,
                                           const LightSampler& lights, bool quiet) {
  const RenderSettings& s = scene.settings;
  if (s.integrator == "path")
    return std::make_unique<PathTracer>(scene, embree, lights, s.maxDepth, s.directLight == "mis");
  if (s.integrator == "photon") return makePhotonIntegrator(scene, embree, lights, s, quiet);
  throw InputError(scene.sourcePath, "/render/integrator",
                   "unknown integrator '" + s.integrator + "' (available: path, photon)");
}

}  // namespace gspm::app
