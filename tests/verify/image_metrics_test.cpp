// The error metrics on images whose differences are known: a constant
// offset, one bad pixel, a mask, non-finite pixels and mismatched sizes; the
// bias/variance split and its identity on synthetic runs.
#include "verify/image_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "engine/error.hpp"

namespace gspm {
namespace {

Image constant(int w, int h, float v) {
  Image img(w, h);
  for (Color& c : img.pixels) c = Color(v);
  return img;
}

// The message of the InputError `fn` throws ("" if it throws none).
template <typename Fn>
std::string inputErrorOf(Fn&& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ImageMetrics, ConstantOffsetGivesRmseAndMaeOfTheOffsetExactly) {
  // 0.5 + 0.25 is exact in float, so every difference is exactly 0.25.
  const Image ref = constant(16, 8, 0.5f), img = constant(16, 8, 0.75f);
  const ImageMetrics m = measureError(img, ref);
  EXPECT_EQ(m.full.pixels, 128u);
  EXPECT_EQ(m.full.rmse, 0.25);
  EXPECT_EQ(m.full.mae, 0.25);
  EXPECT_EQ(m.full.maxError, 0.25);
  EXPECT_EQ(m.full.maxErrorX, 0) << "ties: the first pixel";
  EXPECT_EQ(m.full.maxErrorY, 0);
  const double relMse = 0.0625 / (0.25 + kRelMseEpsilon);
  EXPECT_NEAR(m.full.relMse, relMse, 1e-14 * relMse) << "(a sum of 384 terms)";
  EXPECT_NEAR(m.full.meanRelDiff, 0.25 / (0.5 + 1e-3), 1e-6);
  EXPECT_EQ(m.maskedOutPixels, 0u);
  EXPECT_EQ(m.masked.rmse, m.full.rmse) << "no mask: masked scores every pixel";
}

TEST(ImageMetrics, NegativeOffsetScoresTheSameAsPositive) {
  const Image ref = constant(4, 4, 0.5f);
  const ImageMetrics up = measureError(constant(4, 4, 0.75f), ref);
  const ImageMetrics down = measureError(constant(4, 4, 0.25f), ref);
  EXPECT_EQ(up.full.rmse, down.full.rmse);
  EXPECT_EQ(up.full.relMse, down.full.relMse);
}

TEST(ImageMetrics, RelativeMseWeighsDarkReferencePixelsMore) {
  Image ref = constant(2, 1, 1.0f), img = constant(2, 1, 1.0f);
  ref.at(1, 0) = Color(0.0f);
  img.at(0, 0) = Color(1.5f);  // 0.5 off a bright pixel
  img.at(1, 0) = Color(0.5f);  // 0.5 off a black pixel
  const ImageMetrics m = measureError(img, ref);
  const double expected = (0.25 / (1.0 + kRelMseEpsilon) + 0.25 / kRelMseEpsilon) / 2.0;
  EXPECT_DOUBLE_EQ(m.full.relMse, expected);
}

TEST(ImageMetrics, OneBadPixelGivesItsErrorAndPlace) {
  const int w = 20, h = 10;
  const Image ref = constant(w, h, 0.5f);
  Image img = ref;
  const float d = -2.0f;
  img.at(7, 3) += Color(d);
  const ImageMetrics m = measureError(img, ref);
  EXPECT_DOUBLE_EQ(m.full.maxError, 2.0);
  EXPECT_EQ(m.full.maxErrorX, 7);
  EXPECT_EQ(m.full.maxErrorY, 3);
  EXPECT_DOUBLE_EQ(m.full.rmse, 2.0 / std::sqrt(double(w * h)));
  EXPECT_DOUBLE_EQ(m.full.mae, 2.0 / double(w * h));
}

TEST(ImageMetrics, PixelErrorIsTheRmsOverChannels) {
  const Image ref = constant(3, 3, 0.0f);
  Image img = ref;
  // (0, 0) is larger by mean |d| and by luminance, (2, 1) by RMS.
  img.at(0, 0) = Color(1.5f, 1.5f, 1.5f);
  img.at(2, 1) = Color(3.0f, 0.0f, 0.0f);
  const ImageMetrics m = measureError(img, ref);
  EXPECT_DOUBLE_EQ(m.full.maxError, std::sqrt(3.0));
  EXPECT_EQ(m.full.maxErrorX, 2);
  EXPECT_EQ(m.full.maxErrorY, 1);
}

TEST(ImageMetrics, MaskLeavesTheBadPixelOut) {
  const Image ref = constant(8, 8, 0.5f);
  Image img = ref;
  img.at(5, 6) = Color(10.0f);
  img.at(1, 1) = Color(0.75f);
  PixelMask mask(8, 8);
  mask.leftOut[6 * 8 + 5] = 1;
  const ImageMetrics m = measureError(img, ref, &mask);
  EXPECT_EQ(m.maskedOutPixels, 1u);
  EXPECT_EQ(m.masked.pixels, 63u);
  EXPECT_EQ(m.full.maxErrorX, 5);
  EXPECT_EQ(m.masked.maxErrorX, 1);
  EXPECT_EQ(m.masked.maxErrorY, 1);
  EXPECT_DOUBLE_EQ(m.masked.maxError, 0.25);
  EXPECT_DOUBLE_EQ(m.masked.rmse, 0.25 / std::sqrt(63.0));
  EXPECT_GT(m.full.rmse, 10.0 * m.masked.rmse);
}

TEST(ImageMetrics, NaNPixelIsAnErrorNamingTheImageAndPixel) {
  const Image ref = constant(8, 4, 0.5f);
  Image img = ref;
  img.at(6, 2).g = std::numeric_limits<float>::quiet_NaN();
  const std::string e = inputErrorOf([&] { measureError(img, ref, nullptr, {"a.exr", "b.exr"}); });
  EXPECT_NE(e.find("a.exr"), std::string::npos) << e;
  EXPECT_NE(e.find("(6, 2)"), std::string::npos) << e;
  EXPECT_NE(e.find("NaN"), std::string::npos) << e;
}

TEST(ImageMetrics, InfiniteReferencePixelIsAnErrorNamingTheReference) {
  Image ref = constant(8, 4, 0.5f);
  const Image img = ref;
  ref.at(0, 3).b = -std::numeric_limits<float>::infinity();
  const std::string e = inputErrorOf([&] { measureError(img, ref, nullptr, {"a.exr", "b.exr"}); });
  EXPECT_EQ(e.rfind("b.exr", 0), 0u) << e;
  EXPECT_NE(e.find("(0, 3)"), std::string::npos) << e;
  EXPECT_NE(e.find("infinite"), std::string::npos) << e;
}

TEST(ImageMetrics, SizesDifferIsAnErrorNamingBothSizes) {
  const std::string e = inputErrorOf([&] {
    measureError(constant(8, 4, 0.5f), constant(8, 5, 0.5f), nullptr, {"a.exr", "b.exr"});
  });
  for (const char* part : {"a.exr", "8x4", "b.exr", "8x5"})
    EXPECT_NE(e.find(part), std::string::npos) << part << " in: " << e;
}

TEST(ImageMetrics, MaskOfAnotherSizeIsAnError) {
  const PixelMask mask(4, 4);
  EXPECT_THROW(measureError(constant(8, 4, 0.5f), constant(8, 4, 0.5f), &mask), InputError);
}

TEST(ImageMetrics, JsonHasTheSnakeCaseKeys) {
  const nlohmann::json j = toJson(measureError(constant(2, 2, 1.0f), constant(2, 2, 0.5f)));
  for (const char* key : {"rmse", "rel_mse", "rel_mse_epsilon", "mae", "max_error", "max_error_x",
                          "max_error_y", "mean_rel_diff", "pixels", "masked", "masked_pixels"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["rel_mse_epsilon"], kRelMseEpsilon);
  EXPECT_EQ(j["rmse"], 0.5);
  EXPECT_TRUE(j["masked"].contains("max_error_y"));
}

// Two runs at +b+s and +b-s around the reference: every term is known
// exactly (all values exact in float).
TEST(BiasVariance, SymmetricRunsSplitIntoKnownBiasAndVariance) {
  const double b = 0.25, s = 0.125;
  const Image ref = constant(6, 5, 0.5f);
  const std::vector<Image> runs = {constant(6, 5, float(0.5 + b + s)),
                                   constant(6, 5, float(0.5 + b - s))};
  const BiasVariance split = splitBiasVariance(runs, ref);
  EXPECT_EQ(split.runs, 2);
  EXPECT_EQ(split.pixels, 30u);
  EXPECT_DOUBLE_EQ(split.bias2, b * b);
  EXPECT_DOUBLE_EQ(split.variance, 2.0 * s * s);  // unbiased: divides by n - 1 = 1
  EXPECT_DOUBLE_EQ(split.meanMse, b * b + s * s);
}

TEST(BiasVariance, MeanMseIsBiasSquaredPlusScaledVariance) {
  std::mt19937 gen(7);
  std::normal_distribution<float> noise(0.0f, 0.2f);
  std::uniform_real_distribution<float> value(0.0f, 2.0f);
  const int w = 24, h = 16, n = 5;
  Image ref(w, h);
  for (Color& c : ref.pixels) c = Color(value(gen), value(gen), value(gen));
  std::vector<Image> runs(n, ref);
  for (Image& run : runs)
    for (Color& c : run.pixels) c += Color(0.05f) + Color(noise(gen), noise(gen), noise(gen));
  const BiasVariance split = splitBiasVariance(runs, ref);
  // The mean of the runs' own MSEs, each from measureError.
  double mse = 0.0;
  for (const Image& run : runs) mse += std::pow(measureError(run, ref).full.rmse, 2) / n;
  EXPECT_NEAR(split.meanMse, mse, 1e-12 * mse);
  EXPECT_NEAR(split.meanMse, split.bias2 + split.variance * (n - 1) / n, 1e-12 * split.meanMse);
  // The constructed bias and noise show up where they were put; bias2 also
  // holds the noise left in the mean of n runs, variance / n.
  EXPECT_NEAR(split.variance, 0.04, 0.004);
  EXPECT_NEAR(split.bias2, 0.05 * 0.05 + 0.04 / n, 0.001);
  EXPECT_NEAR(split.bias2 - split.variance / n, 0.05 * 0.05, 0.001);
}

TEST(BiasVariance, MaskLeavesPixelsOut) {
  const Image ref = constant(4, 4, 0.5f);
  std::vector<Image> runs = {ref, ref, ref};
  runs[1].at(2, 2) = Color(5.0f);
  PixelMask mask(4, 4);
  mask.leftOut[2 * 4 + 2] = 1;
  const BiasVariance split = splitBiasVariance(runs, ref, &mask);
  EXPECT_EQ(split.pixels, 15u);
  EXPECT_EQ(split.bias2, 0.0);
  EXPECT_EQ(split.variance, 0.0);
  EXPECT_GT(splitBiasVariance(runs, ref).variance, 0.0);
}

TEST(BiasVariance, NeedsTwoRunsOfTheReferenceSize) {
  const Image ref = constant(4, 4, 0.5f);
  EXPECT_THROW(splitBiasVariance({ref}, ref), std::invalid_argument);
  const std::string e = inputErrorOf([&] {
    splitBiasVariance({ref, constant(4, 3, 0.5f)}, ref, nullptr, "r.exr");
  });
  EXPECT_NE(e.find("run 1"), std::string::npos) << e;
  EXPECT_NE(e.find("4x3"), std::string::npos) << e;
}

}  // namespace
}  // namespace gspm
