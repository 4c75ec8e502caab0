#include "verify/stability_suite.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <span>

#include "engine/camera.hpp"
#include "engine/embree_scene.hpp"
#include "engine/error.hpp"
#include "engine/light_sampler.hpp"
#include "engine/renderer.hpp"
#include "engine/scene_loader.hpp"
#include "gather/gather.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/hit_radiance.hpp"
#include "gather/lambert.hpp"
#include "gather/sample_set_factory.hpp"
#include "photon/photon_gather_radiance.hpp"
#include "photon/photon_integrator.hpp"
#include "photon/render_settings_table.hpp"

namespace gspm {

bool StabilityReport::allOk() const {
  return std::all_of(rows.begin(), rows.end(), [](const StabilityRow& r) { return r.ok; });
}

namespace {

// ---- the double-precision reference: every sample direction against every
// triangle, Moller-Trumbore in double, two-sided, closest t > 0 ----

constexpr double kFat = 1e-12;

void referenceGather(const Scene& scene, const SampleSet& set, const GatherFrame& frame,
                     GatherHits& hits) {
  const size_t n = set.size();
  hits.triangle.assign(n, kNoTriangle);
  hits.height.assign(n, kInfinity);
  const glm::dvec3 o(frame.origin), t(frame.frame.t), b(frame.frame.b), nn(frame.frame.n);
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  std::vector<glm::dvec3> dirs(n);
  for (size_t i = 0; i < n; ++i)
    dirs[i] = double(set.positions()[i].x) * t + double(set.positions()[i].y) * b + nn;
  for (uint32_t tri = 0; tri < scene.triangleCount(); ++tri) {
    const glm::dvec3 v0(scene.vertex(tri, 0)), v1(scene.vertex(tri, 1)), v2(scene.vertex(tri, 2));
    const glm::dvec3 e1 = v1 - v0, e2 = v2 - v0, s = o - v0;
    for (size_t i = 0; i < n; ++i) {
      const glm::dvec3 p = glm::cross(dirs[i], e2);
      const double det = glm::dot(e1, p);
      if (det == 0.0 || !std::isfinite(det)) continue;
      const double inv = 1.0 / det;
      // Barycentrics with a 1e-12 margin: Moller-Trumbore is not watertight,
      // and a direction through a shared edge must not slip between both.
      const double u = glm::dot(s, p) * inv;
      if (!(u >= -kFat && u <= 1.0 + kFat)) continue;
      const glm::dvec3 q = glm::cross(s, e1);
      const double v = glm::dot(dirs[i], q) * inv;
      if (!(v >= -kFat && u + v <= 1.0 + kFat)) continue;
      const double h = glm::dot(e2, q) * inv;
      if (h > 0.0 && h < best[i]) {
        best[i] = h;
        hits.triangle[i] = tri;
        hits.height[i] = float(h);
      }
    }
  }
}

bool finite(const Color& c) {
  return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
}

// Worst channel of |a - b| / max(|a|, |b|); 0 when both are 0.
double relDiff(const Color& a, const Color& b) {
  double worst = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double x = a[c], y = b[c];
    const double scale = std::max(std::abs(x), std::abs(y));
    if (scale > 0.0) worst = std::max(worst, std::abs(x - y) / scale);
  }
  return worst;
}

uint64_t nonFiniteHits(const GatherHits& h) {
  uint64_t bad = 0;
  for (size_t i = 0; i < h.triangle.size(); ++i)
    if (h.triangle[i] != kNoTriangle && !(std::isfinite(h.height[i]) && h.height[i] > 0.0f)) ++bad;
  return bad;
}

void summarise(std::vector<double> d, StabilityRow& row) {
  const RelativeDifference r = gspm::summarise(std::move(d));
  row.meanRelErr = r.mean;
  row.maxRelErr = r.max;
  row.p99RelErr = r.p99;
}

// What one method produced at every point of a case.
struct MethodRun {
  std::string name;
  std::vector<Color> irradiance;              // per point
  std::vector<std::vector<uint32_t>> hitIds;  // per point, per sample
  uint64_t nonFinite = 0;
};

double agreementOf(const MethodRun& a, const MethodRun& b) {
  uint64_t same = 0, total = 0;
  for (size_t p = 0; p < a.hitIds.size(); ++p)
    for (size_t s = 0; s < a.hitIds[p].size(); ++s) {
      same += a.hitIds[p][s] == b.hitIds[p][s];
      ++total;
    }
  return total ? double(same) / double(total) : 1.0;
}

StabilityRow compareRuns(const std::string& caseName, const MethodRun& a, const MethodRun& b) {
  StabilityRow row;
  row.caseName = caseName;
  row.method = a.name + " vs " + b.name;
  std::vector<double> d;
  for (size_t p = 0; p < a.irradiance.size(); ++p)
    d.push_back(relDiff(a.irradiance[p], b.irradiance[p]));
  summarise(std::move(d), row);
  row.agreement = agreementOf(a, b);
  row.nonFinite = a.nonFinite + b.nonFinite;
  return row;
}

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

// Emission seen directly plus light reflected once at the hit: what a
// single-bounce final gather collects, for the scaled Cornell boxes.
class EmissionPlusDirect final : public HitRadiance {
 public:
  EmissionPlusDirect(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights)
      : emission_(scene), direct_(embree, lights) {}
  Color radiance(uint32_t triangle, const Vec3& point, const Vec3& towardOrigin,
                 Rng& rng) const override {
    return emission_.radiance(triangle, point, towardOrigin, rng) +
           direct_.radiance(triangle, point, towardOrigin, rng);
  }

