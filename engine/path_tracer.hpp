// The reference integrator: unbiased path tracing with next-event estimation
// at diffuse vertices and Russian roulette. The ground truth that photon
// renders are scored against.
#pragma once

#include "engine/embree_scene.hpp"
#include "engine/integrator.hpp"
#include "engine/light_sampler.hpp"

namespace gspm {

class PathTracer final : public Integrator {
 public:
  PathTracer(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights,
             int maxDepth);
  std::string name() const override { return "path"; }
  void prepare(RenderStats& stats) override;
  Color radiance(const Ray& ray, Rng& rng) const override;

 private:
  const Scene& scene_;
  const EmbreeScene& embree_;
  const LightSampler& lights_;
  int maxDepth_;
};

}  // namespace gspm
