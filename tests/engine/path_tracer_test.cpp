// The reference path tracer against the furnace (Le / (1 - a)) and for
// thread-count determinism.
#include "engine/path_tracer.hpp"

#include <gtest/gtest.h>

#include "engine/renderer.hpp"
#include "tests/support/test_scenes.hpp"

namespace gspm {
namespace {

RenderResult renderFurnace(const Scene& scene, int spp, int threads) {
  return test::renderPath(scene, {.spp = spp, .maxDepth = 256, .threads = threads, .seed = 5});
}

TEST(PathTracer, FurnaceBoxRadianceIsLeOverOneMinusAlbedo) {
  for (float albedo : {0.5f, 0.8f}) {
    const Scene scene = test::makeFurnaceBox(albedo, 1.0f);
    const RenderResult r = renderFurnace(scene, 64, 0);
    double mean = 0.0;
    for (const Color& c : r.image.pixels) mean += double(c.g);
    mean /= static_cast<double>(r.image.pixels.size());
    const double expected = 1.0 / (1.0 - double(albedo));
    EXPECT_NEAR(mean, expected, 0.01 * expected) << "albedo " << albedo;
  }
}

TEST(PathTracer, SameImageForAnyThreadCount) {
  const Scene scene = test::makeFurnaceBox(0.7f, 1.0f);
  const RenderResult one = renderFurnace(scene, 4, 1);
  const RenderResult two = renderFurnace(scene, 4, 2);
  const RenderResult three = renderFurnace(scene, 4, 3);
  ASSERT_EQ(one.image.pixels.size(), two.image.pixels.size());
  for (size_t i = 0; i < one.image.pixels.size(); ++i) {
    ASSERT_EQ(one.image.pixels[i], two.image.pixels[i]) << "pixel " << i;
    ASSERT_EQ(one.image.pixels[i], three.image.pixels[i]) << "pixel " << i;
  }
}

TEST(PathTracer, CancelledRenderKeepsFinishedTilesOnly) {
  const Scene scene = test::makeFurnaceBox(0.5f, 1.0f);
  EmbreeScene embree(scene, 1);
  LightSampler lights(scene);
  PathTracer pt(scene, embree, lights, 16, DirectLightMode::Light);
  std::atomic<bool> cancel{true};
  RenderOptions opt;
  opt.spp = 1;
  opt.quiet = true;
  opt.cancel = &cancel;
  const RenderResult r = renderImage(Camera(scene, 16, 16), pt, opt);
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(r.tilesDone, 0);
  for (const Color& c : r.image.pixels) EXPECT_EQ(c, Color(0.0f));
}

}  // namespace
}  // namespace gspm
