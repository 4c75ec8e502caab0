// An integrator turns a camera ray into radiance. prepare() runs the passes
// it needs before the image (photon tracing, caches) and records them.
#pragma once

#include <memory>
#include <string>

#include "engine/math.hpp"
#include "engine/rng.hpp"
#include "engine/sampler.hpp"
#include "engine/stats.hpp"

namespace gspm {

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual std::string name() const = 0;
  // Runs the pre-passes (photon maps, ...) and records them in stats.
  virtual void prepare(RenderStats& /*stats*/) {}
  // Radiance along the camera ray. Must be thread-safe and use only `rng`
  // for randomness, so images do not depend on the thread count.
  virtual Color radiance(const Ray& ray, Rng& rng) const = 0;
  // The same with the render loop's sampler: the integrators that place
  // their random numbers in its dimensions override it; the rest draw from
  // the pixel's stream. Honours sampler.gatherWeight() where it gathers.
  virtual Color radiance(const Ray& ray, Sampler& sampler) const {
    return radiance(ray, sampler.rng());
  }
  // After the image: adds what the render itself measured (e.g. CPU time in
  // estimates or gathers) to stats.
  virtual void report(RenderStats& /*stats*/) const {}
};

}  // namespace gspm
