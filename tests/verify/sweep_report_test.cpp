// The pure parts of gspm sweep on hand-made rows: the Pareto front, the
// recommendation for a budget and for a target error, the CSV's columns and
// the JSON's keys (and a run read back from it), the page's table and links.
#include "verify/sweep_report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace gspm {
namespace {

SweepSetting photon(int64_t n, const std::string& gather,
                    const std::string& samples = "geodesic:145") {
  SweepSetting s;
  s.photons = n;
  s.gather = gather;
  s.samples = samples;
  s.spp = 4;
  return s;
}

SweepSetting path(int spp) {
  SweepSetting s;
  s.integrator = "path";
  s.spp = spp;
  return s;
}

// time, error: a=(1, 0.5) b=(2, 0.3) c=(3, 0.4: beaten by b) d=(4, 0.1)
// e=(2, 0.35: same time as b, worse) f=(5, 0.1: same error as d, slower)
std::vector<SweepPoint> handMade() {
  return {{photon(1000, "projection"), 1.0, 0.5}, {photon(3000, "projection"), 2.0, 0.3},
          {photon(1000, "rays"), 3.0, 0.4},       {photon(10000, "projection"), 4.0, 0.1},
          {photon(3000, "rays"), 2.0, 0.35},      {path(64), 5.0, 0.1}};
}

TEST(ParetoFront, KeepsOnlyUnbeatenPointsSortedByTime) {
  const auto front = paretoFront(handMade());
  EXPECT_EQ(front, (std::vector<size_t>{0, 1, 3}));
}

TEST(ParetoFront, LeavesOutPointsThatAreNotFinite) {
  auto pts = handMade();
  pts[0].error = NAN;
  pts[1].seconds = INFINITY;
  EXPECT_EQ(paretoFront(pts), (std::vector<size_t>{4, 3}));
  EXPECT_TRUE(paretoFront({}).empty());
}

TEST(Recommendation, BudgetTakesTheLowestErrorThatFits) {
  const auto pts = handMade();
  const Recommendation r = recommendForBudget(pts, 3.5, "masked_rmse");
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.point, 1u) << "(3, 0.4) fits too but is off the front; (4, 0.1) is over";
  EXPECT_NE(r.why.find("projection geodesic:145"), std::string::npos) << r.why;
  EXPECT_NE(r.why.find("3000 photons"), std::string::npos) << r.why;
  EXPECT_NE(r.why.find("0.3"), std::string::npos) << r.why;
  EXPECT_NE(r.why.find("over the budget"), std::string::npos) << r.why;
  EXPECT_EQ(recommendForBudget(pts, 100.0, "rmse").point, 3u);
  EXPECT_EQ(recommendForBudget(pts, 1.0, "rmse").point, 0u) << "a budget equal to a time fits";
  const Recommendation none = recommendForBudget(pts, 0.5, "rmse");
  EXPECT_FALSE(none.found);
  EXPECT_NE(none.why.find("no setting fits"), std::string::npos) << none.why;
}

TEST(Recommendation, TargetTakesTheFastestThatMeetsIt) {
  const auto pts = handMade();
  const Recommendation r = recommendForTarget(pts, 0.3, "rmse");
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.point, 1u) << "an error equal to the target meets it";
  EXPECT_NE(r.why.find("misses the target"), std::string::npos) << r.why;
  EXPECT_EQ(recommendForTarget(pts, 0.2, "rmse").point, 3u)
      << "the path tracer's (5, 0.1) meets it too but is slower";
  EXPECT_EQ(recommendForTarget(pts, 0.9, "rmse").point, 0u);
  EXPECT_FALSE(recommendForTarget(pts, 0.05, "rmse").found);
}

TEST(SweepSetting, IdsAreFileSafeAndDistinct) {
  EXPECT_EQ(photon(100000, "projection", "geodesic:n=33").id(),
            "photon-100000-geodesic_n_33-projection-4spp");
  EXPECT_EQ(path(64).id(), "path-64spp");
  EXPECT_NE(photon(1000, "rays").id(), photon(1000, "projection").id());
  EXPECT_EQ(photon(1000, "rays").curve(), "rays geodesic:145");
  EXPECT_EQ(path(1).curve(), "path tracer");
}

SweepReport reportOf() {
  SweepReport r;
  r.scene = "scenes/x.json";
  r.width = 32;
  r.height = 16;
  r.threads = 2;
  r.reference = "ref.exr";
  r.referenceId = "00ff";
  r.referencePng = "reference.png";
  r.metric = "masked_rmse";
  SweepRun ok;
  ok.setting = photon(1000, "projection");
  ok.seed = 7;
  ok.ok = true;
  ok.seconds = {0.1, 0.2, 0.3, 0.4, 0.5, 1.0};
  ok.metrics.full.rmse = 0.25;
  ok.metrics.full.pixels = 512;
  ok.metrics.masked.rmse = 0.125;
  ok.metrics.masked.pixels = 500;
  ok.metrics.maskedOutPixels = 12;
  ok.exr = "runs/" + ok.id() + ".exr";
  ok.png = "runs/" + ok.id() + ".png";
  ok.diffPng = "runs/" + ok.id() + "-diff.png";
  SweepRun bad;
  bad.setting = path(4);
  bad.ok = false;
  bad.error = "disk full, \"really\"";
  r.runs = {ok, bad};
  SweepAggregate agg;
  agg.setting = ok.setting;
  agg.runs = 2;
  agg.meanTotal = 1.5;
  agg.meanMetric = 0.2;
  agg.split = BiasVariance{2, 500, 0.01, 0.02, 0.02};
  r.aggregates = {agg};
  r.points = {{ok.setting, 1.0, 0.125}};
  r.front = {0};
  r.recommendation = recommendForBudget(r.points, 2.0, r.metric);
  r.recommendationAsked = "budget 2 s";
  return r;
}

