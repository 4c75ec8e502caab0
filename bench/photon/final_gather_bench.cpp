// The final gather's two costs per gather point on the Cornell box (default
// photon settings, 1024 random surface points): visibility (the projection
// gather, and the ray gather along the same directions) alone, and followed
// by the photon map's Lo lookup over its hits (PhotonMapRadiance). Issue 4 asks that the lookup
// cost no more than the visibility, and that projection be >= 10x faster than rays at 2113 samples
// with lookups: the ratios of the medians over repetitions are printed at the end. The machine is
// shared and swings in speed: interleave the repetitions, so that every ratio compares runs from
// the same stretch of time. BM_VisibilityAndLookupApart times the two one
// after the other in each iteration, for a ratio from the same moments.
//   final_gather_bench --benchmark_repetitions=9 --benchmark_enable_random_interleaving=true
//                      --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench/median.hpp"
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
#include "photon/render_settings_table.hpp"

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
    scene = loadScene(std::string(GSPM_SOURCE_DIR) + "/scenes/cornell-box.json",
                      renderSettingDescriptions());
    embree = std::make_unique<EmbreeScene>(scene);
    lights = std::make_unique<LightSampler>(scene);
    integrator = std::make_unique<PhotonIntegrator>(scene, *embree, *lights, scene.settings, true);
    RenderStats stats;
    integrator->prepare(stats);
    for (const GatherPoint& p : randomSurfacePoints(scene, kPoints, 0))
      frames.push_back(GatherFrame::at(p.x, p.n, scene.surfaceOffsetBound(), p.phi));
  }
  static World& get() {
    static World w;
    return w;
  }
};

// Microseconds per gather point of each repetition, by name and sample count.
std::map<std::pair<std::string, int>, std::vector<double>> g_us;

// Times the benchmark's loop body on its own clock (one repetition = one call).
template <typename Body>
void timed(benchmark::State& state, const std::string& name, Body&& body) {
  const auto t0 = std::chrono::steady_clock::now();
  size_t iterations = 0;
  for (auto _ : state) {
    body(iterations++);
  }
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  if (iterations) g_us[{name, int(state.range(0))}].push_back(us / double(iterations));
}

std::shared_ptr<const SampleSet> samples(const benchmark::State& state) {
  return sampleSetFromSpec("geodesic:" + std::to_string(state.range(0)));
}

void BM_Visibility(benchmark::State& state, const char* method) {
  enableFlushToZero();
  World& w = World::get();
  const auto set = samples(state);
  const auto gather = makeGather(method, *w.embree, set);
  GatherContext ctx;
  timed(state, method, [&](size_t i) {
    gather->gather(w.frames[i % kPoints], ctx);
    benchmark::DoNotOptimize(ctx.hits.triangle.data());
  });
}

// A gather at a point and then the photon Lo sum over its hits, as the
// renderer does them (the hits still in cache).
struct GatherThenLookup {
  std::shared_ptr<const SampleSet> set;
  std::unique_ptr<Gather> gather;
  PhotonMapRadiance radiance{World::get().integrator->radianceLookup()};
  GatherContext ctx;
  Rng rng{0, RngDomain::Test, 0};
  Color sum{0.0f};

  GatherThenLookup(const benchmark::State& state, const char* method)
      : set(samples(state)), gather(makeGather(method, *World::get().embree, set)) {
    enableFlushToZero();
  }
  const GatherFrame& visibility(size_t i) {
    const GatherFrame& f = World::get().frames[i % kPoints];
    gather->gather(f, ctx);
    return f;
  }
  void lookup(const GatherFrame& f) { sum += radiance.irradiance(f, *set, ctx, rng); }
};

// The lookup's cost is this minus the visibility alone.
void BM_WithLookup(benchmark::State& state, const char* method) {
  GatherThenLookup g(state, method);
  timed(state, std::string(method) + "+lookup", [&](size_t i) { g.lookup(g.visibility(i)); });
  benchmark::DoNotOptimize(g.sum);
}

// The projection gather and the lookup after it, each timed on its own in
// the same iterations: their ratio then compares the same stretch of the
// machine (the difference of two benchmarks above swings with it).
void BM_VisibilityAndLookupApart(benchmark::State& state) {
  GatherThenLookup g(state, "projection");
  using Clock = std::chrono::steady_clock;
  Clock::duration visibility{}, lookup{};
  size_t iterations = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const GatherFrame& f = g.visibility(iterations++);
    const auto t1 = Clock::now();
    g.lookup(f);
    const auto t2 = Clock::now();
    visibility += t1 - t0;
    lookup += t2 - t1;
  }
  benchmark::DoNotOptimize(g.sum);
  if (iterations == 0) return;
  const auto us = [&](Clock::duration d) {
    return std::chrono::duration<double, std::micro>(d).count() / double(iterations);
  };
  g_us[{"apart: visibility", int(state.range(0))}].push_back(us(visibility));
  g_us[{"apart: lookup", int(state.range(0))}].push_back(us(lookup));
}

void counts(benchmark::internal::Benchmark* b) {
  for (int c : {145, 2113}) b->Arg(c);
  b->Unit(benchmark::kMicrosecond);
}

BENCHMARK_CAPTURE(BM_Visibility, projection, "projection")->Apply(counts);
BENCHMARK_CAPTURE(BM_Visibility, rays, "rays")->Apply(counts);
BENCHMARK_CAPTURE(BM_WithLookup, projection, "projection")->Apply(counts);
BENCHMARK_CAPTURE(BM_WithLookup, rays, "rays")->Apply(counts);
BENCHMARK(BM_VisibilityAndLookupApart)->Apply(counts);

using bench::median;

}  // namespace
}  // namespace gspm

int main(int argc, char** argv) {
  using namespace gspm;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("\n--- medians over repetitions, us per gather point ---\n");
  for (int count : {145, 2113}) {
    const double p = median(g_us[{"projection", count}]), r = median(g_us[{"rays", count}]),
                 pl = median(g_us[{"projection+lookup", count}]),
                 rl = median(g_us[{"rays+lookup", count}]);
    if (p <= 0.0 || r <= 0.0 || pl <= 0.0 || rl <= 0.0) continue;
    std::printf(
        "%4d samples: projection %.2f, rays %.2f; with lookups %.2f, %.2f; lookup %.2f "
        "(lookup / projection %.2f); speedup %.1fx visibility, %.1fx with lookups\n",
        count, p, r, pl, rl, pl - p, (pl - p) / p, r / p, rl / pl);
  }
  for (int count : {145, 2113}) {
    const double v = median(g_us[{"apart: visibility", count}]),
                 l = median(g_us[{"apart: lookup", count}]);
    if (v > 0.0 && l > 0.0)
      std::printf(
          "%4d samples, timed apart in the same iterations: projection %.2f, lookup %.2f "
          "(lookup / projection %.2f)\n",
          count, v, l, l / v);
  }
  return 0;
}
