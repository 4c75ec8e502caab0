#include "engine/path_tracer.hpp"

#include <algorithm>

#include "engine/bsdf.hpp"
#include "engine/direct_light.hpp"

namespace gspm {

PathTracer::PathTracer(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights,
                       int maxDepth, DirectLightMode directLight)
    : scene_(scene),
      embree_(embree),
      lights_(lights),
      maxDepth_(maxDepth),
      directLight_(directLight) {}

void PathTracer::prepare(RenderStats& stats) {
  stats.addPass("path_trace", true, "reference integrator: paths with next-event estimation");
  stats.addPass("photon_global", false, "the path tracer needs no photon map");
  stats.addPass("photon_caustic", false, "the path tracer needs no photon map");
}

Color PathTracer::radiance(const Ray& cameraRay, Rng& rng) const {
  IndependentSampler sampler(rng);
  return radiance(cameraRay, sampler);
}

Color PathTracer::radiance(const Ray& cameraRay, Sampler& sampler) const {
  Rng& rng = sampler.rng();
  const bool mis = directLight_ == DirectLightMode::Mis;
  Color L(0.0f), throughput(1.0f);
  Ray ray = cameraRay;
  bool countEmission = true;  // camera rays and specular bounces see emitters directly
  float bsdfPdf = 0.0f;       // solid-angle pdf of the diffuse sample that made `ray`
  float etaScale = 1.0f;      // the refractions' factors taken out again, for roulette
  for (int depth = 0; depth < maxDepth_; ++depth) {
    const RayHit hit = embree_.intersect(ray);
    if (!hit.hit()) break;
    const SurfaceHit s = makeSurfaceHit(scene_, ray, hit);
    if (countEmission) {
      L += throughput * s.emitted();
    } else if (mis && bsdfPdf > 0.0f && s.material->isEmissive()) {
      // The BSDF half of the previous vertex's MIS (ray.dir is unit).
      const float cosLight = -glm::dot(scene_.faceNormal[hit.triangle], ray.dir);
      L += throughput * s.emitted() *
           misWeightOfEmissionHit(lights_, bsdfPdf, hit.triangle, hit.t * hit.t, cosLight);
    }
    if (s.material->isDiffuse()) {
      const float u0 = sampler.get1D();
      const Vec2 u = sampler.get2D();
      L += throughput * (mis ? directLightMisLight(embree_, lights_, s, u0, u.x, u.y)
                             : directLight(embree_, lights_, s, u0, u.x, u.y));
    }

    const BsdfSample bs = sampleBsdf(s, rng);
    if (!bs.valid) break;
    throughput *= bs.weight;
    etaScale *= bs.etaScale;
    countEmission = bs.specular;  // diffuse vertices got their emission by NEE (and MIS)
    bsdfPdf = bs.specular ? 0.0f : diffusePdf(s, bs.wi);
    // Russian roulette after a few bounces, on the throughput's largest channel.
    if (depth >= 3) {
      const float q = std::min(0.95f, maxComponent(throughput) * etaScale);
      if (q <= 0.0f || sampler.get1D() >= q) break;
      throughput /= q;
    }
    ray = Ray{offsetOrigin(s, bs.wi), bs.wi};
  }
  return L;
}

}  // namespace gspm
