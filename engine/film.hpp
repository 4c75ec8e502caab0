// A linear RGB image: what the renderer fills and the image writers store.
#pragma once

#include <vector>

#include "engine/math.hpp"

namespace gspm {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<Color> pixels;  // row-major, top row first

  Image() = default;
  Image(int w, int h) : width(w), height(h), pixels(static_cast<size_t>(w) * h, Color(0.0f)) {}
  Color& at(int x, int y) { return pixels[static_cast<size_t>(y) * width + x]; }
  const Color& at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
};

// Error of `image` against `reference`: the scores the sweeps and A/B tools report.
struct ImageError {
  double rmse = 0.0;         // root mean square over pixels and channels
  double relMse = 0.0;       // mean of (a-b)^2 / (b^2 + 1e-2), channels averaged
  double meanRelDiff = 0.0;  // mean |a-b| / (|b| + 1e-3) of pixel luminance
};
ImageError compareImages(const Image& image, const Image& reference);

}  // namespace gspm
