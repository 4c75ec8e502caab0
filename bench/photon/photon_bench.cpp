// Photon mapper speed against its raw parts, measured in one run:
//  - rays/s of photon tracing (every Embree ray it casts) vs a raw loop of
//    EmbreeScene::intersect with random rays inside the Cornell box;
//  - PhotonMap build (1M photons) vs nanoflann over a plain point array;
//  - PhotonMap k-NN (k = 50, normal rejection, max radius) vs nanoflann's
//    knnSearch on the same points;
//  - RadianceLookup::outgoing, the gather's per-sample Lo(y).
// Run with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true;
// the ratios of medians are printed at the end.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nanoflann.hpp>
#include <string>
#include <vector>

#include "bench/median.hpp"
#include "engine/embree_scene.hpp"
#include "engine/light_sampler.hpp"
#include "engine/rng.hpp"
#include "engine/scene.hpp"
#include "engine/scene_loader.hpp"
#include "photon/photon_map.hpp"
#include "photon/photon_tracer.hpp"
#include "photon/precomputed_irradiance.hpp"
#include "photon/render_settings_table.hpp"

namespace gspm {
namespace {

constexpr size_t kMapPhotons = 1000000;
constexpr int kK = 50;

struct World {
  Scene scene;
  std::unique_ptr<EmbreeScene> embree;
  std::unique_ptr<LightSampler> lights;
  std::vector<Photon> photons;  // kMapPhotons global photons
  std::vector<Vec3> points;     // their positions, for raw nanoflann
  std::vector<Vec3> queryPoints, queryNormals;
  std::unique_ptr<PhotonMap> map;  // leaf order (the default)
  std::unique_ptr<PhotonMap> inputOrderMap;
  std::unique_ptr<PrecomputedIrradiance> pre;
  std::unique_ptr<RadianceLookup> lookup;
  std::vector<uint32_t> lookupTris;
  float maxRadius = 0.0f;
};

World& world() {
  static World* instance = [] {
    auto* w = new World;
    const std::string path = std::string(GSPM_SOURCE_DIR) + "/scenes/cornell-box.json";
    w->scene = loadScene(path, renderSettingDescriptions());
    w->embree = std::make_unique<EmbreeScene>(w->scene);
    w->lights = std::make_unique<LightSampler>(w->scene);
    w->maxRadius = PhotonSettings::defaultMaxRadius(w->scene);
    PhotonSettings s;
    enableFlushToZero();
    // Emit until about kMapPhotons are stored, then keep exactly that many.
    PhotonTraceResult r =
        tracePhotons(w->scene, *w->embree, *w->lights, PhotonPass::Global, kMapPhotons / 2, s);
    if (r.photons.size() < kMapPhotons)
      r = tracePhotons(w->scene, *w->embree, *w->lights, PhotonPass::Global,
                       kMapPhotons * kMapPhotons / std::max<size_t>(1, r.photons.size()) / 2 + 1000,
                       s);
    r.photons.resize(std::min(r.photons.size(), kMapPhotons));
    w->photons = r.photons;
    for (const Photon& p : w->photons) w->points.push_back(p.position);
    Rng rng(7, RngDomain::Test, 0);
    for (int i = 0; i < 4096; ++i) {
      const Photon& p = w->photons[rng.below(uint32_t(w->photons.size()))];
      w->queryPoints.push_back(p.position);
      w->queryNormals.push_back(p.normal());
    }
    w->map = std::make_unique<PhotonMap>(w->photons);
    w->inputOrderMap = std::make_unique<PhotonMap>();
    w->inputOrderMap->build(w->photons, false);
    EstimateParams params;
    params.k = kK;
    params.maxRadius = w->maxRadius;
    w->pre = std::make_unique<PrecomputedIrradiance>();
    w->pre->build(*w->map, params, PrecomputedIrradiance::everyNth(w->map->photons(), kK / 4));
    w->lookup = std::make_unique<RadianceLookup>();
    // The lookup's read speed does not depend on how its texels were filled:
    // the nearest points fill it without a k-NN search per texel.
    w->lookup->build(w->scene, *w->map, *w->pre, params, w->maxRadius / 16.0f,
                     TexelFill::NearestPoint);
    // Queries for the lookup: the triangle under each query point (cast down its normal).
    for (size_t i = 0; i < w->queryPoints.size(); ++i) {
      const Vec3 n = w->queryNormals[i];
      const RayHit h = w->embree->intersect(Ray{w->queryPoints[i] + 1e-3f * n, -n, 0.0f, 1e-2f});
      w->lookupTris.push_back(h.hit() ? h.triangle : 0u);
    }
    return w;
  }();
  return *instance;
}

// Collected per repetition, medians printed at the end.
std::map<std::string, std::vector<double>> g_rates;
void record(benchmark::State& state, const std::string& name, double itemsPerSecondDivisor,
            double items) {
  (void)state;
  g_rates[name].push_back(items / itemsPerSecondDivisor);
}

// ---- rays -----------------------------------------------------------------

void BM_RawEmbreeRays(benchmark::State& state) {
  World& w = world();
  enableFlushToZero();
  const Bounds b = w.scene.bounds;
  Rng rng(1, RngDomain::Test, 1);
  std::vector<Ray> rays(1 << 16);
  for (Ray& r : rays) {
    const Vec3 o =
        b.lo + (b.hi - b.lo) * Vec3(0.05f + 0.9f * rng.uniform(), 0.05f + 0.9f * rng.uniform(),
                                    0.05f + 0.9f * rng.uniform());
    const float z = 2.0f * rng.uniform() - 1.0f, phi = 2.0f * kPi * rng.uniform();
    const float s = std::sqrt(1.0f - z * z);
    r = Ray{o, Vec3(s * std::cos(phi), s * std::sin(phi), z), 0.0f, kInfinity};
  }
  uint64_t cast = 0, hits = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    for (const Ray& r : rays) hits += w.embree->intersect(r).hit();
    cast += rays.size();
  }
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  benchmark::DoNotOptimize(hits);
  state.counters["rays_per_s"] = benchmark::Counter(double(cast), benchmark::Counter::kIsRate);
  record(state, "raw_embree_rays_per_s", sec, double(cast));
}

void BM_PhotonTracingRays(benchmark::State& state) {
  World& w = world();
  PhotonSettings s;
  uint64_t cast = 0, emitted = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    const PhotonTraceResult r =
        tracePhotons(w.scene, *w.embree, *w.lights, PhotonPass::Global, 100000, s);
    cast += r.raysCast;
    emitted += r.emitted;
    benchmark::DoNotOptimize(r.photons.data());
  }
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  state.counters["rays_per_s"] = benchmark::Counter(double(cast), benchmark::Counter::kIsRate);
  state.counters["photons_per_s"] =
      benchmark::Counter(double(emitted), benchmark::Counter::kIsRate);
  record(state, "photon_tracing_rays_per_s", sec, double(cast));
  record(state, "photons_traced_per_s", sec, double(emitted));
}

