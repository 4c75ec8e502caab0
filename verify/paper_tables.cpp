#include "verify/paper_tables.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <span>

#include "engine/camera.hpp"
#include "engine/embree_scene.hpp"
#include "engine/error.hpp"
#include "engine/film.hpp"
#include "engine/image_io.hpp"
#include "engine/scene_loader.hpp"
#include "engine/surface.hpp"
#include "gather/gather.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/hit_radiance.hpp"
#include "gather/lambert.hpp"
#include "gather/sample_set_factory.hpp"
#include "photon/render_settings_table.hpp"

namespace gspm {

namespace {

struct Scheme {
  std::string scheme, weights;
  std::string spec(int count, const PaperTablesOptions& opt) const {
    const std::string n = std::to_string(count);
    if (scheme == "random" || scheme == "poisson")
      return scheme + ":" + n + ",seed=" + std::to_string(opt.seed);
    std::string options = weights == "plain" ? ",weights=plain" : "";
    if (scheme == "geodesic" && opt.domeShape > 0.0) {
      char a[32];
      std::snprintf(a, sizeof a, ",a=%.9g", opt.domeShape);
      options += a;
    }
    return scheme + ":" + n + options;
  }
};

double channelMean(const Color& c) {
  return (double(c.r) + double(c.g) + double(c.b)) / 3.0;
}

// Table 1's gather: rays, or the projection ("auto" too: it takes every
// set; both see the same triangles along the same directions, so E is the
// same).
std::unique_ptr<Gather> gatherFor(const std::string& choice, const EmbreeScene& embree,
                                  const std::shared_ptr<const SampleSet>& set) {
  return makeGather(choice == "rays" ? "rays" : "projection", embree, set);
}

// Intensity as a PNG grey level I / 2 (so that the exact frame is mid-grey
// and errors of either sign up to 255 stay unclipped): writePng applies the
// sRGB curve, so hand it the linear value that the curve maps back to it.
float pngLinear(double intensity) {
  const double s = std::clamp(0.5 * intensity / 255.0, 0.0, 1.0);
  return float(s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4));
}

struct FramePoint {
  GatherFrame frame;
  int pixel;
  double exact;  // I_exact, 0..255
};

void table1(const PaperTablesOptions& opt, PaperTablesReport& report) {
  const Scene scene = loadScene(opt.scenesDir + "/paper/figure6.json", renderSettingDescriptions());
  if (!scene.camera)
    throw InputError(scene.sourcePath, "/camera", "Table 1 needs the scene's camera");
  enableFlushToZero();
  const EmbreeScene embree(scene, 1);
  const int res = opt.resolution;
  const Camera camera(scene, res, res);

  // One gather point per pixel centre that sees a diffuse surface.
  std::vector<FramePoint> points;
  for (int y = 0; y < res; ++y)
    for (int x = 0; x < res; ++x) {
      const Ray ray = camera.generateRay(float(x) + 0.5f, float(y) + 0.5f);
      const RayHit hit = embree.intersect(ray);
      if (!hit.hit()) continue;
      const SurfaceHit s = makeSurfaceHit(scene, ray, hit);
      if (!s.material->isDiffuse()) continue;
      const int pixel = y * res + x;
      Rng rng(opt.seed, RngDomain::GatherPoints, uint64_t(pixel));
      points.push_back({GatherFrame::at(s.p, s.n, s.offset, rng), pixel, 0.0});
    }
  if (points.empty())
    throw InputError(scene.sourcePath, "/camera", "the camera sees no diffuse surface");
  double eMax = 0.0;
  for (FramePoint& p : points) {
    p.exact = channelMean(unoccludedEmitterIrradiance(scene, p.frame.origin, p.frame.frame.n));
    eMax = std::max(eMax, p.exact);
  }
  GSPM_CHECK(eMax > 0.0);
  double exactMean = 0.0, exactSq = 0.0;
  for (FramePoint& p : points) {
    p.exact *= 255.0 / eMax;
    exactMean += p.exact / double(points.size());
  }
  for (const FramePoint& p : points) exactSq += (p.exact - exactMean) * (p.exact - exactMean);
  report.table1Points = points.size();
  report.table1EMax = eMax;
  report.table1ExactStddev = std::sqrt(exactSq / double(points.size()));

  const std::vector<Scheme> schemes = {{"random", "pi/N"},         {"poisson", "pi/N"},
                                       {"sillion-puech", "plain"}, {"sillion-puech", "exact"},
                                       {"geodesic", "plain"},      {"geodesic", "exact"}};
  const EmissionOnlyRadiance emission(scene);
  std::map<std::pair<int, int>, Image> tiles;  // (count, scheme) -> intensities
  GatherContext ctx;
  for (int count : opt.table1Counts)
    for (size_t si = 0; si < schemes.size(); ++si) {
      const Scheme& sc = schemes[si];
      PaperTableRow row;
      row.table = 1;
      row.scheme = sc.scheme;
      row.weights = sc.weights;
      row.samples = count;
      const auto set = sampleSetFromSpec(sc.spec(count, opt));
      row.set = set->name();
      row.actualSamples = int(set->size());
      const auto gather = gatherFor(opt.table1Gather, embree, set);
      row.gather = std::string(gather->name());
      Image image(res, res);
      double sum = 0.0, sumSq = 0.0, resSum = 0.0, resSq = 0.0;
      for (const FramePoint& p : points) {
        gather->gather(p.frame, ctx);
        Rng rng(opt.seed, RngDomain::GatherPoints, uint64_t(p.pixel));  // unused by emission
        const double intensity =
            255.0 * channelMean(emission.irradiance(p.frame, *set, ctx, rng)) / eMax;
        const double r = intensity - p.exact;
        sum += intensity;
        sumSq += intensity * intensity;
        resSum += r;
        resSq += r * r;
        image.pixels[size_t(p.pixel)] = Color(pngLinear(intensity));
      }
      const double n = double(points.size());
      row.stddev = std::sqrt(std::max(0.0, sumSq / n - (sum / n) * (sum / n)));
      row.bias = resSum / n;
      row.rmseAnalytic = std::sqrt(resSq / n);
      row.stddevResidual = std::sqrt(std::max(0.0, resSq / n - row.bias * row.bias));
      report.rows.push_back(row);
      tiles[{count, int(si)}] = std::move(image);
    }

  if (opt.imagesDir.empty()) return;
  std::filesystem::create_directories(opt.imagesDir);
  Image exact(res, res);
  for (const FramePoint& p : points) exact.pixels[size_t(p.pixel)] = Color(pngLinear(p.exact));
  writePng(opt.imagesDir + "/figure6-exact.png", exact);
  // Montage: one row per count; columns exact, then the schemes in table order.
  const int gap = 2, cols = int(schemes.size()) + 1, rows = int(opt.table1Counts.size());
  Image montage(cols * res + (cols - 1) * gap, rows * res + (rows - 1) * gap);
  std::fill(montage.pixels.begin(), montage.pixels.end(), Color(1.0f));
  auto paste = [&](const Image& tile, int col, int rowIndex) {
    for (int y = 0; y < res; ++y)
      for (int x = 0; x < res; ++x)
        montage
            .pixels[size_t((rowIndex * (res + gap) + y) * montage.width + col * (res + gap) + x)] =
            tile.pixels[size_t(y * res + x)];
  };
  for (int r = 0; r < rows; ++r) {
    paste(exact, 0, r);
    for (size_t si = 0; si < schemes.size(); ++si) {
      const auto it = tiles.find({opt.table1Counts[size_t(r)], int(si)});
      if (it == tiles.end()) continue;
      paste(it->second, int(si) + 1, r);
      const Scheme& sc = schemes[si];
      writePng(opt.imagesDir + "/figure6-" + sc.scheme + (sc.weights == "plain" ? "-plain" : "") +
                   "-" + std::to_string(opt.table1Counts[size_t(r)]) + ".png",
               it->second);
    }
  }
  writePng(opt.imagesDir + "/figure6-montage.png", montage);
}

void table2(const PaperTablesOptions& opt, PaperTablesReport& report) {
  const Scene scene =
      loadScene(opt.scenesDir + "/paper/cornell-box.json", renderSettingDescriptions());
  enableFlushToZero();
  const EmbreeScene embree(scene, 1);
  const float eps = scene.surfaceOffsetBound();
  std::vector<GatherFrame> frames;
  for (const GatherPoint& p : randomSurfacePoints(scene, opt.table2Points, opt.seed))
    frames.push_back(GatherFrame::at(p.x, p.n, eps, p.phi));
  GSPM_CHECK(!frames.empty());
  report.table2Points = frames.size();

  const std::vector<Scheme> schemes = {
      {"poisson", "pi/N"}, {"sillion-puech", "exact"}, {"geodesic", "exact"}};
  GatherContext ctx;
  auto timeOnce = [&](const Gather& g) {
    const auto start = std::chrono::steady_clock::now();
    for (const GatherFrame& f : frames) g.gather(f, ctx);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  // Every (scheme, count) is set up first and the timed passes then go
  // round all of them, projection and rays each time, so that every entry
  // sees the same stretches of the (shared, swinging) machine.
  struct Entry {
    const Scheme* scheme;
    int count;
    std::shared_ptr<const SampleSet> set;
    std::unique_ptr<Gather> projection, rays;
    double best[2] = {INFINITY, INFINITY};
  };
  std::vector<Entry> entries;
  for (const Scheme& sc : schemes)
    for (int count : opt.table2Counts) {
      const auto set = sampleSetFromSpec(sc.spec(count, opt));
      Entry e{&sc, count, set, makeGather("projection", embree, set),
              makeGather("rays", embree, set)};
      timeOnce(*e.projection);  // warm up
      timeOnce(*e.rays);
      entries.push_back(std::move(e));
    }
  for (int r = 0; r < std::max(1, opt.table2Repeats); ++r)
    for (Entry& e : entries) {
      e.best[0] = std::min(e.best[0], timeOnce(*e.projection));
      e.best[1] = std::min(e.best[1], timeOnce(*e.rays));
    }
  for (const Entry& e : entries)
    for (int k = 0; k < 2; ++k) {
      PaperTableRow row;
      row.table = 2;
      row.scheme = e.scheme->scheme;
      row.weights = e.scheme->weights;
      row.samples = e.count;
      row.actualSamples = int(e.set->size());
      row.set = e.set->name();
      row.gather = k == 0 ? "projection" : "rays";
      row.msPerPoint = 1e3 * e.best[k] / double(frames.size());
      report.rows.push_back(row);
    }
}

std::string fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

}  // namespace

PaperTablesReport runPaperTables(const PaperTablesOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  PaperTablesReport report;
  if (options.table1) table1(options, report);
  if (options.table2) table2(options, report);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

nlohmann::json toJson(const PaperTablesReport& report) {
  nlohmann::json rows = nlohmann::json::array();
  for (const PaperTableRow& r : report.rows) {
    nlohmann::json j = {{"table", r.table},
                        {"scheme", r.scheme},
                        {"weights", r.weights},
                        {"samples", r.samples},
                        {"actual_samples", r.actualSamples},
                        {"set", r.set},
                        {"gather", r.gather.empty() ? nlohmann::json() : nlohmann::json(r.gather)},
                        {"stddev", nullptr},
                        {"stddev_residual", nullptr},
                        {"rmse_analytic", nullptr},
                        {"bias", nullptr},
                        {"ms_per_point", nullptr}};
    if (r.table == 1) {
      j["stddev"] = r.stddev;
      j["stddev_residual"] = r.stddevResidual;
      j["rmse_analytic"] = r.rmseAnalytic;
      j["bias"] = r.bias;
    }
    if (r.table == 2) j["ms_per_point"] = r.msPerPoint;
    rows.push_back(std::move(j));
  }
  return {{"table1_points", report.table1Points},
          {"table2_points", report.table2Points},
          {"emax", report.table1EMax},
          {"exact_stddev", report.table1ExactStddev},
          {"seconds", report.seconds},
          {"rows", std::move(rows)}};
}

std::string formatPaperTablesMarkdown(const PaperTablesReport& report) {
  std::string out;
  // Rows of one table in first-seen order of (scheme, weights[, gather]), columns by count.
  auto grid = [&](int table, const std::string& title, auto value, bool byGather, int digits) {
    std::vector<int> counts;
    std::vector<std::string> keys;
    std::map<std::string, std::map<int, std::string>> cells;
    std::map<std::string, std::map<int, int>> actual;
    for (const PaperTableRow& r : report.rows) {
      if (r.table != table) continue;
      if (std::find(counts.begin(), counts.end(), r.samples) == counts.end())
        counts.push_back(r.samples);
      const std::string key = r.scheme + " | " + r.weights + (byGather ? " | " + r.gather : "");
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
      cells[key][r.samples] = fixed(value(r), digits);
      actual[key][r.samples] = r.actualSamples;
    }
    if (keys.empty()) return;
    out += "\n" + title + "\n\n| scheme | weights |" + std::string(byGather ? " gather |" : "");
    for (int c : counts) out += " " + std::to_string(c) + " |";
    out += "\n|---|---|" + std::string(byGather ? "---|" : "");
    for (size_t i = 0; i < counts.size(); ++i) out += "---:|";
    out += "\n";
    for (const std::string& key : keys) {
      out += "| " + key + " |";
      for (int c : counts) {
        std::string cell = cells[key].count(c) ? cells[key][c] : "";
        if (actual[key].count(c) && actual[key][c] != c)
          cell += " (" + std::to_string(actual[key][c]) + ")";
        out += " " + cell + " |";
      }
      out += "\n";
    }
  };
  if (report.table1Points) {
    out += "Table 1: Figure 6 scene, " + std::to_string(report.table1Points) +
           " gather points (pixel centres), intensities I = 255 E / Emax with Emax = " +
           fixed(report.table1EMax, 4) +
           " the largest exact irradiance in the frame; the exact image alone has std " +
           fixed(report.table1ExactStddev, 2) +
           ". A count in parentheses is the set's actual size.\n";
    grid(
        1, "Table 1a: standard deviation of the intensities in the frame (the paper's measure)",
        [](const PaperTableRow& r) { return r.stddev; }, false, 2);
    grid(
        1,
        "Table 1b: standard deviation of I - I_exact (the noise, the smooth exact trend removed)",
        [](const PaperTableRow& r) { return r.stddevResidual; }, false, 2);
    grid(
        1, "Table 1c: RMSE of I against the exact intensities (Lambert's formula)",
        [](const PaperTableRow& r) { return r.rmseAnalytic; }, false, 2);
    grid(
        1, "Table 1d: mean of I - I_exact (bias)", [](const PaperTableRow& r) { return r.bias; },
        false, 3);
  }
  if (report.table2Points) {
    out += "\nTable 2: Cornell box, " + std::to_string(report.table2Points) +
           " random surface points, one thread, visibility only, fastest of the timed passes.\n";
    grid(
        2, "Table 2: sampling time per gather point, ms",
        [](const PaperTableRow& r) { return r.msPerPoint; }, true, 4);
  }
  return out;
}

}  // namespace gspm
