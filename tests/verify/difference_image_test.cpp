// The false-colour difference image: where the colours go on each scale, the
// colour bar beside the picture, and the PNG's pixels and metadata as written.
#include "verify/difference_image.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "engine/error.hpp"
#include "engine/image_io.hpp"

namespace gspm {
namespace {

namespace fs = std::filesystem;

Image constant(int w, int h, float v) {
  Image img(w, h);
  for (Color& c : img.pixels) c = Color(v);
  return img;
}

// The PNG's 8-bit value of pixel (x, y), channel c, read back as written.
struct Png {
  int width = 0, height = 0;
  std::vector<uint8_t> bytes;
  OIIO::ImageSpec spec;
  int at(int x, int y, int c) const { return bytes[(size_t(y) * width + x) * 3 + c]; }
};

Png readPng(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error(path + ": " + OIIO::geterror());
  Png p;
  p.spec = in->spec();
  p.width = p.spec.width;
  p.height = p.spec.height;
  p.bytes.resize(size_t(p.width) * p.height * 3);
  in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, p.bytes.data());
  return p;
}

void expectColour(const Png& p, int x, int y, int r, int g, int b, int tolerance = 0) {
  EXPECT_NEAR(p.at(x, y, 0), r, tolerance) << x << ", " << y;
  EXPECT_NEAR(p.at(x, y, 1), g, tolerance) << x << ", " << y;
  EXPECT_NEAR(p.at(x, y, 2), b, tolerance) << x << ", " << y;
}

class DifferenceImageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gspm-diff-image-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(DifferenceImageTest, LogScaleMapsTheDecadesOntoViridis) {
  const int w = 40, h = 64;
  const Image ref = constant(w, h, 0.5f);
  Image img = ref;
  img.at(3, 5) += Color(1.0f);     // the largest: top of the scale, viridis' yellow
  img.at(10, 20) += Color(0.01f);  // two of the four decades down: the middle
  const DifferenceImage d = makeDifferenceImage(img, ref);
  EXPECT_EQ(d.image.width, w + kColourBarStrip);
  EXPECT_EQ(d.image.height, h);
  EXPECT_NEAR(d.high, 1.0, 1e-6);
  EXPECT_NEAR(d.low, 1e-4, 1e-10);
  writeDifferencePng(path("d.png"), d);
  const Png p = readPng(path("d.png"));
  ASSERT_EQ(p.width, w + kColourBarStrip);
  expectColour(p, 3, 5, 253, 231, 37);
  expectColour(p, 0, 0, 68, 1, 84);          // no difference: the bottom, dark purple
  expectColour(p, 10, 20, 33, 144, 140, 2);  // halfway between entries 7 and 8
  EXPECT_EQ(p.spec.get_string_attribute("gspm:scale"), "log");
  EXPECT_NEAR(std::stod(p.spec.get_string_attribute("gspm:scale_high")), 1.0, 1e-6);
  EXPECT_NEAR(std::stod(p.spec.get_string_attribute("gspm:scale_low")), 1e-4, 1e-10);
}

TEST_F(DifferenceImageTest, LinearScaleWithAGivenTop) {
  const Image ref = constant(16, 48, 0.0f);
  Image img = ref;
  img.at(1, 1) = Color(1.0f);  // past the top: clamped to yellow
  img.at(2, 2) = Color(0.0f);
  DifferenceImageOptions opt;
  opt.scale = DifferenceScale::Linear;
  opt.high = 0.5;
  const DifferenceImage d = makeDifferenceImage(img, ref, opt);
  EXPECT_EQ(d.low, 0.0);
  EXPECT_EQ(d.high, 0.5);
  writeDifferencePng(path("l.png"), d);
  const Png p = readPng(path("l.png"));
  expectColour(p, 1, 1, 253, 231, 37);
  expectColour(p, 2, 2, 68, 1, 84);
  EXPECT_EQ(p.spec.get_string_attribute("gspm:scale"), "linear");
}

TEST_F(DifferenceImageTest, ColourBarRunsFromYellowAtTheTopToPurpleAtTheBottomWithLabels) {
  const int w = 32, h = 100;
  Image img = constant(w, h, 0.5f);
  img.at(0, 0) = Color(2.0f);
  const DifferenceImage d = makeDifferenceImage(img, constant(w, h, 0.5f));
  writeDifferencePng(path("bar.png"), d);
  const Png p = readPng(path("bar.png"));
  // The gradient's column: yellow at its top row, purple at its bottom one,
  // the green channel falling all the way down.
  const int bx = w + 10;
  int top = 0, bottom = h - 1;
  while (top < h && p.at(bx, top, 1) == 0) ++top;
  while (bottom > 0 && p.at(bx, bottom, 1) == 0) --bottom;
  ASSERT_LT(top, bottom);
  expectColour(p, bx, top, 253, 231, 37);
  expectColour(p, bx, bottom, 68, 1, 84);
  for (int y = top + 1; y <= bottom; ++y) EXPECT_LE(p.at(bx, y, 1), p.at(bx, y - 1, 1)) << y;
  // White tick marks right of the gradient and, with DejaVu Sans found,
  // white text right of them.
  int tickRows = 0, textPixels = 0;
  for (int y = 0; y < h; ++y) {
    tickRows += p.at(w + 19, y, 0) == 255 && p.at(w + 19, y, 2) == 255;
    for (int x = w + 24; x < w + kColourBarStrip; ++x) textPixels += p.at(x, y, 0) > 128;
  }
  EXPECT_EQ(tickRows, 4) << "one a power of ten from 2e-4 to 2: 1e-3, 1e-2, 1e-1, 1";
  EXPECT_TRUE(d.labelled) << "fonts-dejavu-core (setup.sh) gives the bar its numbers";
  EXPECT_GT(textPixels, 50);
}

TEST_F(DifferenceImageTest, BadInputIsAnInputError) {
  Image img = constant(4, 4, 0.5f);
  EXPECT_THROW(makeDifferenceImage(img, constant(4, 5, 0.5f)), InputError);
  img.at(1, 2).r = std::nanf("");
  EXPECT_THROW(makeDifferenceImage(img, constant(4, 4, 0.5f)), InputError);
}

}  // namespace
}  // namespace gspm
