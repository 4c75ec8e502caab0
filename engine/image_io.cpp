#include "engine/image_io.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace gspm {

std::string temporaryPathFor(const std::string& path) {
  // Same directory (rename must not cross file systems), same extension (OIIO
  // picks the format by it), hidden, and unique per process.
  const std::filesystem::path p(path);
  // (Appended piece by piece: GCC 12 warns falsely, -Wrestrict, on a chain
  // of operator+ that starts from a literal.)
  std::string name = ".";
  name += p.stem().string();
  name += ".tmp";
  name += std::to_string(::getpid());
  name += p.extension().string();
  return (p.parent_path() / name).string();
}

namespace {

void writeWithOiio(const std::string& path, const OIIO::ImageSpec& spec, const void* data,
                   OIIO::TypeDesc type) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw std::runtime_error(path + ": cannot create image writer: " + OIIO::geterror());
  if (!out->open(path, spec)) throw std::runtime_error(path + ": " + out->geterror());
  if (!out->write_image(type, data)) throw std::runtime_error(path + ": " + out->geterror());
  if (!out->close()) throw std::runtime_error(path + ": " + out->geterror());
}

// The sRGB transfer function's inverse, for values in [0, 1].
float fromSrgb(float s) {
  return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
}

uint8_t toSrgb8(float linear) {
  const float c = std::clamp(std::isfinite(linear) ? linear : 0.0f, 0.0f, 1.0f);
  const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return static_cast<uint8_t>(std::lround(s * 255.0f));
}

}  // namespace

void writeExr(const std::string& path, const Image& image, const ImageMetadata& metadata) {
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"R", "G", "B"};
  spec.attribute("compression", "zip");
  for (const auto& [key, value] : metadata) spec.attribute("gspm:" + key, value);
  writeAtomically(path, [&](const std::string& tmp) {
    writeWithOiio(tmp, spec, image.pixels.data(), OIIO::TypeDesc::FLOAT);
  });
}

void writePng(const std::string& path, const Image& image, const ImageMetadata& metadata) {
  std::vector<uint8_t> bytes(image.pixels.size() * 3);
  for (size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) bytes[3 * i + c] = toSrgb8(image.pixels[i][c]);
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
  for (const auto& [key, value] : metadata) spec.attribute("gspm:" + key, value);
  writeAtomically(path, [&](const std::string& tmp) {
    writeWithOiio(tmp, spec, bytes.data(), OIIO::TypeDesc::UINT8);
  });
}

std::pair<std::string, std::string> writeExrAndPng(const std::string& path, const Image& image,
                                                   const ImageMetadata& metadata) {
  std::filesystem::path p(path);
  const std::string ext = p.extension().string();
  std::filesystem::path stem = (ext == ".exr" || ext == ".png") ? p.replace_extension("") : p;
  const std::string exr = stem.string() + ".exr", png = stem.string() + ".png";
  writeExr(exr, image, metadata);
  writePng(png, image);
  return {exr, png};
}

Image readImage(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error(path + ": cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  Image image(spec.width, spec.height);
  std::vector<float> data(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data()))
    throw std::runtime_error(path + ": " + in->geterror());
  // Integer images (PNG, JPEG, 8- or 16-bit TIFF) hold sRGB-encoded values,
  // as writePng writes them, unless they say they are linear; floats (EXR,
  // HDR) are linear. Scoring an sRGB PNG as linear would count its encoding
  // as error.
  const std::string space = spec.get_string_attribute("oiio:ColorSpace");
  const bool srgb = !spec.format.is_floating_point() && space != "Linear" && space != "linear";
  for (size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float v = data[i * spec.nchannels + std::min(c, spec.nchannels - 1)];
      image.pixels[i][c] = srgb ? fromSrgb(v) : v;
    }
  return image;
}

void writeTextAtomically(const std::string& path, const std::string& text) {
  writeAtomically(path, [&](const std::string& tmp) {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw std::runtime_error(path + ": cannot open for writing");
    f << text;
    f.close();
    if (!f) throw std::runtime_error(path + ": write failed");
  });
}

}  // namespace gspm
