// The projection gather against the ray gather (same origin, frame and
// directions), float against double, on random Cornell-box points and on the
// extreme cases of DESIGN.md 6.
#include "gather/gather.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/error.hpp"
#include "engine/scene_builder.hpp"
#include "engine/scene_loader.hpp"
#include "gather/gather_comparison.hpp"
#include "gather/gradient_space_gather.hpp"
#include "gather/sample_set_factory.hpp"
#include "tests/gather/hit_tally.hpp"
#include "tests/gather/test_scenes.hpp"

namespace gspm {
namespace {

using test::compare;
using test::Tally;

class CornellGather : public test::CornellBoxSuite<> {
 protected:
  // Both gathers at each frame; returns the tally.
  static Tally run(const std::string& spec, const std::vector<GatherFrame>& frames,
                   const char* a = "projection", const char* b = "rays",
                   double heightTolerance = 1e-3) {
    const auto set = sampleSetFromSpec(spec);
    const auto ga = makeGather(a, embree(), set), gb = makeGather(b, embree(), set);
    GatherContext ca, cb;
    Tally t;
    for (const GatherFrame& f : frames) {
      ga->gather(f, ca);
      gb->gather(f, cb);
      compare(ca.hits, cb.hits, heightTolerance, t);
    }
    return t;
  }
  static std::vector<GatherFrame> randomFrames(size_t count, uint64_t seed) {
    std::vector<GatherFrame> frames;
    for (const GatherPoint& p : randomSurfacePoints(scene(), count, seed))
      frames.push_back(GatherFrame::at(p.x, p.n, scene().surfaceOffsetBound(), p.phi));
    return frames;
  }
  // `rotations` frames at x with normal n, angles evenly spread.
  static std::vector<GatherFrame> spun(const Vec3& x, const Vec3& n, int rotations) {
    std::vector<GatherFrame> frames;
    for (int r = 0; r < rotations; ++r)
      frames.push_back(GatherFrame::at(x, n, scene().surfaceOffsetBound(),
                                       2.0f * kPi * (float(r) + 0.37f) / float(rotations)));
    return frames;
  }
};

TEST_F(CornellGather, ProjectionAgreesWithRaysAtRandomPoints) {
  // (145: one regrouped family of short lines; 365 to 2113: two families of
  // short lines; 8321, lines of up to 65 samples: one run per line;
  // order=bins: the 2D bin grid.)
  for (const char* spec : {"geodesic:145", "geodesic:365", "geodesic:685", "geodesic:2113",
                           "geodesic:8321", "geodesic:145,order=bins"}) {
    const Tally t = run(spec, randomFrames(400, 7));
    EXPECT_GE(t.fraction(), 0.9999)
        << spec << ": " << t.total - t.same << " of " << t.total << " differ";
    EXPECT_EQ(t.badHeights, 0u) << spec;
    EXPECT_EQ(t.nonFinite, 0u) << spec;
  }
}

TEST_F(CornellGather, FloatMatchesDouble) {
  const Tally t =
      run("geodesic:2113", randomFrames(300, 8), "projection", "projection-double", 1e-4);
  EXPECT_GE(t.fraction(), 0.99999) << t.total - t.same << " of " << t.total << " differ";
  EXPECT_EQ(t.badHeights, 0u);
  EXPECT_EQ(t.nonFinite, 0u);
}

TEST_F(CornellGather, ExtremeCasesAgree) {
  const float eps = scene().surfaceOffsetBound();
  const Vec3 up(0, 1, 0), down(0, -1, 0);
  struct Case {
    const char* what;
    Vec3 x, n;
  };
  const Case cases[] = {
      {"floor point touching the (axis-aligned) right wall", Vec3(0, 0, 300), up},
      {"floor point within eps/2 of the right wall", Vec3(0.5f * eps, 0, 300), up},
      {"floor point within 2 eps of the right wall", Vec3(2 * eps, 0, 300), up},
      {"floor point touching the slanted left wall", Vec3(551.2f, 0, 279.6f), up},
      {"floor corner touching two walls", Vec3(0, 0, 559.2f), up},
      {"on the floor's shared diagonal", Vec3(276.4f, 0, 279.6f), up},
      {"on the floor's shared diagonal, at a vertex", Vec3(552.8f, 0, 0), up},
      {"ceiling point on the light's edge (coplanar neighbours)", Vec3(213, 548.8f, 280), down},
      {"ceiling point at a light corner (T-junction)", Vec3(213, 548.8f, 227), down},
      {"floor point touching the short block", Vec3(265, 0, 193), up},
      {"top of the tall block at its edge", Vec3(344, 330, 271.5f), up},
      {"wall point touching the floor", Vec3(0, 0.0f, 200), Vec3(1, 0, 0)},
      {"wall point within eps of the ceiling", Vec3(0, 548.8f - 0.5f * eps, 200), Vec3(1, 0, 0)},
  };
  for (const Case& c : cases)
    for (const char* spec :
         {"geodesic:145", "geodesic:145,order=bins", "geodesic:2113", "geodesic:8321"}) {
      const Tally t = run(spec, spun(c.x, c.n, 64));
      EXPECT_GE(t.fraction(), 0.9999)
          << c.what << " " << spec << ": " << t.total - t.same << " of " << t.total;
      EXPECT_EQ(t.nonFinite, 0u) << c.what;
      const Tally d = run(spec, spun(c.x, c.n, 16), "projection", "projection-double", 1e-3);
      EXPECT_GE(d.fraction(), 0.9999) << c.what << " float vs double " << spec;
    }
}

TEST_F(CornellGather, ClosedBoxLeavesNoHoles) {
  // Close the box: every sample of every gather must hit something, the
  // window's outermost ring included.
  SceneBuilder b(test::cornellBox());
  b.quad(Vec3(552.8f, 0, 0), Vec3(556, 548.8f, 0), Vec3(0, 548.8f, 0), Vec3(0, 0, 0), 0);
  const Scene closed = b.finish();
  EmbreeScene embree(closed, 1);
  const auto set = sampleSetFromSpec("geodesic:2113");
  const auto proj = makeGather("projection", embree, set), rays = makeGather("rays", embree, set);
  GatherContext ctx;
  uint64_t projMisses = 0, rayMisses = 0;
  for (const GatherPoint& p : randomSurfacePoints(closed, 200, 9)) {
    const GatherFrame f = GatherFrame::at(p.x, p.n, closed.surfaceOffsetBound(), p.phi);
    proj->gather(f, ctx);
    for (uint32_t t : ctx.hits.triangle) projMisses += t == kNoTriangle;
    rays->gather(f, ctx);
    for (uint32_t t : ctx.hits.triangle) rayMisses += t == kNoTriangle;
  }
  EXPECT_EQ(projMisses, 0u);
  EXPECT_LE(rayMisses, 2u);  // Embree is not watertight on shared edges
}

TEST_F(CornellGather, DomeIsRegroupedOnlyWhereItAddsFewLines) {
  // At 145 (n = 9) the two families' 17 + 14 lines become 37 vertical ones
  // (at most a quarter more); at 365 (n = 14) 27 + 24 would become 71.
  const GradientSpaceGather<float> small(scene(), sampleSetFromSpec("geodesic:145"));
  EXPECT_EQ(small.lineCount(0), 37);
  EXPECT_EQ(small.lineCount(1), 0);
  const GradientSpaceGather<float> larger(scene(), sampleSetFromSpec("geodesic:365"));
  EXPECT_EQ(larger.lineCount(0), 27);
  EXPECT_EQ(larger.lineCount(1), 24);
}

TEST_F(CornellGather, UnevenLinesGiveTheSameHits) {
  // The same dome with every line marked uneven must see exactly the same:
  // at 8321 (lines of up to 65 samples, too long for spans) each line's run
  // by index arithmetic against the run found by binary search.
  const auto even = sampleSetFromSpec("geodesic:8321");
  SampleSet::Desc desc;
  desc.name = "uneven copy";
  desc.positions = even->positions();
  desc.weights = even->weights();
  desc.lines =
      std::array<LineFamily, 2>{even->lines(LineAxis::Vertical), even->lines(LineAxis::Horizontal)};
  for (auto& fam : *desc.lines)
    for (SampleLine& l : fam.lines) l.step = 0.0f;
  const auto uneven = std::make_shared<const SampleSet>(std::move(desc));
  const GradientSpaceGather<float> a(scene(), even), b(scene(), uneven);
  GatherContext ca, cb;
  Tally t;
  for (const GatherFrame& f : randomFrames(200, 10)) {
    a.gather(f, ca);
    b.gather(f, cb);
    compare(ca.hits, cb.hits, 0.0, t);
  }
  EXPECT_GE(t.fraction(), 0.99999);
  EXPECT_EQ(t.badHeights, 0u);
}

// Issue 14: n = 369 and above, and a = 100, were refused with an internal
// error (the set's own check measured the evenly spaced lines' rounding
// against the result of first + k * step, which cancels to 0 mid-line,
// instead of against its terms). Both gathers take them and agree.
TEST_F(CornellGather, LargeFrequenciesAndShapesWork) {
  const Tally large = run("geodesic:n=369", randomFrames(8, 12));
  EXPECT_GE(large.fraction(), 0.9999);
  EXPECT_EQ(large.badHeights, 0u);
  const Tally wide = run("geodesic:n=26,a=100", randomFrames(100, 13));
  EXPECT_GE(wide.fraction(), 0.999);
}

TEST(Gather, CornellSceneFileAgreement) {
  // The must-show of `gspm compare` on the shipped scene, on fewer points.
  const Scene scene = test::cornellBox();
  const EmbreeScene embree(scene, 1);
  const GatherComparison c = compareGathers(embree, sampleSetFromSpec("geodesic:2113"),
                                            randomSurfacePoints(scene, 2000, 0));
  EXPECT_GE(c.agreement, 0.9999);
  EXPECT_LE(c.emission.p99, 1e-3);
  EXPECT_EQ(c.nonFinite, 0u);
}

TEST(Gather, NamesAndDegenerateScenes) {
  enableFlushToZero();
  Scene empty;
  empty.finalize();
  EmbreeScene embree(empty, 1);
  const auto set = sampleSetFromSpec("geodesic:145");
  EXPECT_THROW(makeGather("raster", embree, set), InputError);
  for (const char* name : {"projection", "rays", "projection-double"}) {
    const auto g = makeGather(name, embree, set);
    EXPECT_EQ(g->name(), name);
    GatherContext ctx;
    g->gather(GatherFrame::at(Vec3(0), Vec3(0, 0, 1), 1e-4f, 0.0f), ctx);
    for (size_t i = 0; i < set->size(); ++i) {
      EXPECT_EQ(ctx.hits.triangle[i], kNoTriangle);
      EXPECT_EQ(ctx.hits.height[i], kInfinity);
    }
  }
  // Zero-area triangles are seen by neither gather.
  Scene slivers;
  slivers.materials.push_back(Material{});
  slivers.addTriangle(Vec3(-1, -1, 1), Vec3(1, 1, 1), Vec3(0, 0, 1), 0, 0);
  slivers.addTriangle(Vec3(-1, -1, 1), Vec3(-1, -1, 1), Vec3(3, 0, 1), 0, 0);
  slivers.finalize();
  EmbreeScene e2(slivers, 1);
  for (const char* name : {"projection", "rays"}) {
    GatherContext ctx;
    makeGather(name, e2, set)->gather(GatherFrame::at(Vec3(0), Vec3(0, 0, 1), 1e-4f, 0.3f), ctx);
    for (uint32_t t : ctx.hits.triangle) EXPECT_EQ(t, kNoTriangle) << name;
  }
}

}  // namespace
}  // namespace gspm
