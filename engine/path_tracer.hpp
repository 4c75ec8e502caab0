// The reference integrator: unbiased path tracing with next-event estimation
// at diffuse vertices and Russian roulette. The ground truth that photon
// renders are scored against.
#pragma once

#include "engine/embree_scene.hpp"
#include "engine/integrator.hpp"
#include "engine/light_sampler.hpp"
#include "engine/render_settings.hpp"

namespace gspm {

class PathTracer final : public Integrator {
 public:
  // Mis: direct light by light and BSDF sampling with the power heuristic
  // (the continuation ray is the BSDF sample); Light: light sampling only.
  // No default: the renders' is the "direct_light" setting's (light), and
  // a default here once said the opposite (mis).
  PathTracer(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights,
             int maxDepth, DirectLightMode directLight);
  std::string name() const override { return "path"; }
  void prepare(RenderStats& stats) override;
  Color radiance(const Ray& ray, Rng& rng) const override;
  Color radiance(const Ray& ray, Sampler& sampler) const override;

 private:
  const Scene& scene_;
  const EmbreeScene& embree_;
  const LightSampler& lights_;
  int maxDepth_;
  DirectLightMode directLight_;
};

}  // namespace gspm