 private:
  EmissionOnlyRadiance emission_;
  DirectLightRadiance direct_;
};

class Suite {
 public:
  Suite(const StabilitySuiteOptions& options, std::set<std::string> references)
      : opt_(options),
        samples_(sampleSetFromSpec(options.samples)),
        references_(std::move(references)) {}

  void run(const StabilityCase& c, std::vector<StabilityRow>& rows) {
    try {
      switch (c.kind) {
        case StabilityCaseKind::Gather:
          gatherCase(c, rows);
          break;
        case StabilityCaseKind::Photon:
          photonCase(c, rows);
          break;
        case StabilityCaseKind::BadInput:
          badInputCase(c, rows);
          break;
      }
    } catch (const std::exception& e) {
      StabilityRow row;
      row.caseName = c.name;
      row.method = "(case)";
      row.ok = false;
      row.note = std::string("threw: ") + e.what();
      rows.push_back(row);
    }
  }

 private:
  struct SameImageRuns {  // per method name, at the original case's points
    std::map<std::string, MethodRun> runs;
  };

  MethodRun runMethod(const std::string& name, const Gather* g, const StabilityCase& c,
                      const std::vector<GatherFrame>& frames, const HitRadiance& radiance) {
    MethodRun r;
    r.name = name;
    GatherContext ctx;
    const SampleSet& set = *samples_;
    for (size_t p = 0; p < frames.size(); ++p) {
      // An origin that is not finite (an eps that overflowed) poisons everything after it.
      r.nonFinite += !isFinite(frames[p].origin);
      if (g)
        g->gather(frames[p], ctx);
      else
        referenceGather(c.scene, set, frames[p], ctx.hits);
      r.nonFinite += nonFiniteHits(ctx.hits);
      // The same stream for every method, so only visibility differs.
      Rng rng(opt_.cases.seed, RngDomain::GatherPoints, p);
      const Color e = radiance.irradiance(frames[p], set, ctx, rng);
      r.nonFinite += !finite(e);
      r.irradiance.push_back(e);
      r.hitIds.push_back(ctx.hits.triangle);
    }
    return r;
  }

  std::vector<GatherFrame> framesOf(const StabilityCase& c) const {
    std::vector<GatherFrame> frames;
    for (const GatherPoint& p : c.points)
      frames.push_back(GatherFrame::at(p.x, p.n, gatherOffset(c.scene, p), p.phi));
    return frames;
  }

