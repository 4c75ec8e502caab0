#include "verify/gather_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <stdexcept>

#include "engine/embree_scene.hpp"
#include "engine/light_sampler.hpp"
#include "engine/rng.hpp"
#include "engine/stats.hpp"
#include "gather/cpu_isa.hpp"
#include "gather/gather.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/sample_set_factory.hpp"
#include "photon/photon_radiance_source.hpp"
#include "verify/scale_scenes.hpp"

namespace gspm {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU time of the calling thread. The passes are timed with it as well as
// with the wall clock, which on a shared machine also counts the stretches
// when other processes hold the core (wall times of several times the CPU
// time at a load of 8 on 2 cores).
double threadMicros() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * double(ts.tv_sec) + 1e-3 * double(ts.tv_nsec);
}

// One timed pass over the points: us per point, thread CPU and wall.
struct PassTime {
  double cpu = 0.0, wall = 0.0;
};

template <typename Body>
PassTime timePass(size_t points, Body&& body) {
  const double c0 = threadMicros();
  const auto w0 = Clock::now();
  for (size_t i = 0; i < points; ++i) body(i);
  const double wall = std::chrono::duration<double, std::micro>(Clock::now() - w0).count();
  const double cpu = threadMicros() - c0;
  return {cpu / double(points), wall / double(points)};
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

const char* const kMethods[] = {"projection", "rays"};

// One (sample set, method): its gather, its own scratch, its timings.
struct Pass {
  std::string spec;  // as given, e.g. "geodesic:2113"
  std::shared_ptr<const SampleSet> set;
  std::string method;
  std::unique_ptr<Gather> gather;
  GatherContext ctx;
  std::vector<PassTime> visibility, lookup;  // per repetition, us per point
  GatherWork work;                           // summed over the points of one visibility pass
};

// Visibility at every point, on this thread; us per point.
PassTime timeVisibility(Pass& p, const std::vector<GatherFrame>& frames, bool countWork) {
  return timePass(frames.size(), [&](size_t i) {
    p.gather->gather(frames[i], p.ctx);
    if (countWork) {
      p.work.nodesVisited += p.ctx.work.nodesVisited;
      p.work.polygonsProjected += p.ctx.work.polygonsProjected;
      p.work.samplesWritten += p.ctx.work.samplesWritten;
    }
  });
}

// Visibility and then E = sum w Lo over the hits, as the renderer does them
// (the hits still in cache); us per point. The lookup's random streams are
// those of gspm compare.
PassTime timeWithLookup(Pass& p, const std::vector<GatherFrame>& frames,
                        const HitRadiance& radiance, uint64_t seed, Color& sink) {
  return timePass(frames.size(), [&](size_t i) {
    Rng rng(seed + 1, RngDomain::GatherPoints, i);
    p.gather->gather(frames[i], p.ctx);
    sink += radiance.irradiance(frames[i], *p.set, p.ctx, rng);
  });
}

// 21.5x, 4.12x, 0.44x, 0.00103x: three digits whatever the size.
std::string ratioText(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3gx", x);
  return buf;
}

}  // namespace

double GatherBenchReport::ratio(const std::string& scene, const std::string& samples,
                                bool lookup) const {
  double projection = 0.0, rays = 0.0;
  for (const GatherBenchRow& r : rows)
    if (r.scene == scene && r.samples == samples && r.lookup == lookup)
      (r.method == "rays" ? rays : projection) = r.usPerPoint;
  return projection > 0.0 && rays > 0.0 ? rays / projection : 0.0;
}

