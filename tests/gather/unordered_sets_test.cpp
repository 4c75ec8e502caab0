// Sets without line order (DESIGN.md 3.3): the projection gather samples them
// through its 2D bin grid. An unordered copy of a dome (same positions and
// weights, no lines) must see what the line-ordered dome sees, and what the
// rays see.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/error.hpp"
#include "gather/gather.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/gradient_space_gather.hpp"
#include "gather/sample_set_factory.hpp"
#include "tests/gather/hit_tally.hpp"
#include "tests/gather/test_scenes.hpp"

namespace gspm {
namespace {

using test::compare;
using test::Tally;

std::shared_ptr<const SampleSet> unorderedCopy(const SampleSet& set) {
  SampleSet::Desc desc;
  desc.name = "unordered copy of " + set.name();
  desc.positions = set.positions();
  desc.weights = set.weights();
  desc.lines = std::nullopt;
  return std::make_shared<const SampleSet>(std::move(desc));
}

class UnorderedSets : public test::CornellBoxSuite<::testing::TestWithParam<int>> {};

TEST_P(UnorderedSets, SameHitsAsTheLinesAndTheRays) {
  const auto ordered = sampleSetFromSpec("geodesic:" + std::to_string(GetParam()));
  const auto unordered = unorderedCopy(*ordered);
  ASSERT_FALSE(unordered->lineOrdered());
  ASSERT_EQ(unordered->window(), ordered->window());
  const GradientSpaceGather<float> lines(scene(), ordered), bins(scene(), unordered);
  const auto rays = makeGather("rays", embree(), unordered);
  const auto binsDouble = makeGather("projection-double", embree(), unordered);
  GatherContext cl, cb, cr, cd;
  Tally vsLines, vsRays, vsDouble;
  for (const GatherPoint& p : randomSurfacePoints(scene(), 300, 7)) {
    const GatherFrame f = GatherFrame::at(p.x, p.n, scene().surfaceOffsetBound(), p.phi);
    lines.gather(f, cl);
    bins.gather(f, cb);
    rays->gather(f, cr);
    binsDouble->gather(f, cd);
    compare(cb.hits, cl.hits, 1e-4, vsLines);  // w summed in another order on horizontal lines
    compare(cb.hits, cr.hits, 1e-3, vsRays);
    compare(cb.hits, cd.hits, 1e-4, vsDouble);
  }
  // The same inside rule as the vertical lines; horizontal-line samples can
  // differ from the line path only at float noise on an edge.
  EXPECT_GE(vsLines.fraction(), 0.99999);
  EXPECT_EQ(vsLines.badHeights, 0u);
  EXPECT_GE(vsRays.fraction(), 0.9999);
  EXPECT_EQ(vsRays.badHeights, 0u);
  EXPECT_GE(vsDouble.fraction(), 0.9999);
  EXPECT_EQ(vsLines.nonFinite + vsRays.nonFinite + vsDouble.nonFinite, 0u);
}

INSTANTIATE_TEST_SUITE_P(Dome, UnorderedSets, ::testing::Values(145, 685, 2113));

TEST(UnorderedSetsScene, EmptySceneAndTinySet) {
  // A set of one sample, and a scene with nothing in it: misses, no crash.
  enableFlushToZero();
  Scene empty;
  empty.finalize();
  const EmbreeScene embree(empty, 1);
  SampleSet::Desc desc;
  desc.name = "one sample";
  desc.positions = {Vec2(0.0f)};
  desc.weights = {float(kPi)};
  const auto one = std::make_shared<const SampleSet>(std::move(desc));
  const auto g = makeGather("projection", embree, one);
  GatherContext ctx;
  g->gather(GatherFrame::at(Vec3(0.0f), Vec3(0, 0, 1), 1e-4f, 0.0f), ctx);
  ASSERT_EQ(ctx.hits.triangle.size(), 1u);
  EXPECT_EQ(ctx.hits.triangle[0], kNoTriangle);
  EXPECT_EQ(ctx.hits.height[0], kInfinity);

  const Scene box = test::cornellBox();
  const EmbreeScene boxEmbree(box, 1);
  const auto inBox = makeGather("projection", boxEmbree, one);
  inBox->gather(GatherFrame::at(Vec3(278, 1, 280), Vec3(0, 1, 0), box.surfaceOffsetBound(), 0.3f),
                ctx);
  ASSERT_EQ(ctx.hits.triangle.size(), 1u);
  EXPECT_NE(ctx.hits.triangle[0],
            kNoTriangle);  // straight up from the floor: the light or the ceiling
}

}  // namespace
}  // namespace gspm
