#include "photon/photon_integrator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "engine/bsdf.hpp"
#include "engine/direct_light.hpp"
#include "gather/gather_frame.hpp"
#include "gather/sample_set_factory.hpp"
#include "photon/irradiance_lookup.hpp"
#include "photon/photon_gather_radiance.hpp"
#include "photon/photon_tracer.hpp"  // rouletteSurvival

namespace gspm {

namespace {

class ScopedNanos {
 public:
  explicit ScopedNanos(std::atomic<uint64_t>& sink)
      : sink_(sink), start_(std::chrono::steady_clock::now()) {}
  ~ScopedNanos() {
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::steady_clock::now() - start_)
                        .count();
    sink_.fetch_add(static_cast<uint64_t>(ns), std::memory_order_relaxed);
  }

 private:
  std::atomic<uint64_t>& sink_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

PhotonIntegrator::PhotonIntegrator(const Scene& scene, const EmbreeScene& embree,
                                   const LightSampler& lights, const RenderSettings& settings,
                                   bool quiet)
    : scene_(scene),
      embree_(embree),
      lights_(lights),
      directLight_(settings.directLight),
      photon_(settings.parts.get<PhotonRenderSettings>()),
      gatherSettings_(settings.parts.get<GatherSettings>()),
      settings_(PhotonSettings::fromRender(settings, scene, quiet)) {}

EstimateParams PhotonIntegrator::estimateParams(uint32_t pathMask) const {
  EstimateParams p;
  p.k = settings_.k;
  p.maxRadius = settings_.maxRadius;
  p.normalCosine = settings_.normalCosine;
  p.planeTest = settings_.planeTest;
  p.coneK = settings_.coneK;
  p.pathMask = pathMask;
  return p;
}

void PhotonIntegrator::prepare(RenderStats& stats) {
  plan_ = planPhotonPasses(scene_, photon_, gatherSettings_);
  recordPlan(plan_, stats, settings_.quiet);
  nlohmann::json& section = stats.section("photons");
  section["warnings"] = nlohmann::json::array();
  maps_ = buildPhotonMaps(scene_, embree_, lights_, plan_, settings_, stats, section);
  // Without a caustic map the global map's caustic photons stand in for it.
  indirectMask_ = PhotonFilter::kIndirectOnly |
                  (plan_.causticPhotons.run ? 0u : PhotonFilter::bit(PhotonPath::Caustic));

  if (plan_.irradiancePrecompute.run && !maps_.global.empty()) {
    StageTimer timer(stats, "irradiance_precompute");
    buildIrradianceLookup(scene_, maps_, settings_, estimateParams(PhotonFilter::kAllPaths),
                          precomputed_, lookup_, section);
  }

  prepareGather();

  maps_.report(section);
  section["bytes"] =
      maps_.global.bytes() + maps_.caustic.bytes() + precomputed_.bytes() + lookup_.bytes();
  section["k"] = settings_.k;
  section["max_radius"] = settings_.maxRadius;
}

void PhotonIntegrator::prepareGather() {
  if (!plan_.finalGather.run) return;
  if (photon_.indirect == IndirectMode::SingleBounce) {
    hitRadiance_ = std::make_unique<DirectLightRadiance>(embree_, lights_);
  } else if (!lookup_.empty()) {
    hitRadiance_ = std::make_unique<PhotonMapRadiance>(lookup_);
  } else {
    return;  // no photons stored: nothing to gather (checkMap warned)
  }
  gather_ = makeGather(nameOf(gatherSettings_.method), embree_,
                       sampleSetFromSpec(gatherSettings_.samples));
  if (scene_.hasSpecular()) {
    specularTriangle_.resize(scene_.triangleCount());
    for (uint32_t t = 0; t < scene_.triangleCount(); ++t)
      specularTriangle_[t] = scene_.materialOf(t).isSpecular();
  }
}

void PhotonIntegrator::report(RenderStats& stats) const {
  // CPU seconds summed over threads, hence "_cpu".
  stats.addTime("estimate_cpu", estimateSeconds());
  if (gather_) stats.addTime("gather_cpu", 1e-9 * static_cast<double>(gatherNanos_.load()));
}

Color PhotonIntegrator::radiance(const Ray& cameraRay, Rng& rng) const {
  IndependentSampler sampler(rng);
  return radiance(cameraRay, sampler);
}

Color PhotonIntegrator::radiance(const Ray& cameraRay, Sampler& sampler) const {
  SpecularPath path;
  const std::optional<SurfaceHit> s = toDiffuse(cameraRay, path, sampler.rng());
  return s ? path.throughput * shadeDiffuse(*s, sampler) : Color(0.0f);
}

bool PhotonIntegrator::bounceSpecular(const SurfaceHit& s, SpecularPath& path, Rng& rng,
                                      Ray& next) const {
  const BsdfSample bs = sampleBsdf(s, rng);
  if (!bs.valid) return false;
  path.throughput *= bs.weight;
  path.etaScale *= bs.etaScale;
  if (maxComponent(path.throughput) <= 0.0f) return false;
  // Past the photons' free bounces, their roulette: a ray in a closed
  // mirror box would bounce up to max_depth.
  if (rouletteSurvival(1.0f, path.depth) < 1.0f) {
    const float survive =
        rouletteSurvival(maxComponent(path.throughput) * path.etaScale, path.depth);
    if (rng.uniform() >= survive) return false;
    path.throughput /= survive;
  }
  next = Ray{offsetOrigin(s, bs.wi), bs.wi, 0.0f, kInfinity};
  ++path.depth;
  return true;
}

std::optional<SurfaceHit> PhotonIntegrator::toDiffuse(Ray ray, SpecularPath& path, Rng& rng) const {
  while (path.depth < settings_.maxDepth) {
    const RayHit hit = embree_.intersect(ray);
    if (!hit.hit()) return std::nullopt;
    const SurfaceHit s = makeSurfaceHit(scene_, ray, hit);
    if (s.material->isDiffuse()) return s;
    if (!bounceSpecular(s, path, rng, ray)) return std::nullopt;
  }
  return std::nullopt;
}

Color PhotonIntegrator::shadeDiffuse(const SurfaceHit& s, Rng& rng) const {
  IndependentSampler sampler(rng);
  return shadeDiffuse(s, sampler);
}

Color PhotonIntegrator::shadeDiffuse(const SurfaceHit& s, Sampler& sampler) const {
  return s.emitted() + direct(s, sampler) + caustic(s) + indirect(s, sampler);
}

Color PhotonIntegrator::direct(const SurfaceHit& s, Rng& rng) const {
  IndependentSampler sampler(rng);
  return direct(s, sampler);
}

Color PhotonIntegrator::direct(const SurfaceHit& s, Sampler& sampler) const {
  const float u0 = sampler.get1D();
  const Vec2 u = sampler.get2D();
  if (directLight_ != DirectLightMode::Mis) return directLight(embree_, lights_, s, u0, u.x, u.y);
  const Vec2 ub = sampler.get2D();
  return directLightMisLight(embree_, lights_, s, u0, u.x, u.y) +
         directLightMisBsdf(embree_, lights_, s, ub.x, ub.y);
}

Color PhotonIntegrator::caustic(const SurfaceHit& s) const {
  if (maps_.caustic.empty()) return Color(0.0f);
  ScopedNanos timer(estimateNanos_);
  return maps_.caustic.radiance(s.p, s.n, s.reflectance(), estimateParams(PhotonFilter::kAllPaths));
}

Color PhotonIntegrator::indirect(const SurfaceHit& s, Rng& rng) const {
  IndependentSampler sampler(rng);
  return indirect(s, sampler);
}

Color PhotonIntegrator::indirect(const SurfaceHit& s, Sampler& sampler) const {
  if (gather_) {
    const float weight = sampler.gatherWeight();
    if (weight <= 0.0f) return Color(0.0f);
    const float rotation = sampler.get1D();
    ScopedNanos timer(gatherNanos_);
    GatherContext& ctx = gatherContexts_.local();
    const GatherFrame frame = GatherFrame::at(s.p, s.n, s.offset, 2.0f * kPi * rotation);
    gather_->gather(frame, ctx);
    Color E = hitRadiance_->irradiance(frame, gather_->samples(), ctx, sampler.rng());
    if (!specularTriangle_.empty()) E += throughSpecularHits(frame, ctx, sampler.rng());
    return (weight * kInvPi) * s.reflectance() * E;
  }
  if (maps_.global.empty() || plan_.finalGather.run) return Color(0.0f);
  ScopedNanos timer(estimateNanos_);
  return maps_.global.radiance(s.p, s.n, s.reflectance(), estimateParams(indirectMask_));
}

Color PhotonIntegrator::throughSpecularHits(const GatherFrame& frame, const GatherContext& ctx,
                                            Rng& rng) const {
  const SampleSet& samples = gather_->samples();
  const Vec2* uv = samples.positions().data();
  const float* weight = samples.weights().data();
  Color sum(0.0f);
  // One in kSpecularStride of the specular hits, from a random first, is
  // followed, weighted kSpecularStride: each with probability 1 / stride.
  constexpr uint32_t stride = kSpecularStride;
  uint32_t rank = std::min(uint32_t(rng.uniform() * float(stride)), stride - 1);
  for (size_t i = 0; i < samples.size(); ++i) {
    const uint32_t tri = ctx.hits.triangle[i];
    if (tri == kNoTriangle || !specularTriangle_[tri]) continue;
    if (rank++ % stride != 0) continue;
    // The hit as a ray along sample i would report it (its barycentrics
    // from the point), then on through the specular bounces: one ray less
    // a sample than tracing it again.
    const Vec3 direction = frame.direction(uv[i]);  // at height 1 above the tangent plane
    const Ray ray{frame.origin, glm::normalize(direction), 0.0f, kInfinity};
    const float t = ctx.hits.height[i] * glm::length(direction);
    const SurfaceHit y = makeSurfaceHit(scene_, ray, hitAt(tri, ray.origin + t * ray.dir, t));
    SpecularPath path;
    path.depth = 1;  // x's diffuse bounce
    Ray next;
    if (!bounceSpecular(y, path, rng, next)) continue;
    if (const std::optional<SurfaceHit> z = toDiffuse(next, path, rng))
      sum += float(stride) * weight[i] * path.throughput *
             hitRadiance_->radiance(z->triangle, z->p, z->wo, rng);
  }
  return sum;
}

RayHit PhotonIntegrator::hitAt(uint32_t tri, const Vec3& point, float t) const {
  // point = a + b1 (b - a) + b2 (c - a) in the least-squares sense, in
  // double; clamped to the triangle (the point lies on it up to rounding).
  const glm::dvec3 a(scene_.vertex(tri, 0)), e1 = glm::dvec3(scene_.vertex(tri, 1)) - a,
                                             e2 = glm::dvec3(scene_.vertex(tri, 2)) - a,
                                             d = glm::dvec3(point) - a;
  const double d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
  const double p1 = glm::dot(d, e1), p2 = glm::dot(d, e2), det = d11 * d22 - d12 * d12;
  RayHit hit;
  hit.triangle = tri;
  hit.t = t;
  if (det > 0.0) {
    const double b1 = std::clamp((d22 * p1 - d12 * p2) / det, 0.0, 1.0);
    const double b2 = std::clamp((d11 * p2 - d12 * p1) / det, 0.0, 1.0 - b1);
    hit.b1 = float(b1);
    hit.b2 = float(b2);
  }
  return hit;
}

std::unique_ptr<Integrator> makePhotonIntegrator(const Scene& scene, const EmbreeScene& embree,
                                                 const LightSampler& lights,
                                                 const RenderSettings& settings, bool quiet) {
  return std::make_unique<PhotonIntegrator>(scene, embree, lights, settings, quiet);
}

}  // namespace gspm
