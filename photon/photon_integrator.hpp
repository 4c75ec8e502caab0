// Integrator "photon": camera paths follow specular bounces to the first
// diffuse hit x, where
//   L(x) = Le + direct (light sampling, shadow rays)
//        + caustic (caustic map, if the plan built one)
//        + indirect.
// With --gather none the indirect term is read straight from the global map,
// restricted to photons that made at least one diffuse bounce before x: the
// direct and caustic parts of the global map are already counted by light
// sampling and the caustic map. With --gather projection|rays the indirect
// term is rho/pi * sum_i w_i Lo(y_i) over the gather's hits y_i, with Lo read
// from the FULL global map through radianceLookup() (O(1) per sample), or
// with --indirect single-bounce, the direct light at y_i (no photons at all).
// A gather hit y_i on a mirror or glass is followed through its specular
// bounces to the first diffuse z_i, whose Lo counts instead.
#pragma once

#include <tbb/enumerable_thread_specific.h>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/embree_scene.hpp"
#include "engine/integrator.hpp"
#include "engine/light_sampler.hpp"
#include "engine/scene.hpp"
#include "engine/surface.hpp"
#include "gather/gather.hpp"
#include "gather/gather_frame.hpp"
#include "gather/gather_settings.hpp"
#include "gather/hit_radiance.hpp"
#include "photon/pass_plan.hpp"
#include "photon/photon_map.hpp"
#include "photon/photon_maps.hpp"
#include "photon/photon_render_settings.hpp"
#include "photon/photon_settings.hpp"
#include "photon/precomputed_irradiance.hpp"

namespace gspm {

class PhotonIntegrator : public Integrator {
 public:
  // The scene, BVH and light sampler must outlive the integrator.
  PhotonIntegrator(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights,
                   const RenderSettings& settings, bool quiet = false);

  std::string name() const override { return "photon"; }
  // Plans the passes, has the maps traced and built (photon_maps.hpp),
  // precomputes irradiance when a gather will need it; records passes,
  // times and stats.section("photons").
  void prepare(RenderStats& stats) override;
  Color radiance(const Ray& ray, Rng& rng) const override;
  // Dimensions per diffuse hit: light pick (1D), light point (2D), with MIS
  // the BSDF direction (2D), then the gather rotation (1D). The gather runs
  // only where sampler.gatherWeight() > 0, and is scaled by it.
  Color radiance(const Ray& ray, Sampler& sampler) const override;

  // The terms at a diffuse hit x (s.material->isDiffuse()). The Rng forms
  // draw every value from rng (an IndependentSampler) and always gather.
  Color shadeDiffuse(const SurfaceHit& s, Rng& rng) const;  // Le + direct + caustic + indirect
  Color shadeDiffuse(const SurfaceHit& s, Sampler& sampler) const;
  Color direct(const SurfaceHit& s, Rng& rng) const;
  Color direct(const SurfaceHit& s, Sampler& sampler) const;
  Color caustic(const SurfaceHit& s) const;
  // Indirect light at x: the final gather, or with --gather none the global
  // map's k-NN estimate over the photons with a diffuse bounce before x.
  Color indirect(const SurfaceHit& s, Rng& rng) const;
  // The same, the gather's rotation from the sampler, times gatherWeight()
  // (0: no gather at this sample). The direct read of the map (no gather) is
  // not random and runs at every sample, unweighted.
  Color indirect(const SurfaceHit& s, Sampler& sampler) const;

  const PassPlan& plan() const { return plan_; }
  const PhotonSettings& settings() const { return settings_; }
  const PhotonMap& globalMap() const { return maps_.global; }
  const PhotonMap& causticMap() const { return maps_.caustic; }
  bool hasCausticMap() const { return plan_.causticPhotons.run; }
  const PrecomputedIrradiance& precomputedIrradiance() const { return precomputed_; }
  // O(1) Lo(y) = albedo/pi * E(y) from the full global map; empty unless the
  // plan ran irradiance_precompute.
  const RadianceLookup& radianceLookup() const { return lookup_; }
  EstimateParams estimateParams(uint32_t pathMask) const;
  // Photon paths the indirect term reads from the global map.
  uint32_t indirectPathMask() const { return indirectMask_; }
  // CPU seconds spent in photon estimates while rendering, summed over threads.
  double estimateSeconds() const { return 1e-9 * static_cast<double>(estimateNanos_.load()); }

  void report(RenderStats& stats) const override;

 private:
  void prepareGather();
  // A camera or gather path between its specular bounces.
  struct SpecularPath {
    Color throughput{1.0f};  // the bounces' weights so far
    float etaScale = 1.0f;   // the refractions' factors taken out again, for roulette
    int depth = 0;           // bounces made
  };
  // One specular bounce at s (BSDF sampling; past the photons' free
  // bounces, their roulette): the path's next ray, or false where it ends.
  bool bounceSpecular(const SurfaceHit& s, SpecularPath& path, Rng& rng, Ray& next) const;
  // Follows `ray` through specular bounces to its first diffuse hit; none if
  // it leaves the scene, is absorbed or passes max_depth.
  std::optional<SurfaceHit> toDiffuse(Ray ray, SpecularPath& path, Rng& rng) const;
  // The gather's hits on specular triangles: the atlas holds no Lo there, so
  // each such sample follows its direction through the specular bounces to a
  // diffuse z and adds w_i T_i Lo(z) (paths L..D S+ D at x; the light seen
  // through them, L S+ D, is the caustic map's).
  // Only one in kSpecularStride of them, at random, weighted by it: on
  // scenes/cornell-box-glass.json's default render (512x512, 16 spp) 4
  // took 15.7 CPU s against 23.2 for every one and 12.6 for none, the masked
  // relMSE 0.00247 against 0.00246 (8: 13.7 s, 0.00250; 16: 0.00259).
  static constexpr uint32_t kSpecularStride = 4;
  Color throughSpecularHits(const GatherFrame& frame, const GatherContext& ctx, Rng& rng) const;
  // Triangle tri's hit at `point` (on it up to rounding), t along the ray.
  RayHit hitAt(uint32_t tri, const Vec3& point, float t) const;

  const Scene& scene_;
  const EmbreeScene& embree_;
  const LightSampler& lights_;
  DirectLightMode directLight_;    // the engine's: light samples or MIS
  PhotonRenderSettings photon_;    // the indirect mode (and the plan's photon counts)
  GatherSettings gatherSettings_;  // the final gather's method and sample set
  PhotonSettings settings_;
  PassPlan plan_;
  PhotonMaps maps_;
  PrecomputedIrradiance precomputed_;
  RadianceLookup lookup_;
  uint32_t indirectMask_ = PhotonFilter::kIndirectOnly;
  mutable std::atomic<uint64_t> estimateNanos_{0};
  // The final gather (absent with --gather none), what it collects at its
  // hits, and one scratch context per thread.
  std::unique_ptr<Gather> gather_;
  std::unique_ptr<HitRadiance> hitRadiance_;
  std::vector<uint8_t> specularTriangle_;  // per triangle; empty without specular surfaces
  mutable tbb::enumerable_thread_specific<GatherContext> gatherContexts_;
  mutable std::atomic<uint64_t> gatherNanos_{0};
};

std::unique_ptr<Integrator> makePhotonIntegrator(const Scene& scene, const EmbreeScene& embree,
                                                 const LightSampler& lights,
                                                 const RenderSettings& settings,
                                                 bool quiet = false);

}  // namespace gspm