GatherBenchReport runGatherBench(const GatherBenchOptions& options) {
  const auto start = Clock::now();
  enableFlushToZero();
  auto progress = [&](const std::string& s) {
    if (options.progress) options.progress(s);
  };

  // Every name and spec checked before anything runs.
  std::vector<const ScaleSceneSpec*> specs;
  if (options.scenes.empty())
    for (const ScaleSceneSpec& s : scaleSceneSpecs()) specs.push_back(&s);
  for (const std::string& name : options.scenes) specs.push_back(&scaleSceneSpec(name));
  const std::vector<std::string> specStrings =
      options.samples.empty() ? std::vector<std::string>{"geodesic:145", "geodesic:365",
                                                         "geodesic:1301", "geodesic:2113"}
                              : options.samples;
  std::vector<std::pair<std::string, std::shared_ptr<const SampleSet>>> sets;
  for (const std::string& spec : specStrings) sets.emplace_back(spec, sampleSetFromSpec(spec));
  if (options.points == 0) throw std::invalid_argument("gather bench: no points");
  const int repetitions = std::max(options.repetitions, 1);

  GatherBenchReport report;
  report.points = options.points;
  report.repetitions = repetitions;
  Color sink(0.0f);

  for (const ScaleSceneSpec* spec : specs) {
    const std::string& name = spec->name;
    GatherBenchScene info;
    info.name = name;
    auto stage = [&](const char* what, Clock::time_point t0) {
      info.setupSeconds.emplace_back(what, secondsSince(t0));
    };

    progress(name + ": generating the scene");
    auto t0 = Clock::now();
    const ScaleScene generated = makeScaleScene(*spec, options.cornellPath);
    const Scene& scene = generated.scene;
    stage("scene", t0);
    info.description = generated.description;
    info.triangles = scene.triangleCount();

    progress(name + ": Embree BVH over " + std::to_string(info.triangles) + " triangles");
    t0 = Clock::now();
    const EmbreeScene embree(scene, options.setupThreads);
    stage("embree", t0);

    progress(name + ": photon pass and irradiance lookup");
    t0 = Clock::now();
    const LightSampler lights(scene);
    RenderStats photonStats;
    const PhotonRadianceSource photons = preparePhotonRadiance(
        scene, embree, lights, scene.settings, options.setupThreads, /*quiet=*/true, photonStats);
    if (!photons.radiance)
      throw std::runtime_error(name + ": the photon pass built no radiance lookup");
    stage("photons", t0);

    progress(name + ": building the gathers");
    t0 = Clock::now();
    std::vector<Pass> passes;
    passes.reserve(sets.size() * 2);
    for (const auto& [setSpec, set] : sets)
      for (const char* method : kMethods) {
        Pass& p = passes.emplace_back();
        p.spec = setSpec;
        p.set = set;
        p.method = method;
        p.gather = makeGather(method, embree, set);
      }
    stage("gathers", t0);

    t0 = Clock::now();
    std::vector<GatherFrame> frames;
    for (const GatherPoint& p : randomSurfacePoints(scene, options.points, options.seed))
      frames.push_back(GatherFrame::at(p.x, p.n, gatherOffset(scene, p), p.phi));
    if (frames.empty()) throw std::runtime_error(name + ": no diffuse surface to gather at");
    info.points = frames.size();
    // Untimed: every context's scratch and the lookup's per-thread caches
    // are allocated here, not in the first timed pass.
    for (Pass& p : passes) {
      Rng rng(options.seed + 1, RngDomain::GatherPoints, 0);
      p.gather->gather(frames[0], p.ctx);
      sink += photons.radiance->irradiance(frames[0], *p.set, p.ctx, rng);
    }
    stage("points", t0);

    const auto benchStart = Clock::now();
    for (int rep = 0; rep < repetitions; ++rep)
      for (Pass& p : passes) {
        const std::string label = name + ": repetition " + std::to_string(rep + 1) + "/" +
                                  std::to_string(repetitions) + ", " + p.method + " " + p.spec;
        progress(label);
        p.visibility.push_back(timeVisibility(p, frames, /*countWork=*/rep == 0));
        progress(label + " + lookup");
        p.lookup.push_back(timeWithLookup(p, frames, *photons.radiance, options.seed, sink));
      }
    info.benchSeconds = secondsSince(benchStart);

    for (const Pass& p : passes)
      for (bool lookup : {false, true}) {
        GatherBenchRow r;
        r.scene = name;
        r.triangles = info.triangles;
        r.samples = p.spec;
        r.sampleCount = p.set->size();
        r.method = p.method;
        r.lookup = lookup;
        std::vector<double> wall;
        for (const PassTime& t : lookup ? p.lookup : p.visibility) {
          r.repetitionsUs.push_back(t.cpu);
          wall.push_back(t.wall);
        }
        r.usPerPoint = median(r.repetitionsUs);
        r.wallUsPerPoint = median(wall);
        const double n = double(frames.size());
        r.nodesVisited = double(p.work.nodesVisited) / n;
        r.polygonsProjected = double(p.work.polygonsProjected) / n;
        r.samplesWritten = double(p.work.samplesWritten) / n;
        report.rows.push_back(std::move(r));
      }
    report.scenes.push_back(std::move(info));
  }
  // The lookups' sum is used, so no pass can be optimised away.
  if (!std::isfinite(sink.r + sink.g + sink.b))
    throw std::runtime_error("gather bench: a non-finite irradiance");
  report.seconds = secondsSince(start);
  return report;
}

