// The projection gather's two sets of kernels (gather/cpu_isa.hpp: x86-64
// and x86-64-v3, chosen at run time) find the same hits: sample by sample on
// the Cornell box and the scale scenes, with culling, for line-ordered sets
// and a set without order. They differ only where the v3 kernels' fused
// multiply-adds round differently: a height by up to 1e-5..1e-4 (relative)
// where the plane's terms cancel (surfaces seen at grazing angles).
#include <gtest/gtest.h>

#include <string>

#include "gather/cpu_isa.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/gradient_space_gather.hpp"
#include "gather/sample_set_factory.hpp"
#include "tests/gather/hit_tally.hpp"
#include "verify/scale_scenes.hpp"

namespace gspm {
namespace {

TEST(Isa, NamesAndTheBaselineAlwaysRuns) {
  EXPECT_EQ(isaName(Isa::X86_64), "x86-64");
  EXPECT_EQ(isaName(Isa::X86_64_V3), "x86-64-v3");
  EXPECT_TRUE(cpuHas(Isa::X86_64));
  // GSPM_ISA=x86-64 (as CI sets it for a second run of the gather tests)
  // is what activeIsa() then says.
  const char* forced = std::getenv("GSPM_ISA");
  if (forced && std::string(forced) == "x86-64") {
    EXPECT_EQ(activeIsa(), Isa::X86_64);
  }
}

class IsaKernels : public ::testing::TestWithParam<const char*> {};

TEST_P(IsaKernels, FindTheSameHits) {
  if (!cpuHas(Isa::X86_64_V3)) GTEST_SKIP() << "this CPU has no AVX2/FMA";
  const ScaleScene s = makeScaleScene(scaleSceneSpec(GetParam()),
                                      std::string(GSPM_SOURCE_DIR) + "/scenes/cornell-box.json");
  std::vector<GatherFrame> frames;
  for (const GatherPoint& p : randomSurfacePoints(s.scene, 100, 5))
    frames.push_back(GatherFrame::at(p.x, p.n, s.scene.surfaceOffsetBound(), p.phi));
  for (const char* spec : {"geodesic:145", "geodesic:2113", "geodesic:145,order=bins"}) {
    const auto set = sampleSetFromSpec(spec);
    GradientSpaceGather<float> base(s.scene, set), v3(s.scene, set);
    base.setIsa(Isa::X86_64);
    v3.setIsa(Isa::X86_64_V3);
    GatherContext a, b;
    test::Tally t;
    for (const GatherFrame& f : frames) {
      base.gather(f, a);
      v3.gather(f, b);
      test::compare(a.hits, b.hits, 1e-4, t);
    }
    EXPECT_GE(t.fraction(), 0.99999) << GetParam() << " " << spec << ": of " << t.total;
    EXPECT_EQ(t.badHeights, 0u) << GetParam() << " " << spec;
    EXPECT_EQ(t.nonFinite, 0u) << GetParam() << " " << spec;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, IsaKernels,
                         ::testing::Values("cornell", "sphere-10k", "sphere-100k", "occlusion"),
                         [](const auto& param) {
                           std::string n = param.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace gspm
