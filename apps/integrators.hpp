// The explicit table of integrators by name (the composition root: the only
// place that knows every library).
#pragma once

#include <memory>
#include <string>

#include "engine/embree_scene.hpp"
#include "engine/integrator.hpp"
#include "engine/light_sampler.hpp"

namespace gspm::app {

// Available integrators: "path", "photon". Throws InputError for another name.
std::unique_ptr<Integrator> makeIntegrator(const Scene& scene, const EmbreeScene& embree,
                                           const LightSampler& lights, bool quiet);

}  // namespace gspm::app
