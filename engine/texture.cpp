// Texture reading and bilinear lookup.
#include "engine/texture.hpp"

#include <cmath>

#include "engine/error.hpp"
#include "engine/image_io.hpp"

namespace gspm {

Texture Texture::load(const std::string& path) {
  Image image;
  try {
    image = readImage(path);
  } catch (const std::exception& e) {
    // readImage's message starts with the path; InputError puts it first again.
    std::string message = e.what();
    if (message.rfind(path + ": ", 0) == 0) message.erase(0, path.size() + 2);
    throw InputError(path, "", "texture: " + message);
  }
  if (image.width <= 0 || image.height <= 0) throw InputError(path, "", "texture has no pixels");
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const float v = image.at(x, y)[c];
        if (!(v >= 0.0f && v <= 1.0f))
          throw InputError(path, "",
                           "texel (" + std::to_string(x) + ", " + std::to_string(y) + ") is " +
                               formatNumber(double(v)) + "; an albedo must be in [0, 1]");
      }
  return Texture(std::move(image), path);
}

Texture::Texture(Image image, std::string path) : image_(std::move(image)), path_(std::move(path)) {
  glm::dvec3 sum(0.0);
  for (const Color& c : image_.pixels) sum += glm::dvec3(c);
  mean_ = Color(sum / double(std::max<size_t>(1, image_.pixels.size())));
}

Color Texture::lookup(const Vec2& uv) const {
  const int w = image_.width, h = image_.height;
  // Texel centres at (i + 1/2) / size; rows counted from the top.
  const float u = std::isfinite(uv.x) ? uv.x - std::floor(uv.x) : 0.0f;
  const float v = std::isfinite(uv.y) ? uv.y - std::floor(uv.y) : 0.0f;
  const float x = u * float(w) - 0.5f, y = (1.0f - v) * float(h) - 0.5f;
  const float fx = std::floor(x), fy = std::floor(y);
  const float tx = x - fx, ty = y - fy;
  const auto wrap = [](int i, int n) { return ((i % n) + n) % n; };
  const int x0 = wrap(int(fx), w), x1 = wrap(int(fx) + 1, w);
  const int y0 = wrap(int(fy), h), y1 = wrap(int(fy) + 1, h);
  return (1.0f - ty) * ((1.0f - tx) * image_.at(x0, y0) + tx * image_.at(x1, y0)) +
         ty * ((1.0f - tx) * image_.at(x0, y1) + tx * image_.at(x1, y1));
}

}  // namespace gspm
