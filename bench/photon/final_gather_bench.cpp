// The final gather's two costs per gather point on the Cornell box (default
// photon settings), apart: visibility (the projection gather, and the ray
// gather along the same directions) and the photon map's Lo lookup over the
// hits (PhotonMapRadiance::irradiance on stored hits, gather points in random
// order). Issue 4 asks that the lookup cost no more than the visibility.
//   final_gather_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "engine/embree_scene.hpp"
#include "engine/light_sampler.hpp"
#include "engine/rng.hpp"
#include "engine/scene_loader.hpp"
#include "engine/stats.hpp"
#include "gather/gather.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/sample_set_factory.hpp"
#include "photon/photon_gather_radiance.hpp"
#include "photon/photon_integrator.hpp"

namespace gspm {
namespace {

constexpr size_t kPoints = 1024;

struct World {
  Scene scene;
  std::unique_ptr<EmbreeScene> embree;
  std::unique_ptr<LightSampler> lights;
  std::unique_ptr<PhotonIntegrator> integrator;
  std::vector<GatherFrame> frames;

  World() {
    scene = loadScene(std::string(GSPM_SOURCE_DIR) + "/scenes/cornell-box.json");
    embree = std::make_unique<EmbreeScene>(scene);
    lights = std::make_unique<LightSampler>(scene);
    integrator = std::make_unique<PhotonIntegrator>(scene, *embree, *lights, scene.settings, true);
    RenderStats stats;
    integrator->prepare(stats);
    for (const GatherPoint& p : randomSurfacePoints(scene, kPoints, 0))
      frames.push_back(GatherFrame::at(p.x, p.n, scene.surfaceEpsilon(), p.phi));
  }
  static World& get() {
    static World w;
    return w;
  }
};

std::shared_ptr<const SampleSet> samples(const benchmark::State& state) {
  return sampleSetFromSpec("geodesic:" + std::to_string(state.range(0)));
}

void BM_Visibility(benchmark::State& state, const char* method) {
  enableFlushToZero();
  World& w = World::get();
  const auto set = samples(state);
  const auto gather = makeGather(method, *w.embree, set);
  GatherContext ctx;
  size_t i = 0;
  for (auto _ : state) {
    gather->gather(w.frames[i++ % kPoints], ctx);
    benchmark::DoNotOptimize(ctx.hits.triangle.data());
  }
}

void BM_Lookup(benchmark::State& state) {
  enableFlushToZero();
  World& w = World::get();
  const auto set = samples(state);
  const auto gather = makeGather("projection", *w.embree, set);
  std::vector<GatherHits> hits(kPoints);
  GatherContext ctx;
  for (size_t i = 0; i < kPoints; ++i) {
    gather->gather(w.frames[i], ctx);
    hits[i] = ctx.hits;
  }
  const PhotonMapRadiance radiance(w.integrator->radianceLookup());
  Rng rng(0, RngDomain::Test, 0);
  Color sum(0.0f);
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ % kPoints;
    sum += radiance.irradiance(w.frames[k], *set, hits[k], rng);
  }
  benchmark::DoNotOptimize(sum);
}

void counts(benchmark::internal::Benchmark* b) {
  for (int c : {145, 2113}) b->Arg(c);
  b->Unit(benchmark::kMicrosecond);
}

BENCHMARK_CAPTURE(BM_Visibility, projection, "projection")->Apply(counts);
BENCHMARK_CAPTURE(BM_Visibility, rays, "rays")->Apply(counts);
BENCHMARK(BM_Lookup)->Apply(counts);

}  // namespace
}  // namespace gspm

BENCHMARK_MAIN();
