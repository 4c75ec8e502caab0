#include "verify/difference_image.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "engine/error.hpp"
#include "engine/image_io.hpp"

namespace gspm {

namespace {

// Matplotlib's viridis at 16 evenly spaced points, sRGB 8-bit, bottom to top;
// perceptually uniform and readable in grey and by colour-blind readers.
constexpr std::array<std::array<int, 3>, 16> kViridis = {{{68, 1, 84},
                                                          {72, 26, 108},
                                                          {71, 47, 125},
                                                          {65, 68, 135},
                                                          {57, 86, 140},
                                                          {49, 104, 142},
                                                          {42, 120, 142},
                                                          {35, 136, 142},
                                                          {31, 152, 139},
                                                          {34, 168, 132},
                                                          {53, 183, 121},
                                                          {84, 197, 104},
                                                          {122, 209, 81},
                                                          {165, 219, 54},
                                                          {210, 226, 27},
                                                          {253, 231, 37}}};

float srgbToLinear(float s) {
  return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
}

// t in [0, 1] to a linear colour whose sRGB encoding is the map's,
// interpolated in sRGB between the table's entries.
Color colourMap(double t) {
  const double u = std::clamp(t, 0.0, 1.0) * static_cast<double>(kViridis.size() - 1);
  const size_t i = std::min(static_cast<size_t>(u), kViridis.size() - 2);
  const double f = u - static_cast<double>(i);
  Color c;
  for (int k = 0; k < 3; ++k) {
    const double s = (1.0 - f) * kViridis[i][k] + f * kViridis[i + 1][k];
    c[k] = srgbToLinear(static_cast<float>(s / 255.0));
  }
  return c;
}

// Position of a difference on the bar, 0 at the bottom, 1 at the top.
double scalePosition(double d, const DifferenceImage& out) {
  if (out.scale == DifferenceScale::Linear) return d / out.high;
  if (d <= out.low) return 0.0;
  return std::log10(d / out.low) / std::log10(out.high / out.low);
}

double pixelDifference(const Color& a, const Color& b) {
  double se = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double d = static_cast<double>(a[c]) - static_cast<double>(b[c]);
    se += d * d;
  }
  return std::sqrt(se / 3.0);
}

// The differences the ticks mark: each power of ten on a log scale (every
// other one, and so on, when they would crowd), quarters on a linear one.
std::vector<double> tickValues(const DifferenceImage& out, int barHeight) {
  std::vector<double> ticks;
  if (out.scale == DifferenceScale::Linear) {
    for (int i = 0; i <= 4; ++i) ticks.push_back(out.high * i / 4.0);
    return ticks;
  }
  const int first = static_cast<int>(std::ceil(std::log10(out.low) - 1e-9));
  const int last = static_cast<int>(std::floor(std::log10(out.high) + 1e-9));
  const int decades = std::max(last - first, 1);
  const int step = std::max(1, (decades * 14 + barHeight - 1) / std::max(barHeight, 1));
  for (int e = first; e <= last; e += step) ticks.push_back(std::pow(10.0, e));
  return ticks;
}

std::string label(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1e", v);
  return text;
}

// The bar in the strip right of the picture: a gap, the gradient, ticks on
// its right and (with a font) their values. Returns whether labels were drawn.
bool drawColourBar(DifferenceImage& out, int pictureWidth) {
  Image& img = out.image;
  const int pad = std::min(8, img.height / 4);     // room for the top and bottom labels
  const int top = pad, bottom = img.height - pad;  // the bar's rows [top, bottom)
  const int barHeight = bottom - top;
  const int x0 = pictureWidth + 6, x1 = x0 + 12;  // the gradient's columns
  if (barHeight < 2) return false;
  for (int y = top; y < bottom; ++y) {
    const Color c = colourMap(1.0 - (y - top) / static_cast<double>(barHeight - 1));
    for (int x = x0; x < x1; ++x) img.at(x, y) = c;
  }
  const Color white(1.0f);
  std::vector<std::pair<int, double>> ticks;
  for (double v : tickValues(out, barHeight)) {
    const int y =
        bottom - 1 - static_cast<int>(std::lround(scalePosition(v, out) * (barHeight - 1)));
    ticks.emplace_back(y, v);
    for (int x = x1; x < x1 + 4; ++x) img.at(x, y) = white;
  }
  // Text through OIIO (FreeType) into the image's own floats; the font is
  // Debian's fonts-dejavu-core, found by name on the font path.
  OIIO::ImageBuf buf(OIIO::ImageSpec(img.width, img.height, 3, OIIO::TypeDesc::FLOAT),
                     img.pixels.data());
  const float textColour[3] = {1.0f, 1.0f, 1.0f};
  const int fontSize = 11;
  if (barHeight < 2 * fontSize) return false;
  for (const auto& [y, v] : ticks)
    if (!OIIO::ImageBufAlgo::render_text(buf, x1 + 6, y, label(v), fontSize, "DejaVuSans",
                                         textColour, OIIO::ImageBufAlgo::TextAlignX::Left,
                                         OIIO::ImageBufAlgo::TextAlignY::Center))
      return false;
  return true;
}

}  // namespace

DifferenceImage makeDifferenceImage(const Image& image, const Image& reference,
                                    const DifferenceImageOptions& options,
                                    const ImageNames& names) {
  checkComparable(image, reference, names);
  const int w = image.width, h = image.height;
  std::vector<double> diff(image.pixels.size());
  double largest = 0.0;
  for (size_t i = 0; i < diff.size(); ++i) {
    diff[i] = pixelDifference(image.pixels[i], reference.pixels[i]);
    largest = std::max(largest, diff[i]);
  }
  DifferenceImage out;
  out.scale = options.scale;
  // Identical images: any scale shows them all at the bottom.
  out.high = options.high > 0.0 ? options.high : (largest > 0.0 ? largest : 1.0);
  out.low = options.scale == DifferenceScale::Log
                ? out.high * std::pow(10.0, -std::max(options.decades, 0.1))
                : 0.0;
  out.image = Image(w + kColourBarStrip, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      out.image.at(x, y) = colourMap(scalePosition(diff[static_cast<size_t>(y) * w + x], out));
  out.labelled = drawColourBar(out, w);
  return out;
}

void writeDifferencePng(const std::string& path, const DifferenceImage& difference) {
  writePng(path, difference.image,
           {{"quantity", "per-pixel RMS over RGB of |image - reference|, viridis"},
            {"scale", difference.scale == DifferenceScale::Log ? "log" : "linear"},
            {"scale_low", formatNumber(difference.low)},
            {"scale_high", formatNumber(difference.high)}});
}

}  // namespace gspm