std::string formatGatherBenchTable(const GatherBenchReport& report) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-12s %10s %-14s %-10s %11s %11s %9s %9s %10s %10s %10s\n",
                "scene", "triangles", "samples", "method", "us/pt vis", "us/pt +lkp", "r/p vis",
                "r/p +lkp", "nodes", "polygons", "written");
  out += line;
  for (size_t i = 0; i + 1 < report.rows.size(); i += 2) {
    const GatherBenchRow& vis = report.rows[i];
    const GatherBenchRow& lkp = report.rows[i + 1];
    std::string rv, rl;
    if (vis.method == "rays") {
      rv = ratioText(report.ratio(vis.scene, vis.samples, false));
      rl = ratioText(report.ratio(vis.scene, vis.samples, true));
    }
    std::snprintf(line, sizeof line,
                  "%-12s %10zu %-14s %-10s %11.2f %11.2f %9s %9s %10.1f %10.1f %10.1f\n",
                  vis.scene.c_str(), vis.triangles, vis.samples.c_str(), vis.method.c_str(),
                  vis.usPerPoint, lkp.usPerPoint, rv.c_str(), rl.c_str(), vis.nodesVisited,
                  vis.polygonsProjected, vis.samplesWritten);
    out += line;
  }
  out += "(us per gather point: CPU time of the one timing thread, medians of " +
         std::to_string(report.repetitions) + " interleaved repetitions over " +
         std::to_string(report.points) +
         " points; r/p = rays / projection, > 1: projection faster; nodes, polygons, written: "
         "per-point means of GatherWork)\n\n";
  std::snprintf(line, sizeof line, "%-12s %10s %7s %8s %8s %8s %8s %8s  %s\n", "scene", "triangles",
                "points", "scene s", "embree s", "photon s", "gather s", "timed s", "what");
  out += line;
  for (const GatherBenchScene& s : report.scenes) {
    auto at = [&](const char* stage) {
      for (const auto& [name, seconds] : s.setupSeconds)
        if (name == stage) return seconds;
      return 0.0;
    };
    std::snprintf(line, sizeof line, "%-12s %10zu %7zu %8.2f %8.2f %8.2f %8.2f %8.1f  %s\n",
                  s.name.c_str(), s.triangles, s.points, at("scene"), at("embree"), at("photons"),
                  at("gathers"), s.benchSeconds, s.description.c_str());
    out += line;
  }
  return out;
}

nlohmann::json toJson(const GatherBenchReport& report) {
  nlohmann::json j;
  j["points"] = report.points;
  j["repetitions"] = report.repetitions;
  j["seconds"] = report.seconds;
  j["isa"] = isaName(activeIsa());  // of the projection's and the lookup's kernels
  j["scenes"] = nlohmann::json::array();
  for (const GatherBenchScene& s : report.scenes) {
    nlohmann::json setup = nlohmann::json::object();
    for (const auto& [name, seconds] : s.setupSeconds) setup[name] = seconds;
    j["scenes"].push_back({{"name", s.name},
                           {"description", s.description},
                           {"triangles", s.triangles},
                           {"points", s.points},
                           {"setup_seconds", setup},
                           {"timed_seconds", s.benchSeconds}});
  }
  j["rows"] = nlohmann::json::array();
  j["ratios"] = nlohmann::json::array();
  for (const GatherBenchRow& r : report.rows) {
    j["rows"].push_back({{"scene", r.scene},
                         {"triangles", r.triangles},
                         {"samples", r.samples},
                         {"sample_count", r.sampleCount},
                         {"method", r.method},
                         {"us_per_point", r.usPerPoint},
                         {"wall_us_per_point", r.wallUsPerPoint},
                         {"lookup", r.lookup},
                         {"nodes_visited", r.nodesVisited},
                         {"polygons_projected", r.polygonsProjected},
                         {"samples_written", r.samplesWritten},
                         {"us_per_point_repetitions", r.repetitionsUs}});
    if (r.method == "rays" && !r.lookup)
      j["ratios"].push_back({{"scene", r.scene},
                             {"triangles", r.triangles},
                             {"samples", r.samples},
                             {"visibility", report.ratio(r.scene, r.samples, false)},
                             {"lookup", report.ratio(r.scene, r.samples, true)}});
  }
  return j;
}

}  // namespace gspm
