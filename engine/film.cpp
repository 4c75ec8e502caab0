#include "engine/film.hpp"

#include <cmath>

#include "engine/error.hpp"

namespace gspm {

ImageError compareImages(const Image& image, const Image& reference) {
  GSPM_CHECK(image.width == reference.width && image.height == reference.height);
  ImageError e;
  const size_t n = image.pixels.size();
  if (n == 0) return e;
  double se = 0.0, rel = 0.0, mrd = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Color& a = image.pixels[i];
    const Color& b = reference.pixels[i];
    for (int c = 0; c < 3; ++c) {
      const double d = static_cast<double>(a[c]) - static_cast<double>(b[c]);
      se += d * d;
      const double r = static_cast<double>(b[c]);
      rel += d * d / (r * r + 1e-2);
    }
    const double la = luminance(a), lb = luminance(b);
    mrd += std::abs(la - lb) / (std::abs(lb) + 1e-3);
  }
  e.rmse = std::sqrt(se / (3.0 * static_cast<double>(n)));
  e.relMse = rel / (3.0 * static_cast<double>(n));
  e.meanRelDiff = mrd / static_cast<double>(n);
  return e;
}

}  // namespace gspm
