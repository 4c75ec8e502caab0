// Microseconds per gather point for the projection gather (float) and the ray
// gather at 145..2113 geodesic samples on the Cornell box, visibility only
// and with emission-only radiance. One benchmark iteration = one gather point
// (cycling through 1024 fixed random surface points), so the reported time
// per iteration is the time per gather point. Run with
//   gather_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <memory>

#include "engine/scene_loader.hpp"
#include "gather/gather.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/hit_radiance.hpp"
#include "gather/sample_set_factory.hpp"
#include "tests/gather/test_scenes.hpp"

namespace gspm {
namespace {

struct Fixture {
  Scene scene;
  std::unique_ptr<EmbreeScene> embree;
  std::vector<GatherFrame> frames;
  std::unique_ptr<EmissionOnlyRadiance> emission;

  Fixture() {
    scene = test::cornellBox();
    embree = std::make_unique<EmbreeScene>(scene);
    for (const GatherPoint& p : randomSurfacePoints(scene, 1024, 0))
      frames.push_back(GatherFrame::at(p.x, p.n, scene.surfaceOffsetBound(), p.phi));
    emission = std::make_unique<EmissionOnlyRadiance>(scene);
  }
  static Fixture& get() {
    static Fixture f;
    return f;
  }
};

const int kCounts[] = {145, 365, 685, 1301, 2113};

// One gather per iteration over the set "<scheme>:<count><options>".
void runGather(benchmark::State& state, const char* method, bool withRadiance,
               const std::string& scheme = "geodesic", const std::string& options = "") {
  enableFlushToZero();
  Fixture& f = Fixture::get();
  const auto set = sampleSetFromSpec(scheme + ":" + std::to_string(state.range(0)) + options);
  const auto gather = makeGather(method, *f.embree, set);
  GatherContext ctx;
  Rng rng(0, RngDomain::Test, 0);
  size_t i = 0;
  Color sum(0.0f);
  for (auto _ : state) {
    const GatherFrame& frame = f.frames[i++ & 1023];
    gather->gather(frame, ctx);
    if (withRadiance) sum += f.emission->irradiance(frame, *set, ctx, rng);
    benchmark::DoNotOptimize(ctx.hits.triangle.data());
  }
  benchmark::DoNotOptimize(sum);
  state.counters["samples"] = double(set->size());
  state.counters["triangles"] = double(f.scene.triangleCount());
}

void BM_Projection(benchmark::State& s) {
  runGather(s, "projection", false);
}
void BM_Rays(benchmark::State& s) {
  runGather(s, "rays", false);
}
void BM_ProjectionWithRadiance(benchmark::State& s) {
  runGather(s, "projection", true);
}
void BM_RaysWithRadiance(benchmark::State& s) {
  runGather(s, "rays", true);
}

// The projection gather over the paper's ordered and unordered sets
// (Table 2's schemes), for profiling one against another.
void BM_ProjectionScheme(benchmark::State& state, const char* scheme, const char* options) {
  runGather(state, "projection", false, scheme, options);
}

void counts(benchmark::internal::Benchmark* b) {
  for (int c : kCounts) b->Arg(c);
  b->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_Projection)->Apply(counts);
BENCHMARK(BM_Rays)->Apply(counts);
BENCHMARK(BM_ProjectionWithRadiance)->Apply(counts);
BENCHMARK(BM_RaysWithRadiance)->Apply(counts);
BENCHMARK_CAPTURE(BM_ProjectionScheme, geodesic_lines, "geodesic", "")->Apply(counts);
BENCHMARK_CAPTURE(BM_ProjectionScheme, geodesic_bins, "geodesic", ",order=bins")->Apply(counts);
BENCHMARK_CAPTURE(BM_ProjectionScheme, sillion_puech, "sillion-puech", "")->Apply(counts);
BENCHMARK_CAPTURE(BM_ProjectionScheme, poisson, "poisson", "")->Apply(counts);

}  // namespace
}  // namespace gspm

BENCHMARK_MAIN();
