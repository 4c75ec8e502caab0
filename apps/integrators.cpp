#include "apps/integrators.hpp"

#include "engine/error.hpp"
#include "engine/path_tracer.hpp"
#include "photon/photon_integrator.hpp"

namespace gspm::app {

std::unique_ptr<Integrator> makeIntegrator(const Scene& scene, const EmbreeScene& embree,
                                           const LightSampler& lights, bool quiet) {
  const RenderSettings& s = scene.settings;
  switch (s.integrator) {
    case IntegratorKind::Path:
      return std::make_unique<PathTracer>(scene, embree, lights, s.maxDepth, s.directLight);
    case IntegratorKind::Photon:
      return makePhotonIntegrator(scene, embree, lights, s, quiet);
  }
  throw InputError(scene.sourcePath, "/render/integrator", "unknown integrator");
}

}  // namespace gspm::app
