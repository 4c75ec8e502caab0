// The paper's tables (verify/paper_tables.hpp): Lambert's exact irradiance on
// the Figure 6 scene against numerical integration, and small runs of both
// tables -- complete rows, the JSON keys, projection and rays alike.
#include "verify/paper_tables.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "engine/scene_loader.hpp"
#include "gather/lambert.hpp"
#include "photon/render_settings_table.hpp"

namespace gspm {
namespace {

const std::string kScenes = std::string(GSPM_SOURCE_DIR) + "/scenes";

// E(x) = sum over emitter triangles of L * integral cos(x) cos(y) / r^2 dA,
// by the midpoint rule on a fine grid of each triangle (the integrand is
// smooth away from x, and x is never on an emitter).
double numericalIrradiance(const Scene& scene, const glm::dvec3& x, const glm::dvec3& n,
                           int steps) {
  double e = 0.0;
  for (uint32_t t = 0; t < scene.triangleCount(); ++t) {
    const Material& m = scene.materialOf(t);
    if (!m.isEmissive()) continue;
    const glm::dvec3 a(scene.vertex(t, 0)), b(scene.vertex(t, 1)), c(scene.vertex(t, 2));
    const glm::dvec3 ny(scene.faceNormal[t]);
    const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
    // Midpoints of the steps^2 sub-triangles (the "up" ones and the "down" ones).
    double sum = 0.0;
    const double h = 1.0 / steps;
    auto add = [&](double s, double r) {
      const glm::dvec3 y = a + s * (b - a) + r * (c - a);
      const glm::dvec3 d = y - x;
      const double r2 = glm::dot(d, d);
      const double cx = glm::dot(n, d), cy = -glm::dot(ny, d);
      if (cx > 0.0 && cy > 0.0) sum += cx * cy / (r2 * r2);
    };
    for (int i = 0; i < steps; ++i)
      for (int j = 0; i + j < steps; ++j) {
        add((i + 1.0 / 3) * h, (j + 1.0 / 3) * h);
        if (i + j + 1 < steps) add((i + 2.0 / 3) * h, (j + 2.0 / 3) * h);
      }
    e += double(m.radiance.g) * sum * area / (double(steps) * steps);
  }
  return e;
}

TEST(PaperTables, LambertIrradianceMatchesNumericalIntegration) {
  const Scene scene = loadScene(kScenes + "/paper/figure6.json", renderSettingDescriptions());
  const glm::dvec3 up(0, 1, 0);
  for (const glm::dvec3 x : {glm::dvec3(0, 0, 0), glm::dvec3(0.5, 0, 0.5), glm::dvec3(-1.7, 0, 3.0),
                             glm::dvec3(1.95, 0, -3.9), glm::dvec3(0.3, 0, -0.2)}) {
    const double exact = double(unoccludedEmitterIrradiance(scene, Vec3(x), Vec3(up)).g);
    const double numeric = numericalIrradiance(scene, x, up, 600);
    EXPECT_GT(exact, 0.0);
    EXPECT_NEAR(exact, numeric, 2e-4 * exact) << x.x << " " << x.z;
  }
  // Above the walls and facing up: nothing.
  EXPECT_EQ(unoccludedEmitterIrradiance(scene, Vec3(0, 2, 0), Vec3(0, 1, 0)).g, 0.0f);
}

TEST(PaperTables, Table1RowsCompleteAndTheGathersAgree) {
  PaperTablesOptions o;
  o.scenesDir = kScenes;
  o.table2 = false;
  o.table1Counts = {145, 365};
  o.resolution = 24;
  const PaperTablesReport report = runPaperTables(o);
  EXPECT_EQ(report.table1Points, 24u * 24u);
  ASSERT_EQ(report.rows.size(), 12u);  // 6 schemes x 2 counts
  std::set<std::string> schemes;
  for (const PaperTableRow& r : report.rows) {
    EXPECT_TRUE(std::isfinite(r.stddev) && std::isfinite(r.rmseAnalytic)) << r.set;
    EXPECT_GT(r.rmseAnalytic, 0.0) << r.set;
    EXPECT_LE(r.stddevResidual, r.rmseAnalytic * (1 + 1e-9)) << r.set;
    schemes.insert(r.scheme + "/" + r.weights);
  }
  EXPECT_EQ(schemes.size(), 6u);
  // The exact weights are what the analytic answer rewards.
  auto rmse = [&](const std::string& scheme, const std::string& weights, int count) {
    for (const PaperTableRow& r : report.rows)
      if (r.scheme == scheme && r.weights == weights && r.samples == count) return r.rmseAnalytic;
    return -1.0;
  };
  for (int c : {145, 365}) {
    EXPECT_LT(rmse("geodesic", "exact", c), rmse("geodesic", "plain", c)) << c;
    EXPECT_LT(rmse("sillion-puech", "exact", c), rmse("sillion-puech", "plain", c)) << c;
  }

  // The projection sees what the rays see: the same figures for the ordered sets.
  o.table1Gather = "rays";
  const PaperTablesReport rays = runPaperTables(o);
  ASSERT_EQ(rays.rows.size(), report.rows.size());
  for (size_t i = 0; i < rays.rows.size(); ++i) {
    EXPECT_EQ(rays.rows[i].gather, "rays");
    if (report.rows[i].gather != "projection") continue;
    EXPECT_NEAR(rays.rows[i].rmseAnalytic, report.rows[i].rmseAnalytic,
                0.02 + 1e-3 * report.rows[i].rmseAnalytic)
        << report.rows[i].set;
  }
}

TEST(PaperTables, DomeShapeReachesTheDomeRowsOnly) {
  PaperTablesOptions o;
  o.scenesDir = kScenes;
  o.table2 = false;
  o.table1Counts = {145};
  o.resolution = 12;
  const PaperTablesReport base = runPaperTables(o);
  o.domeShape = 0.85;
  const PaperTablesReport shaped = runPaperTables(o);
  ASSERT_EQ(base.rows.size(), shaped.rows.size());
  for (size_t i = 0; i < base.rows.size(); ++i) {
    const PaperTableRow &b = base.rows[i], &s = shaped.rows[i];
    if (b.scheme == "geodesic") {
      EXPECT_NE(s.set.find("a=0.85"), std::string::npos) << s.set;
      EXPECT_NE(s.rmseAnalytic, b.rmseAnalytic) << s.set;
    } else {
      EXPECT_EQ(s.set, b.set);
      EXPECT_EQ(s.rmseAnalytic, b.rmseAnalytic) << s.set;
    }
  }
}

TEST(PaperTables, Table2AndTheJsonRows) {
  PaperTablesOptions o;
  o.scenesDir = kScenes;
  o.table1Counts = {145};
  o.resolution = 8;
  o.table2Counts = {145};
  o.table2Points = 50;
  o.table2Repeats = 1;
  const PaperTablesReport report = runPaperTables(o);
  size_t table2 = 0;
  for (const PaperTableRow& r : report.rows) {
    if (r.table != 2) continue;
    ++table2;
    EXPECT_GT(r.msPerPoint, 0.0) << r.set << " " << r.gather;
  }
  EXPECT_EQ(table2, 6u);  // poisson, sillion-puech, geodesic x projection, rays
  const nlohmann::json j = toJson(report);
  ASSERT_EQ(j["rows"].size(), report.rows.size());
  for (const auto& row : j["rows"])
    for (const char* key : {"table", "scheme", "weights", "samples", "stddev", "rmse_analytic",
                            "ms_per_point", "gather"})
      EXPECT_TRUE(row.contains(key)) << key;
  const std::string md = formatPaperTablesMarkdown(report);
  EXPECT_NE(md.find("| geodesic | exact |"), std::string::npos) << md;
}

}  // namespace
}  // namespace gspm
