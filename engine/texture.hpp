// A diffuse albedo texture: linear RGB texels, read through OpenImageIO
// (integer images such as 8-bit PNG and JPEG decoded from sRGB, see
// image_io.hpp), looked up bilinearly and repeated beyond [0, 1].
// uv (0, 0) is the image's bottom-left corner and (1, 1) its top-right: the
// OBJ convention, which Assimp's glTF reader converts to.
#pragma once

#include <string>

#include "engine/film.hpp"
#include "engine/math.hpp"

namespace gspm {

class Texture {
 public:
  // Throws InputError naming `path` if it cannot be read or holds a texel
  // outside [0, 1] (not an albedo).
  static Texture load(const std::string& path);
  Texture(Image image, std::string path);

  Color lookup(const Vec2& uv) const;
  Color mean() const { return mean_; }  // over the texels, for who has no uv
  const std::string& path() const { return path_; }

 private:
  Image image_;
  std::string path_;
  Color mean_{0.0f};
};

}  // namespace gspm
