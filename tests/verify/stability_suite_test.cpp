// The stability suite's Must-show properties, one test per case: no NaN or
// Inf anywhere; float and double projection within 1e-4 relative irradiance;
// projection and rays on the same triangle for >= 99.9% of samples (except
// cases built on an edge); analytic cases within the dome's quadrature error;
// the scaled and translated Cornell boxes matching the original; bad input
// rejected with one line.
#include "verify/stability_suite.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace gspm {
namespace {

StabilitySuiteOptions suiteOptions() {
  StabilitySuiteOptions o;
  o.samples = "geodesic:2113";
  o.cases.scenesDir = std::string(GSPM_SOURCE_DIR) + "/scenes";
  o.cases.pointsPerCase = 24;
  return o;
}

std::vector<std::string> caseNames() {
  StabilityCaseOptions o = suiteOptions().cases;
  o.pointsPerCase = 1;
  std::vector<std::string> names;
  for (const StabilityCase& c : stabilityCases(o)) names.push_back(c.name);
  return names;
}

// Every verdict of one case, with the failing rows in the message.
void expectCaseOk(const std::string& name) {
  StabilitySuiteOptions o = suiteOptions();
  o.only = {name};
  const StabilityReport report = runStabilitySuite(o);
  size_t rowsOfCase = 0;
  for (const StabilityRow& r : report.rows) {
    if (r.caseName != name) continue;  // the original a transformed copy is compared with
    ++rowsOfCase;
    EXPECT_EQ(r.nonFinite, 0u) << r.method;
    EXPECT_TRUE(r.ok) << r.method << ": max " << r.maxRelErr << " p99 " << r.p99RelErr << " mean "
                      << r.meanRelErr << " agreement " << r.agreement << " nonfinite "
                      << r.nonFinite << " -- " << r.note;
  }
  EXPECT_GT(rowsOfCase, 0u);
}

class StabilityCaseTest : public ::testing::TestWithParam<std::string> {};

TEST_P(StabilityCaseTest, EveryVerdictOk) {
  expectCaseOk(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Cases, StabilityCaseTest, ::testing::ValuesIn(caseNames()),
                         [](const auto& p) {
                           std::string n = p.param;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

// The table has the rows the issue asks for: each gather case compares float
// with double and projection with rays, analytic cases compare with Lambert.
TEST(StabilitySuite, RowsCoverEveryComparison) {
  StabilitySuiteOptions o = suiteOptions();
  o.cases.pointsPerCase = 2;
  o.only = {"wall-foot", "bad-nan-vertex", "cornell-scale-1e-4"};
  const StabilityReport report = runStabilitySuite(o);
  auto has = [&](const std::string& c, const std::string& m) {
    for (const StabilityRow& r : report.rows)
      if (r.caseName == c && r.method == m) return true;
    return false;
  };
  EXPECT_TRUE(has("wall-foot", "projection vs projection-double"));
  EXPECT_TRUE(has("wall-foot", "projection vs rays"));
  EXPECT_TRUE(has("wall-foot", "projection vs analytic"));
  EXPECT_TRUE(has("wall-foot", "reference vs analytic"));
  EXPECT_TRUE(has("bad-nan-vertex", "loader"));
  EXPECT_TRUE(has("cornell-scale-1e-4", "projection (emission + direct) vs cornell"));
  const nlohmann::json j = toJson(report);
  ASSERT_FALSE(j["rows"].empty());
  for (const char* key :
       {"case", "method", "max_rel_err", "p99_rel_err", "agreement", "nonfinite", "ok"})
    EXPECT_TRUE(j["rows"][0].contains(key)) << key;
}

// Regression tests of the instabilities found (docs/stability.md); the cases
// themselves run above, far-1e30 and cornell-translate-1e6 among them.

// Coordinates of 1e30: Bounds::diagonal() and the magnitude term of
// Scene::surfaceOffsetBound() squared them in float, overflowed to inf, and every
// gather origin became NaN. The scene frame now scales such a scene by a
// power of two into float's comfortable range.
TEST(StabilityRegression, FarGeometryKeepsAFiniteEpsilon) {
  StabilityCaseOptions o = suiteOptions().cases;
  o.pointsPerCase = 1;
  for (const StabilityCase& c : stabilityCases(o))
    if (c.name == "far-1e30") {
      EXPECT_TRUE(std::isfinite(c.scene.surfaceOffsetBound())) << c.scene.surfaceOffsetBound();
      EXPECT_TRUE(std::isfinite(c.scene.size())) << c.scene.size();
      // Scaled down to a diagonal of 2^29..2^30 (issue 14: no longer to 1).
      EXPECT_LT(c.scene.size(), 0x1p30f);
      EXPECT_GT(c.scene.frame.scale, 1e21);
    } else if (c.name == "cornell-translate-1e6") {
      // Moved by 1e6, the box's local coordinates stay within a few box sizes of 0.
      EXPECT_GT(c.scene.frame.origin.x, 0.99e6);
      EXPECT_LT(std::max(std::fabs(c.scene.bounds.lo.x), std::fabs(c.scene.bounds.hi.x)), 3000.0f);
    } else if (c.name == "cornell") {
      EXPECT_TRUE(c.scene.frame.identity());
    }
}

}  // namespace
}  // namespace gspm
