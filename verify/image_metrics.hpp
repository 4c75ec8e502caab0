// Error of a render against a reference image: the one implementation behind
// `gspm diff`, `gspm render --reference` and the sweeps. Every mean is over
// pixels and the three channels unless it says otherwise.
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "engine/film.hpp"

namespace gspm {

// The epsilon of relative MSE, (a-b)^2 / (b^2 + eps): keeps black reference
// pixels from dividing by zero; 1e-2 means errors in pixels darker than about
// 0.1 count as absolute rather than relative.
inline constexpr double kRelMseEpsilon = 1e-2;

// Pixels to leave out of a score (true = left out), row-major like Image.
struct PixelMask {
  int width = 0, height = 0;
  std::vector<uint8_t> leftOut;

  PixelMask() = default;
  PixelMask(int w, int h) : width(w), height(h), leftOut(static_cast<size_t>(w) * h, 0) {}
  bool at(int x, int y) const { return leftOut[static_cast<size_t>(y) * width + x] != 0; }
  size_t count() const;
};

// The scores over one set of pixels.
struct ErrorMetrics {
  size_t pixels = 0;    // pixels scored
  double rmse = 0.0;    // sqrt(mean (a-b)^2)
  double relMse = 0.0;  // mean (a-b)^2 / (b^2 + kRelMseEpsilon)
  double mae = 0.0;     // mean |a-b|
  // Largest per-pixel error, the RMS of (a-b) over the pixel's channels, and
  // where it is (x, y; -1 when no pixel was scored; the first such pixel in
  // row-major order on ties).
  double maxError = 0.0;
  int maxErrorX = -1, maxErrorY = -1;
  // mean over pixels of |La-Lb| / (|Lb| + 1e-3), L = luminance: the score
  // `gspm render --reference` reported first (its "mean_rel_diff").
  double meanRelDiff = 0.0;
};

struct ImageMetrics {
  ErrorMetrics full;           // every pixel
  ErrorMetrics masked;         // the pixels the mask keeps (all of them without a mask)
  size_t maskedOutPixels = 0;  // pixels the mask leaves out
};

// Names for the messages of the checks below: file names, or "image" and
// "reference" when the images were never files.
struct ImageNames {
  std::string image = "image";
  std::string reference = "reference";
};

// Throws InputError naming `name` and the first pixel (x, y) that holds a
// NaN or an infinity.
void checkFinite(const Image& image, const std::string& name);

// Throws InputError when the sizes (width, height) differ, naming both files
// and sizes: for sizes read from image headers, before decoding.
void checkSameSize(std::pair<int, int> image, std::pair<int, int> reference,
                   const ImageNames& names);

// Throws InputError when the sizes differ (naming both files and sizes) or a
// pixel of either image is not finite: what measureError checks first.
void checkComparable(const Image& image, const Image& reference, const ImageNames& names = {});

// `image` against `reference`. Throws InputError when the sizes differ
// (naming both sizes), when a pixel of either is not finite (naming the image
// and the pixel), or when `leaveOut` is not of their size.
ImageMetrics measureError(const Image& image, const Image& reference,
                          const PixelMask* leaveOut = nullptr, const ImageNames& names = {});

// The JSON of `gspm diff --json` and of `render --stats` "error": the full
// image's scores at the top ("rmse", "rel_mse", "rel_mse_epsilon", "mae",
// "max_error", "max_error_x", "max_error_y", "mean_rel_diff", "pixels"), the
// same keys under "masked", and "masked_pixels" (the pixels left out).
nlohmann::json toJson(const ErrorMetrics& m);
nlohmann::json toJson(const ImageMetrics& m);

// The error of several runs of one setting (different seeds) split into the
// part averaging more runs cannot remove and the part it can. Per pixel and
// channel, with the runs' mean m and the reference r:
//   bias2    = mean (m - r)^2
//   variance = mean s^2, s^2 = sum_i (x_i - m)^2 / (n - 1) (unbiased)
//   meanMse  = mean over runs of each run's mean (x_i - r)^2
// and exactly (up to rounding) meanMse = bias2 + variance * (n - 1) / n.
// bias2 still holds the noise of the mean of n runs, about variance / n:
// bias2 - variance / n estimates the true squared bias without it.
struct BiasVariance {
  int runs = 0;
  size_t pixels = 0;  // pixels scored (those `leaveOut` keeps)
  double bias2 = 0.0;
  double variance = 0.0;
  double meanMse = 0.0;
};

// Needs at least two runs (std::invalid_argument otherwise); size and
// finiteness are checked as in measureError, the runs named "run 0", "run 1"…
BiasVariance splitBiasVariance(const std::vector<Image>& runs, const Image& reference,
                               const PixelMask* leaveOut = nullptr,
                               const std::string& referenceName = "reference");
// {"runs", "pixels", "bias2", "variance", "mean_mse"}
nlohmann::json toJson(const BiasVariance& s);

}  // namespace gspm
