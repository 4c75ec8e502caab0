#include "verify/image_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/error.hpp"

namespace gspm {

namespace {

std::string sizeOf(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

void checkSameSize(const Image& image, const std::string& imageName, const Image& reference,
                   const std::string& referenceName) {
  gspm::checkSameSize({image.width, image.height}, {reference.width, reference.height},
                      {imageName, referenceName});
}

void checkMask(const PixelMask* mask, const Image& reference, const std::string& referenceName) {
  if (mask && (mask->width != reference.width || mask->height != reference.height))
    throw InputError(referenceName, "",
                     "the pixel mask is " + sizeOf(mask->width, mask->height) +
                         " but the image is " + sizeOf(reference.width, reference.height));
}

// Running sums of one ErrorMetrics.
struct Sums {
  size_t pixels = 0;
  double se = 0.0, rel = 0.0, ae = 0.0, mrd = 0.0;
  double maxError = -1.0;
  int maxX = -1, maxY = -1;

  void add(const Color& a, const Color& b, int x, int y) {
    double pixelSe = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double d = static_cast<double>(a[c]) - static_cast<double>(b[c]);
      const double r = static_cast<double>(b[c]);
      pixelSe += d * d;
      rel += d * d / (r * r + kRelMseEpsilon);
      ae += std::abs(d);
    }
    se += pixelSe;
    const double la = luminance(a), lb = luminance(b);
    mrd += std::abs(la - lb) / (std::abs(lb) + 1e-3);
    const double pixelError = std::sqrt(pixelSe / 3.0);
    if (pixelError > maxError) {
      maxError = pixelError;
      maxX = x;
      maxY = y;
    }
    ++pixels;
  }

  ErrorMetrics metrics() const {
    ErrorMetrics m;
    m.pixels = pixels;
    if (pixels == 0) return m;
    const double n = 3.0 * static_cast<double>(pixels);
    m.rmse = std::sqrt(se / n);
    m.relMse = rel / n;
    m.mae = ae / n;
    m.maxError = maxError;
    m.maxErrorX = maxX;
    m.maxErrorY = maxY;
    m.meanRelDiff = mrd / static_cast<double>(pixels);
    return m;
  }
};

}  // namespace

size_t PixelMask::count() const {
  return static_cast<size_t>(std::count(leftOut.begin(), leftOut.end(), uint8_t{1}));
}

void checkFinite(const Image& image, const std::string& name) {
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Color& c = image.at(x, y);
      if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b))
        throw InputError(
            name, "",
            "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is " +
                (std::isnan(c.r) || std::isnan(c.g) || std::isnan(c.b) ? "NaN" : "infinite") +
                " (x from the left, y from the top)");
    }
}

void checkSameSize(std::pair<int, int> image, std::pair<int, int> reference,
                   const ImageNames& names) {
  if (image != reference)
    throw InputError(names.image, "",
                     "is " + sizeOf(image.first, image.second) + " but the reference " +
                         names.reference + " is " + sizeOf(reference.first, reference.second));
}

void checkComparable(const Image& image, const Image& reference, const ImageNames& names) {
  checkSameSize(image, names.image, reference, names.reference);
  checkFinite(image, names.image);
  checkFinite(reference, names.reference);
}

ImageMetrics measureError(const Image& image, const Image& reference, const PixelMask* leaveOut,
                          const ImageNames& names) {
  checkComparable(image, reference, names);
  checkMask(leaveOut, reference, names.reference);
  Sums all, kept;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Color& a = image.at(x, y);
      const Color& b = reference.at(x, y);
      all.add(a, b, x, y);
      if (!leaveOut || !leaveOut->at(x, y)) kept.add(a, b, x, y);
    }
  ImageMetrics m;
  m.full = all.metrics();
  m.masked = kept.metrics();
  m.maskedOutPixels = all.pixels - kept.pixels;
  return m;
}

BiasVariance splitBiasVariance(const std::vector<Image>& runs, const Image& reference,
                               const PixelMask* leaveOut, const std::string& referenceName) {
  if (runs.size() < 2)
    throw std::invalid_argument("the bias/variance split needs at least two runs, got " +
                                std::to_string(runs.size()));
  checkMask(leaveOut, reference, referenceName);
  checkFinite(reference, referenceName);
  for (size_t i = 0; i < runs.size(); ++i) {
    const std::string name = "run " + std::to_string(i);
    checkSameSize(runs[i], name, reference, referenceName);
    checkFinite(runs[i], name);
  }
  const double n = static_cast<double>(runs.size());
  double bias2 = 0.0, variance = 0.0, mse = 0.0;
  size_t pixels = 0;
  for (int y = 0; y < reference.height; ++y)
    for (int x = 0; x < reference.width; ++x) {
      if (leaveOut && leaveOut->at(x, y)) continue;
      ++pixels;
      for (int c = 0; c < 3; ++c) {
        const double r = static_cast<double>(reference.at(x, y)[c]);
        double mean = 0.0;
        for (const Image& run : runs) mean += static_cast<double>(run.at(x, y)[c]);
        mean /= n;
        // Two passes (mean first) so the variance does not lose digits to
        // cancellation when the runs agree closely.
        double squares = 0.0, runSe = 0.0;
        for (const Image& run : runs) {
          const double v = static_cast<double>(run.at(x, y)[c]);
          squares += (v - mean) * (v - mean);
          runSe += (v - r) * (v - r);
        }
        bias2 += (mean - r) * (mean - r);
        variance += squares / (n - 1.0);
        mse += runSe / n;
      }
    }
  BiasVariance s;
  s.runs = static_cast<int>(runs.size());
  s.pixels = pixels;
  if (pixels == 0) return s;
  const double values = 3.0 * static_cast<double>(pixels);
  s.bias2 = bias2 / values;
  s.variance = variance / values;
  s.meanMse = mse / values;
  return s;
}

nlohmann::json toJson(const ErrorMetrics& m) {
  return {{"pixels", m.pixels},
          {"rmse", m.rmse},
          {"rel_mse", m.relMse},
          {"rel_mse_epsilon", kRelMseEpsilon},
          {"mae", m.mae},
          {"max_error", m.maxError},
          {"max_error_x", m.maxErrorX},
          {"max_error_y", m.maxErrorY},
          {"mean_rel_diff", m.meanRelDiff}};
}

nlohmann::json toJson(const ImageMetrics& m) {
  nlohmann::json j = toJson(m.full);
  j["masked"] = toJson(m.masked);
  j["masked_pixels"] = m.maskedOutPixels;
  return j;
}

nlohmann::json toJson(const BiasVariance& s) {
  return {{"runs", s.runs},
          {"pixels", s.pixels},
          {"bias2", s.bias2},
          {"variance", s.variance},
          {"mean_mse", s.meanMse}};
}

}  // namespace gspm
