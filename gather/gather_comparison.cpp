#include "gather/gather_comparison.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/triangle_sampler.hpp"
#include "gather/gather.hpp"

namespace gspm {

std::vector<GatherPoint> randomSurfacePoints(const Scene& scene, size_t count, uint64_t seed) {
  const auto surfaces = TriangleSampler<double>::byArea(
      scene, [&](uint32_t t) { return scene.materialOf(t).isDiffuse(); });
  std::vector<GatherPoint> points;
  if (surfaces.empty()) return points;
  points.reserve(count);
  for (size_t i = 0; i < count; ++i) {
    Rng rng(seed, RngDomain::GatherPoints, i);
    const uint32_t tri = surfaces.triangle(surfaces.pick(rng.uniformDouble()));
    const float r1 = rng.uniform(), r2 = rng.uniform();
    const Barycentrics b = uniformTriangleBarycentrics(r1, r2);
    GatherPoint p;
    p.x = scene.pointOn(tri, b.b0, b.b2);
    p.n = scene.faceNormal[tri];
    p.phi = 2.0f * kPi * rng.uniform();
    p.triangle = tri;
    points.push_back(p);
  }
  return points;
}

namespace {

double relativeDifference(const Color& a, const Color& b) {
  double worst = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double scale = std::max(std::abs(double(a[c])), std::abs(double(b[c])));
    if (scale > 0.0) worst = std::max(worst, std::abs(double(a[c]) - double(b[c])) / scale);
  }
  return worst;
}

bool finite(const Color& c) {
  return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
}

template <typename Body>
double microsecondsPerPoint(size_t points, Body&& body) {
  const auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < points; ++i) body(i);
  const auto end = std::chrono::steady_clock::now();
  return points ? std::chrono::duration<double, std::micro>(end - start).count() / double(points)
                : 0.0;
}

}  // namespace

RelativeDifference summarise(std::vector<double> d) {
  RelativeDifference r;
  if (d.empty()) return r;
  double sum = 0.0;
  for (double x : d) sum += x;
  r.mean = sum / double(d.size());
  std::sort(d.begin(), d.end());
  r.max = d.back();
  r.p99 = d[size_t(std::ceil(0.99 * double(d.size()))) - 1];
  return r;
}

GatherComparison compareGathers(const EmbreeScene& embree, std::shared_ptr<const SampleSet> samples,
                                const std::vector<GatherPoint>& points,
                                const GatherComparisonOptions& options) {
  enableFlushToZero();
  const Scene& scene = embree.scene();
  const auto projection = makeGather("projection", embree, samples);
  const auto rays = makeGather("rays", embree, samples);
  const EmissionOnlyRadiance emission(scene);
  const HitRadiance& radiance = options.radiance ? *options.radiance : emission;
  const SampleSet& set = *samples;

  GatherComparison out;
  out.scene = scene.sourcePath;
  out.triangles = scene.triangleCount();
  out.samples = set.name();
  out.points = points.size();

  std::vector<GatherFrame> frames;
  frames.reserve(points.size());
  for (const GatherPoint& p : points)
    frames.push_back(GatherFrame::at(p.x, p.n, gatherOffset(scene, p), p.phi));

  // Comparison pass.
  GatherContext pc, rc;
  std::vector<double> emissionDiff, radianceDiff;
  emissionDiff.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    projection->gather(frames[i], pc);
    rays->gather(frames[i], rc);
    out.work.nodesVisited += pc.work.nodesVisited;
    out.work.polygonsProjected += pc.work.polygonsProjected;
    out.work.samplesWritten += pc.work.samplesWritten;
    for (size_t s = 0; s < set.size(); ++s) {
      out.samplesDiffering += pc.hits.triangle[s] != rc.hits.triangle[s];
      for (const GatherContext* c : {&pc, &rc})
        if (c->hits.triangle[s] != kNoTriangle && !std::isfinite(c->hits.height[s]))
          ++out.nonFinite;
    }
    out.samplesCompared += set.size();
    Rng unused(options.seed, RngDomain::GatherPoints, i);
    const Color ep = emission.irradiance(frames[i], set, pc, unused);
    const Color er = emission.irradiance(frames[i], set, rc, unused);
    out.nonFinite += !finite(ep) + !finite(er);
    emissionDiff.push_back(relativeDifference(ep, er));
    if (options.radiance) {
      // The same random numbers for both, so only visibility differs.
      Rng rp(options.seed + 1, RngDomain::GatherPoints, i),
          rr(options.seed + 1, RngDomain::GatherPoints, i);
      const Color lp = radiance.irradiance(frames[i], set, pc, rp);
      const Color lr = radiance.irradiance(frames[i], set, rc, rr);
      out.nonFinite += !finite(lp) + !finite(lr);
      radianceDiff.push_back(relativeDifference(lp, lr));
    }
  }
  out.agreement =
      out.samplesCompared ? 1.0 - double(out.samplesDiffering) / double(out.samplesCompared) : 1.0;
  out.emission = summarise(std::move(emissionDiff));
  if (options.radiance) out.radiance = summarise(std::move(radianceDiff));

  // Timed passes, one method at a time on this thread.
  out.usProjection =
      microsecondsPerPoint(points.size(), [&](size_t i) { projection->gather(frames[i], pc); });
  out.usRays = microsecondsPerPoint(points.size(), [&](size_t i) { rays->gather(frames[i], rc); });
  Color sink(0.0f);
  auto withRadiance = [&](const Gather& g, GatherContext& ctx) {
    return microsecondsPerPoint(points.size(), [&](size_t i) {
      Rng rng(options.seed + 1, RngDomain::GatherPoints, i);
      g.gather(frames[i], ctx);
      sink += radiance.irradiance(frames[i], set, ctx, rng);
    });
  };
  out.usProjectionWithRadiance = withRadiance(*projection, pc);
  out.usRaysWithRadiance = withRadiance(*rays, rc);
  out.nonFinite += !finite(sink);
  return out;
}

nlohmann::json toJson(const GatherComparison& c) {
  auto diff = [](const RelativeDifference& d) {
    return nlohmann::json{{"mean", d.mean}, {"max", d.max}, {"p99", d.p99}};
  };
  nlohmann::json j;
  j["scene"] = c.scene;
  j["samples"] = c.samples;
  j["points"] = c.points;
  j["triangles"] = c.triangles;
  j["agreement"] = c.agreement;
  j["irradiance_rel_diff"] = diff(c.radiance ? *c.radiance : c.emission);
  j["irradiance_rel_diff_emission_only"] = diff(c.emission);
  j["radiance"] = c.radiance ? "supplied" : "emission-only";
  j["us_per_point"] = {{"projection", c.usProjection}, {"rays", c.usRays}};
  j["speedup"] = c.speedup();
  const double perPoint = c.points ? 1.0 / double(c.points) : 0.0;
  j["projection_work_per_point"] = {
      {"nodes_visited", double(c.work.nodesVisited) * perPoint},
      {"polygons_projected", double(c.work.polygonsProjected) * perPoint},
      {"samples_written", double(c.work.samplesWritten) * perPoint}};
  j["us_per_point_with_radiance"] = {{"projection", c.usProjectionWithRadiance},
                                     {"rays", c.usRaysWithRadiance}};
  j["speedup_with_radiance"] = c.speedupWithRadiance();
  j["samples_compared"] = c.samplesCompared;
  j["samples_differing"] = c.samplesDiffering;
  j["non_finite"] = c.nonFinite;
  return j;
}

}  // namespace gspm
