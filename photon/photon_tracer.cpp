#include "photon/photon_tracer.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

#include "engine/bsdf.hpp"
#include "engine/rng.hpp"
#include "engine/surface.hpp"

namespace gspm {

namespace {

struct BatchResult {
  std::vector<Photon> photons;
  std::vector<uint32_t> triangles;  // of the stored photons, one entry each (deduplicated later)
  uint64_t rays = 0;
};

void traceOnePhoton(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights,
                    PhotonPass pass, float invEmitted, int maxDepth, Rng& rng, BatchResult& out) {
  const LightSample ls = lights.sample(rng.uniform(), rng.uniform(), rng.uniform());
  if (ls.pdfArea <= 0.0f) return;
  // Lambertian emitter: power pi L per unit area, cosine-distributed directions.
  Color power = ls.radiance * (kPi * invEmitted / ls.pdfArea);
  Ray ray{ls.p + scene.surfaceOffset(ls.triangle) * ls.n, cosineDirection(ls.n, rng), 0.0f,
          kInfinity};

  bool sawDiffuse = false, sawSpecular = false;
  uint32_t diffuseBounces = 0;
  static const Bsdf* const lambertian = &diffuseMaterial().bsdf;
  for (int depth = 0; depth < maxDepth; ++depth) {
    const RayHit hit = embree.intersect(ray);
    ++out.rays;
    if (!hit.hit()) return;
    const Material& m = scene.materialOf(hit.triangle);
    const Bsdf& bsdf = m.bsdf();
    const bool isLambertian = &bsdf == lambertian;
    if (isLambertian || hasAny(bsdf.flags(), BsdfFlags::Diffuse)) {
      // The hot path, without the general SurfaceHit: the hit point from
      // the barycentrics (as makeSurfaceHit: off the plane by the rounding
      // its offset bounds; origin + t dir is off by the rounding of the
      // whole path length), the normal the face normal turned toward where
      // the photon came from.
      const Vec3 p = scene.pointOn(hit.triangle, hit.b1, hit.b2);
      const Vec3 ng = scene.faceNormal[hit.triangle];
      const Vec3 wo = -ray.dir;
      const bool frontFace = glm::dot(ng, wo) >= 0.0f;
      const Vec3 n = frontFace ? ng : -ng;
      ++diffuseBounces;
      const PhotonPath path = sawDiffuse    ? PhotonPath::Indirect
                              : sawSpecular ? PhotonPath::Caustic
                                            : PhotonPath::Direct;
      if (pass == PhotonPass::Caustic && path != PhotonPath::Caustic) return;
      Photon& stored = out.photons.emplace_back();
      out.triangles.push_back(hit.triangle);
      stored.position = p;
      stored.power = power;
      stored.setDirection(wo);
      stored.setNormalAndPath(n, path, diffuseBounces);
      if (pass == PhotonPass::Caustic) return;  // a caustic path ends at its first diffuse surface
      sawDiffuse = true;
      const Color albedo = m.texture < 0 ? m.albedo : scene.albedoAt(hit.triangle, hit.b1, hit.b2);
      // Russian roulette on the largest component of the albedo, before the
      // direction: a diffuse sample's weight is the albedo whatever the
      // direction. A grey surface keeps the photon's power unchanged, a
      // coloured one tints it.
      const float survive = rouletteSurvival(maxComponent(albedo), depth);
      if (survive <= 0.0f || rng.uniform() >= survive) return;
      const Vec3 origin = p + scene.surfaceOffset(hit.triangle) * n;
      if (isLambertian) {  // the Lambertian's own sample, inline (bsdf.hpp)
        const BsdfSample bs = lambertianPhotonSample(n, albedo, rng);
        power *= bs.weight / survive;
        ray = Ray{origin, bs.wi, 0.0f, kInfinity};
        continue;
      }
      // What a diffuse BSDF reads of the hit: no shading normal (photons
      // leave about the face normal, TransportMode::Importance).
      SurfaceHit s;
      s.p = p;
      s.n = n;
      s.wo = wo;
      s.triangle = hit.triangle;
      s.material = &m;
      s.frontFace = frontFace;
      if (m.texture >= 0) s.texturedAlbedo = albedo;
      const BsdfSample bs = bsdf.sample(s, rng, TransportMode::Importance);
      if (!bs.valid) return;
      power *= bs.weight / survive;
      ray = Ray{origin, bs.wi, 0.0f, kInfinity};
      continue;
    }
    sawSpecular = true;
    const SurfaceHit s = makeSurfaceHit(scene, ray, hit);
    const BsdfSample bs = sampleBsdf(s, rng, TransportMode::Importance);
    if (!bs.valid) return;
    const float survive = rouletteSurvival(maxComponent(bs.weight), depth);
    if (survive <= 0.0f || rng.uniform() >= survive) return;
    power *= bs.weight / survive;
    ray = Ray{offsetOrigin(s, bs.wi), bs.wi, 0.0f, kInfinity};
  }
}

}  // namespace

PhotonTraceResult tracePhotons(const Scene& scene, const EmbreeScene& embree,
                               const LightSampler& lights, PhotonPass pass, uint64_t emitted,
                               const PhotonSettings& settings) {
  PhotonTraceResult result;
  result.emitted = emitted;
  if (emitted == 0 || lights.empty()) return result;

  const uint64_t batchSize = static_cast<uint64_t>(std::max(1, settings.batchSize));
  const uint64_t batchCount = (emitted + batchSize - 1) / batchSize;
  const RngDomain domain =
      pass == PhotonPass::Global ? RngDomain::Photon : RngDomain::CausticPhoton;
  const float invEmitted = static_cast<float>(1.0 / static_cast<double>(emitted));
  std::vector<BatchResult> batches(batchCount);

  tbb::parallel_for(
      tbb::blocked_range<uint64_t>(0, batchCount, 1),
      [&](const tbb::blocked_range<uint64_t>& range) {
        enableFlushToZero();
        for (uint64_t b = range.begin(); b != range.end(); ++b) {
          Rng rng(settings.seed, domain, b);
          const uint64_t first = b * batchSize;
          const uint64_t last = std::min(emitted, first + batchSize);
          BatchResult& out = batches[b];
          out.photons.reserve((last - first) * (pass == PhotonPass::Global ? 3 : 1) / 2);
          for (uint64_t i = first; i < last; ++i)
            traceOnePhoton(scene, embree, lights, pass, invEmitted, settings.maxDepth, rng, out);
          std::sort(out.triangles.begin(), out.triangles.end());
          out.triangles.erase(std::unique(out.triangles.begin(), out.triangles.end()),
                              out.triangles.end());
        }
      });

  size_t total = 0;
  for (const BatchResult& b : batches) total += b.photons.size();
  result.photons.reserve(total);
  result.triangleHoldsPhotons.assign(scene.triangleCount(), 0);
  for (BatchResult& b : batches) {
    result.photons.insert(result.photons.end(), b.photons.begin(), b.photons.end());
    result.raysCast += b.rays;
    for (uint32_t t : b.triangles) result.triangleHoldsPhotons[t] = 1;
    std::vector<Photon>().swap(b.photons);
    std::vector<uint32_t>().swap(b.triangles);
  }
  return result;
}

}  // namespace gspm
