// The plan of photon passes: what runs for which scene and settings, and why.
#include "photon/pass_plan.hpp"

#include <gtest/gtest.h>

#include "tests/support/test_scenes.hpp"

namespace gspm {
namespace {

TEST(PassPlan, NoSpecularSurfaceNoCausticMap) {
  GatherSettings gather;
  gather.method = GatherMethod::None;
  const PassPlan plan = planPhotonPasses(test::cornellRoom(false), {}, gather);
  EXPECT_TRUE(plan.globalPhotons.run);
  EXPECT_FALSE(plan.causticPhotons.run);
  EXPECT_NE(plan.causticPhotons.why.find("no specular"), std::string::npos);
  EXPECT_FALSE(plan.irradiancePrecompute.run);
  EXPECT_NE(plan.irradiancePrecompute.why.find("--gather none"), std::string::npos);
}

TEST(PassPlan, GlassOrMirrorGetsCausticMap) {
  const PassPlan plan = planPhotonPasses(test::cornellRoom(true), {}, {});
  EXPECT_TRUE(plan.globalPhotons.run);
  EXPECT_TRUE(plan.causticPhotons.run);
  EXPECT_TRUE(plan.irradiancePrecompute.run);  // default gather: projection
}

TEST(PassPlan, IndirectNoneAndSingleBounceRunNoPhotonPass) {
  for (const char* mode : {"none", "single-bounce"}) {
    PhotonRenderSettings photon;
    photon.indirect = *enumFromName<IndirectMode>(mode);
    const PassPlan plan = planPhotonPasses(test::cornellRoom(true), photon, {});
    EXPECT_FALSE(plan.globalPhotons.run) << mode;
    EXPECT_FALSE(plan.causticPhotons.run) << mode;
    EXPECT_FALSE(plan.irradiancePrecompute.run) << mode;
    EXPECT_NE(plan.globalPhotons.why.find(mode), std::string::npos) << plan.globalPhotons.why;
  }
}

TEST(PassPlan, ZeroPhotonCountsAreSkippedWithReasons) {
  PhotonRenderSettings photon;
  photon.photons = 0;
  photon.causticPhotons = 0;
  const PassPlan plan = planPhotonPasses(test::cornellRoom(true), photon, {});
  EXPECT_FALSE(plan.globalPhotons.run);
  EXPECT_EQ(plan.globalPhotons.why, "--photons 0");
  EXPECT_FALSE(plan.causticPhotons.run);
  EXPECT_EQ(plan.causticPhotons.why, "--caustic-photons 0");
}

TEST(PassPlan, RecordsEveryPassInStats) {
  RenderStats stats;
  recordPlan(planPhotonPasses(test::cornellRoom(false), {}, {}), stats, true);
  ASSERT_EQ(stats.passes().size(), 4u);  // global, caustic, irradiance precompute, final gather
  EXPECT_EQ(stats.passes()[1].name, "photon_caustic");
  EXPECT_FALSE(stats.passes()[1].ran);
  EXPECT_FALSE(stats.passes()[1].why.empty());
  EXPECT_EQ(stats.passes()[3].name, "final_gather");
}

}  // namespace
}  // namespace gspm