// ---- kd-tree build ---------------------------------------------------------

struct PointCloud {
  const std::vector<Vec3>* pts;
  size_t kdtree_get_point_count() const { return pts->size(); }
  float kdtree_get_pt(uint32_t i, size_t d) const { return (*pts)[i][int(d)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const {
    return false;
  }
};
using RawTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<float, PointCloud, float, uint32_t>, PointCloud, 3, uint32_t>;

void BM_RawNanoflannBuild(benchmark::State& state) {
  World& w = world();
  PointCloud cloud{&w.points};
  const auto t0 = std::chrono::steady_clock::now();
  int64_t n = 0;
  for (auto _ : state) {
    RawTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    benchmark::DoNotOptimize(&tree);
    ++n;
  }
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  record(state, "raw_nanoflann_build_s", double(n), sec);
}

void BM_PhotonMapBuild(benchmark::State& state) {
  World& w = world();
  const bool leafOrder = state.range(0) != 0;
  double sec = 0.0;
  int64_t n = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<Photon> copy = w.photons;  // the copy is not the build's cost
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    PhotonMap map;
    map.build(std::move(copy), leafOrder);
    sec += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(&map);
    state.PauseTiming();
    { PhotonMap gone(std::move(map)); }
    state.ResumeTiming();
    ++n;
  }
  record(state, leafOrder ? "photon_map_build_s" : "photon_map_build_input_order_s", double(n),
         sec);
}

// ---- k-NN ------------------------------------------------------------------

void BM_RawNanoflannKnn(benchmark::State& state) {
  World& w = world();
  static PointCloud cloud{&w.points};
  static RawTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  std::vector<uint32_t> idx(kK);
  std::vector<float> d2(kK);
  size_t q = 0;
  uint64_t done = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    const Vec3& p = w.queryPoints[q++ & 4095];
    const float v[3] = {p.x, p.y, p.z};
    nanoflann::KNNResultSet<float, uint32_t> rs(kK);
    rs.init(idx.data(), d2.data());
    tree.findNeighbors(rs, v, nanoflann::SearchParams(32, 0.0f, false));
    benchmark::DoNotOptimize(d2.data());
    ++done;
  }
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  state.counters["queries_per_s"] = benchmark::Counter(double(done), benchmark::Counter::kIsRate);
  record(state, "raw_nanoflann_knn_per_s", sec, double(done));
}