  void gatherCase(const StabilityCase& c, std::vector<StabilityRow>& rows) {
    enableFlushToZero();
    const StabilityThresholds& th = opt_.thresholds;
    EmbreeScene embree(c.scene, 1);
    const auto projection = makeGather("projection", embree, samples_);
    const auto projectionDouble = makeGather("projection-double", embree, samples_);
    const auto rays = makeGather("rays", embree, samples_);
    const EmissionOnlyRadiance emission(c.scene);
    const std::vector<GatherFrame> frames = framesOf(c);

    const MethodRun pf = runMethod("projection", projection.get(), c, frames, emission);
    const MethodRun pd =
        runMethod("projection-double", projectionDouble.get(), c, frames, emission);
    const MethodRun ry = runMethod("rays", rays.get(), c, frames, emission);
    const MethodRun ref = runMethod("reference", nullptr, c, frames, emission);
    const std::string edge = c.onEdge ? "on an edge by design: " + c.edgeNote : "";

    StabilityRow fd = compareRuns(c.name, pf, pd);
    fd.ok = fd.nonFinite == 0 && fd.maxRelErr <= th.floatVsDouble;
    rows.push_back(fd);

    StabilityRow pr = compareRuns(c.name, pf, ry);
    pr.ok = pr.nonFinite == 0;
    if (pr.agreement < th.agreement) {
      if (c.onEdge)
        pr.note = edge;
      else
        pr.ok = false;
    }
    rows.push_back(pr);

    // Against the exact-visibility dome: which of the two is right where they differ.
    for (const MethodRun* m : {&pf, &ry}) {
      StabilityRow r = compareRuns(c.name, *m, ref);
      r.ok = r.nonFinite == 0;
      r.note = "informational";
      rows.push_back(r);
    }

    if (c.analytic) {
      std::vector<Color> exact;
      for (const GatherFrame& f : frames)
        exact.push_back(unoccludedEmitterIrradiance(c.scene, f.origin, f.frame.n));
      // The reference row is the dome's quadrature error itself.
      for (const MethodRun* m : {&pf, &pd, &ry, &ref}) {
        StabilityRow r;
        r.caseName = c.name;
        r.method = m->name + " vs analytic";
        r.nonFinite = m->nonFinite;
        std::vector<double> d;
        size_t beyond = 0;
        double worstExcess = 0.0;
        for (size_t p = 0; p < frames.size(); ++p) {
          d.push_back(relDiff(m->irradiance[p], exact[p]));
          double excess = 0.0;
          for (int ch = 0; ch < 3; ++ch) {
            const double e = exact[p][ch];
            const double quad = std::abs(double(ref.irradiance[p][ch]) - e);
            const double err = std::abs(double(m->irradiance[p][ch]) - e);
            const double scale =
                std::max({std::abs(e), std::abs(double(m->irradiance[p][ch])), 1e-300});
            excess = std::max(excess, (err - quad) / scale);
          }
          worstExcess = std::max(worstExcess, excess);
          beyond += excess > th.analyticSlack;
        }
        summarise(std::move(d), r);
        r.agreement = m == &ref ? 1.0 : agreementOf(*m, ref);
        r.ok = r.nonFinite == 0 && beyond == 0;
        if (m == &ref)
          r.note = "the dome's quadrature error (exact visibility)";
        else if (beyond)
          r.note = std::to_string(beyond) + " points beyond the quadrature error (worst by " +
                   fmt("%.3g", worstExcess) + ")";
        rows.push_back(r);
      }
    }

    // The same image as the original: what the gathers see of the light
    // (emission), and what a single-bounce final gather collects (emission
    // plus direct light reflected at the hits, one shadow ray per hit).
    if (c.sameAs.empty() && !references_.count(c.name)) return;
    LightSampler lights(c.scene);
    const EmissionPlusDirect lit(c.scene, embree, lights);
    std::map<std::string, MethodRun> runs;
    for (const Gather* g : {projection.get(), rays.get()}) {
      const std::string name(g->name());
      runs[name + " (emission)"] = runMethod(name + " (emission)", g, c, frames, emission);
      runs[name + " (emission + direct)"] =
          runMethod(name + " (emission + direct)", g, c, frames, lit);
    }
    if (c.sameAs.empty()) {
      sameImage_[c.name] = std::move(runs);
      return;
    }
    const auto original = sameImage_.find(c.sameAs);
    GSPM_CHECK(original != sameImage_.end());
    for (auto& [name, run] : runs) {
      MethodRun base = original->second.at(name);
      base.name = c.sameAs;
      StabilityRow r = compareRuns(c.name, run, base);
      r.ok = r.nonFinite == 0 && r.meanRelErr <= th.sameImage;
      r.note =
          "mean " + fmt("%.3g", r.meanRelErr) + " (<= " + fmt("%.0e", th.sameImage) + " required)";
      rows.push_back(r);
    }
  }

  void photonCase(const StabilityCase& c, std::vector<StabilityRow>& rows) {
    EmbreeScene embree(c.scene, 1);
    LightSampler lights(c.scene);
    PhotonIntegrator integrator(c.scene, embree, lights, c.photon, /*quiet=*/true);
    RenderStats stats;
    runWithThreads(2, [&] { integrator.prepare(stats); });
    enableFlushToZero();
    const std::string stored =
        "stored " + std::to_string(integrator.globalMap().size()) + " photons";

    std::unique_ptr<HitRadiance> radiance;
    if (!integrator.radianceLookup().empty())
      radiance = std::make_unique<PhotonMapRadiance>(integrator.radianceLookup());
    else
      radiance = std::make_unique<EmissionOnlyRadiance>(c.scene);
    const std::vector<GatherFrame> frames = framesOf(c);
    const auto projection = makeGather("projection", embree, samples_);
    const auto rays = makeGather("rays", embree, samples_);
    MethodRun pf = runMethod("projection", projection.get(), c, frames, *radiance);
    MethodRun ry = runMethod("rays", rays.get(), c, frames, *radiance);
    const std::string what =
        integrator.radianceLookup().empty() ? " (emission: no photon lookup)" : " (photon Lo)";
    pf.name += what;
    ry.name += what;
    StabilityRow r = compareRuns(c.name, pf, ry);
    r.ok = r.nonFinite == 0 && r.agreement >= opt_.thresholds.agreement;
    r.note = stored;
    rows.push_back(r);

    // A tiny image through the integrator: every pixel finite.
    const Camera camera(c.scene);
    RenderOptions ro;
    ro.spp = c.photon.spp;
    ro.threads = 2;
    ro.quiet = true;
    const RenderResult image = renderImage(camera, integrator, ro);
    StabilityRow ir;
    ir.caseName = c.name;
    ir.method =
        "photon image " + std::to_string(camera.width()) + "x" + std::to_string(camera.height());
    for (const Color& px : image.image.pixels)
      ir.nonFinite += !finite(px) || px.r < 0.0f || px.g < 0.0f || px.b < 0.0f;
    ir.ok = ir.nonFinite == 0;
    ir.note = stored;
    rows.push_back(ir);
  }

