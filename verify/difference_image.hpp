// A false-colour picture of where two images differ, with a colour bar, for
// `gspm diff -o` and the sweep's pages: per pixel the RMS over the three
// channels of (image - reference), the quantity ErrorMetrics::maxError is the
// largest of, through the viridis colour map (dark blue = small, yellow = large).
#pragma once

#include <string>

#include "engine/film.hpp"
#include "verify/image_metrics.hpp"

namespace gspm {

enum class DifferenceScale {
  Log,    // log10 of the difference from high * 10^-decades (bottom) to high (top)
  Linear  // the difference from 0 (bottom) to high (top)
};

struct DifferenceImageOptions {
  DifferenceScale scale = DifferenceScale::Log;
  double high = 0.0;     // top of the scale; 0: the largest pixel difference
  double decades = 4.0;  // Log only: how far below `high` the bottom is
};

struct DifferenceImage {
  // The picture (the image's size) with the colour bar in a strip on its
  // right; linear RGB, so writePng stores the colour map's sRGB values.
  Image image;
  DifferenceScale scale = DifferenceScale::Log;
  double low = 0.0, high = 1.0;  // the differences at the bottom and the top of the bar
  bool labelled = false;         // the bar's ticks carry numbers (a font was found)
};

// Sizes and finiteness are checked as in measureError (InputError naming the image).
DifferenceImage makeDifferenceImage(const Image& image, const Image& reference,
                                    const DifferenceImageOptions& options = {},
                                    const ImageNames& names = {});

// The PNG, written atomically, with the scale in its metadata (gspm:scale,
// gspm:scale_low, gspm:scale_high, gspm:quantity) whether or not it is labelled.
void writeDifferencePng(const std::string& path, const DifferenceImage& difference);

// Width in pixels of the colour-bar strip added to the image's right.
inline constexpr int kColourBarStrip = 80;

}  // namespace gspm