std::vector<std::string> csvLines(const std::string& csv) {
  std::vector<std::string> lines;
  std::istringstream s(csv);
  for (std::string line; std::getline(s, line);) lines.push_back(line);
  return lines;
}

TEST(SweepCsv, OneLinePerRunAndAggregateWithEveryColumn) {
  const auto lines = csvLines(sweepCsv(reportOf()));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].substr(0, 40), "kind,id,integrator,photons,samples,gathe");
  for (const char* col : {"photon_trace_s", "kd_build_s", "precompute_s", "render_s", "total_s",
                          "rmse", "masked_rmse", "rel_mse", "bias2", "variance"})
    EXPECT_NE(lines[0].find(col), std::string::npos) << col;
  const auto fields = [](const std::string& line) {
    int n = 1;
    bool quoted = false;
    for (char ch : line) {
      if (ch == '"') quoted = !quoted;
      n += !quoted && ch == ',';
    }
    return n;
  };
  for (const auto& line : lines) EXPECT_EQ(fields(line), int(sweepCsvColumns().size())) << line;
  EXPECT_EQ(lines[1].rfind("run,photon-1000-geodesic_145-projection-4spp-seed7,photon,1000,", 0),
            0u)
      << lines[1];
  EXPECT_NE(lines[1].find(",0.1,0.2,0.3,0.4,0.5,1,0.25,"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("\"disk full, \"\"really\"\"\""), std::string::npos) << lines[2];
  EXPECT_EQ(lines[3].substr(0, 10), "aggregate,");
  EXPECT_NE(lines[3].find(",0.01,0.02,0.02"), std::string::npos) << lines[3];
}

TEST(SweepJson, KeysAndARunReadBack) {
  const SweepReport r = reportOf();
  const nlohmann::json j = sweepJson(r);
  for (const char* key : {"scene", "resolution", "threads", "reference", "reference_id", "metric",
                          "runs", "aggregates", "pareto_front", "recommendation"})
    EXPECT_TRUE(j.contains(key)) << key;
  const auto& run = j["runs"][0];
  for (const char* key : {"id", "setting", "seed", "ok", "seconds", "metrics", "files"})
    EXPECT_TRUE(run.contains(key)) << key;
  for (const char* key : {"photon_trace", "kd_build", "precompute", "render", "total"})
    EXPECT_TRUE(run["seconds"].contains(key)) << key;
  EXPECT_EQ(run["metrics"]["masked"]["rmse"], 0.125);
  EXPECT_EQ(j["runs"][1]["ok"], false);
  EXPECT_EQ(j["runs"][1]["error"], "disk full, \"really\"");
  EXPECT_EQ(j["aggregates"][0]["bias_variance"]["bias2"], 0.01);
  EXPECT_EQ(j["aggregates"][0]["mean_masked_rmse"], 0.2);
  EXPECT_EQ(j["recommendation"]["id"], r.runs[0].setting.id());
  EXPECT_EQ(j["recommendation"]["found"], true);

  const SweepRun back = runFromJson(run);
  EXPECT_EQ(back.id(), r.runs[0].id());
  EXPECT_EQ(back.seconds.kdBuild, 0.2);
  EXPECT_EQ(back.metrics.masked.rmse, 0.125);
  EXPECT_EQ(back.metrics.maskedOutPixels, 12u);
  EXPECT_EQ(back.diffPng, r.runs[0].diffPng);
}

TEST(SweepHtml, PlotTableScriptAndLocalImages) {
  const SweepReport r = reportOf();
  const std::string h = sweepHtml(r, "error-vs-time.png");
  EXPECT_NE(h.find("<img src=\"error-vs-time.png\""), std::string::npos);
  EXPECT_NE(h.find("onclick=\"sortBy(0)\""), std::string::npos);
  EXPECT_NE(h.find("function sortBy"), std::string::npos);
  EXPECT_NE(h.find("src=\"" + r.runs[0].png + "\""), std::string::npos);
  EXPECT_NE(h.find("src=\"reference.png\""), std::string::npos);
  EXPECT_NE(h.find("src=\"" + r.runs[0].diffPng + "\""), std::string::npos);
  EXPECT_NE(h.find("disk full, &quot;really&quot;"), std::string::npos) << "escaped";
  EXPECT_EQ(h.find("http"), std::string::npos) << "no network";
}

TEST(SweepMetric, NamesAndValues) {
  ImageMetrics m;
  m.full.rmse = 1;
  m.full.relMse = 2;
  m.masked.mae = 3;
  m.masked.maxError = 4;
  EXPECT_EQ(metricValue(m, "rmse"), 1);
  EXPECT_EQ(metricValue(m, "rel_mse"), 2);
  EXPECT_EQ(metricValue(m, "masked_mae"), 3);
  EXPECT_EQ(metricValue(m, "masked_max_error"), 4);
  EXPECT_THROW(metricValue(m, "psnr"), std::invalid_argument);
  for (const auto& name : sweepMetricNames()) EXPECT_NO_THROW(metricValue(m, name));
}

TEST(ImageId, ChangesWithAPixel) {
  Image a(4, 4);
  Image b = a;
  EXPECT_EQ(imageId(a), imageId(b));
  b.at(3, 2) = Color(1e-6f);
  EXPECT_NE(imageId(a), imageId(b));
  EXPECT_NE(imageId(Image(4, 4)), imageId(Image(2, 8)));
}

}  // namespace
}  // namespace gspm
