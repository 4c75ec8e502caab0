#include "engine/path_tracer.hpp"

#include <algorithm>

#include "engine/bsdf.hpp"
#include "engine/direct_light.hpp"

namespace gspm {

PathTracer::PathTracer(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights,
                       int maxDepth)
    : scene_(scene), embree_(embree), lights_(lights), maxDepth_(maxDepth) {}

void PathTracer::prepare(RenderStats& stats) {
  stats.addPass("path_trace", true, "reference integrator: paths with next-event estimation");
  stats.addPass("photon_global", false, "the path tracer needs no photon map");
  stats.addPass("photon_caustic", false, "the path tracer needs no photon map");
}

Color PathTracer::radiance(const Ray& cameraRay, Rng& rng) const {
  Color L(0.0f), throughput(1.0f);
  Ray ray = cameraRay;
  bool countEmission = true;  // camera rays and specular bounces see emitters directly
  for (int depth = 0; depth < maxDepth_; ++depth) {
    const RayHit hit = embree_.intersect(ray);
    if (!hit.hit()) break;
    const SurfaceHit s = makeSurfaceHit(scene_, ray, hit);
    if (countEmission) L += throughput * s.emitted();
    if (s.material->isDiffuse()) L += throughput * directLight(embree_, lights_, s, rng);

    const BsdfSample bs = sampleBsdf(s, rng);
    if (!bs.valid) break;
    throughput *= bs.weight;
    countEmission = bs.specular;  // diffuse vertices got their emission by NEE
    // Russian roulette after a few bounces, on the throughput's largest channel.
    if (depth >= 3) {
      const float q = std::min(0.95f, maxComponent(throughput));
      if (q <= 0.0f || rng.uniform() >= q) break;
      throughput /= q;
    }
    ray = Ray{offsetOrigin(s, bs.wi), bs.wi};
  }
  return L;
}

}  // namespace gspm