void BM_PhotonMapKnn(benchmark::State& state) {
  World& w = world();
  const bool leafOrder = state.range(0) != 0;
  const PhotonMap& map = leafOrder ? *w.map : *w.inputOrderMap;
  std::vector<PhotonNeighbor> out(kK);
  size_t q = 0;
  uint64_t done = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    const size_t i = q++ & 4095;
    PhotonFilter f;
    f.useNormal = true;
    f.normal = w.queryNormals[i];
    const int n = map.nearest(w.queryPoints[i], kK, w.maxRadius, f, out.data());
    benchmark::DoNotOptimize(n);
    ++done;
  }
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  state.counters["queries_per_s"] = benchmark::Counter(double(done), benchmark::Counter::kIsRate);
  record(state, leafOrder ? "photon_map_knn_per_s" : "photon_map_knn_input_order_per_s", sec,
         double(done));
}

void BM_PhotonMapIrradianceEstimate(benchmark::State& state) {
  World& w = world();
  EstimateParams params;
  params.k = kK;
  params.maxRadius = w.maxRadius;
  size_t q = 0;
  for (auto _ : state) {
    const size_t i = q++ & 4095;
    benchmark::DoNotOptimize(w.map->irradiance(w.queryPoints[i], w.queryNormals[i], params));
  }
  state.counters["queries_per_s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RadianceLookup(benchmark::State& state) {
  World& w = world();
  size_t q = 0;
  for (auto _ : state) {
    const size_t i = q++ & 4095;
    benchmark::DoNotOptimize(
        w.lookup->outgoing(w.lookupTris[i], w.queryPoints[i], w.queryNormals[i]));
  }
  state.counters["lookups_per_s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

// One thread for the like-for-like ratios (the raw loops are single-threaded).
BENCHMARK(BM_RawEmbreeRays)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PhotonTracingRays)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RawNanoflannBuild)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_PhotonMapBuild)
    ->ArgName("leaf_order")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();
BENCHMARK(BM_RawNanoflannKnn)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PhotonMapKnn)->ArgName("leaf_order")->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PhotonMapIrradianceEstimate)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RadianceLookup)->Unit(benchmark::kNanosecond);

using bench::median;

}  // namespace
}  // namespace gspm

int main(int argc, char** argv) {
  using namespace gspm;
  // Photon tracing runs on TBB; one thread so that it compares with the raw
  // single-threaded Embree loop (GSPM_BENCH_THREADS overrides).
  const char* env = std::getenv("GSPM_BENCH_THREADS");
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                              env ? size_t(std::atoi(env)) : 1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  world();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  auto m = [&](const char* k) { return median(g_rates[k]); };
  std::printf("\n--- medians over repetitions ---\n");
  std::printf(
      "photon tracing   %.2f Mrays/s vs raw Embree %.2f Mrays/s: ratio %.3f (%.2f Mphotons/s)\n",
      m("photon_tracing_rays_per_s") * 1e-6, m("raw_embree_rays_per_s") * 1e-6,
      m("photon_tracing_rays_per_s") / m("raw_embree_rays_per_s"),
      m("photons_traced_per_s") * 1e-6);
  std::printf(
      "kd-tree build    PhotonMap %.3f s vs raw nanoflann %.3f s (%zu photons): ratio %.3f\n",
      m("photon_map_build_s"), m("raw_nanoflann_build_s"), world().photons.size(),
      m("photon_map_build_s") / m("raw_nanoflann_build_s"));
  std::printf("  input order    PhotonMap %.3f s: ratio %.3f\n",
              m("photon_map_build_input_order_s"),
              m("photon_map_build_input_order_s") / m("raw_nanoflann_build_s"));
  std::printf("k-NN (k=%d)      PhotonMap %.2f us vs raw nanoflann %.2f us: ratio %.3f\n", kK,
              1e6 / m("photon_map_knn_per_s"), 1e6 / m("raw_nanoflann_knn_per_s"),
              m("raw_nanoflann_knn_per_s") / m("photon_map_knn_per_s"));
  std::printf("  input order    PhotonMap %.2f us: ratio %.3f\n",
              1e6 / m("photon_map_knn_input_order_per_s"),
              m("raw_nanoflann_knn_per_s") / m("photon_map_knn_input_order_per_s"));
  return 0;
}