  void badInputCase(const StabilityCase& c, std::vector<StabilityRow>& rows) {
    StabilityRow r;
    r.caseName = c.name;
    r.method = "loader";
    r.ok = false;
    const std::string path = opt_.cases.scenesDir + "/" + c.badFile;
    try {
      loadScene(path, renderSettingDescriptions());
      r.note = "accepted: " + path;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      r.note = msg;
      r.ok = msg.find(c.expectedError) != std::string::npos && msg.find('\n') == std::string::npos;
    }
    rows.push_back(r);
  }

  const StabilitySuiteOptions& opt_;
  std::shared_ptr<const SampleSet> samples_;
  std::set<std::string> references_;  // cases that others must match (sameAs)
  std::map<std::string, std::map<std::string, MethodRun>> sameImage_;
};

}  // namespace

StabilityReport runStabilitySuite(const StabilitySuiteOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  StabilityReport report;
  report.samples = sampleSetFromSpec(options.samples)->name();
  const std::vector<StabilityCase> cases = stabilityCases(options.cases);
  for (const std::string& name : options.only)
    if (std::none_of(cases.begin(), cases.end(),
                     [&](const StabilityCase& c) { return c.name == name; })) {
      std::string list;
      for (const StabilityCase& c : cases) list += (list.empty() ? "" : ", ") + c.name;
      throw InputError("--case", "", "unknown case '" + name + "' (the cases: " + list + ")");
    }
  std::set<std::string> references;
  for (const StabilityCase& c : cases)
    if (!c.sameAs.empty()) references.insert(c.sameAs);
  Suite suite(options, references);
  auto wanted = [&](const StabilityCase& c) {
    if (options.only.empty()) return true;
    // A transformed copy needs its original to have run.
    for (const std::string& name : options.only)
      if (c.name == name) return true;
    for (const StabilityCase& other : cases)
      if (!other.sameAs.empty() && other.sameAs == c.name &&
          std::find(options.only.begin(), options.only.end(), other.name) != options.only.end())
        return true;
    return false;
  };
  for (const StabilityCase& c : cases)
    if (wanted(c)) suite.run(c, report.rows);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

nlohmann::json toJson(const StabilityReport& report) {
  nlohmann::json rows = nlohmann::json::array();
  for (const StabilityRow& r : report.rows)
    rows.push_back({{"case", r.caseName},
                    {"method", r.method},
                    {"max_rel_err", r.maxRelErr},
                    {"p99_rel_err", r.p99RelErr},
                    {"mean_rel_err", r.meanRelErr},
                    {"agreement", r.agreement},
                    {"nonfinite", r.nonFinite},
                    {"ok", r.ok},
                    {"note", r.note}});
  return {{"samples", report.samples},
          {"seconds", report.seconds},
          {"ok", report.allOk()},
          {"rows", rows}};
}

std::string formatStabilityTable(const StabilityReport& report) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-24s %-44s %10s %10s %11s %9s  %s\n", "case", "method",
                "max_rel", "p99_rel", "agreement", "nonfinite", "verdict");
  out += line;
  for (const StabilityRow& r : report.rows) {
    std::snprintf(line, sizeof line, "%-24s %-44s %10.3g %10.3g %11.7f %9llu  %s%s%s\n",
                  r.caseName.c_str(), r.method.c_str(), r.maxRelErr, r.p99RelErr, r.agreement,
                  static_cast<unsigned long long>(r.nonFinite), r.ok ? "ok" : "FAIL",
                  r.note.empty() ? "" : "  ", r.note.c_str());
    out += line;
  }
  return out;
}

}  // namespace gspm
