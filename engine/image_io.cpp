#include "engine/image_io.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "engine/setting_ranges.hpp"

namespace gspm {

namespace {

// The image file's bytes, encoded in memory: OIIO's writers do not report a
// failed write to disk (a full disk left a truncated PNG and "wrote"), so the
// bytes go to disk through writeFilesAtomically, which checks every write.
// `path` names the format (by its extension) and the file in errors.
std::vector<unsigned char> encode(const std::string& path, const OIIO::ImageSpec& spec,
                                  const void* data, OIIO::TypeDesc type) {
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput memory(bytes);
  auto out = OIIO::ImageOutput::create(path, &memory);
  if (!out) throw std::runtime_error(path + ": cannot create image writer: " + OIIO::geterror());
  if (!out->open(path, spec)) throw std::runtime_error(path + ": " + out->geterror());
  if (!out->write_image(type, data)) throw std::runtime_error(path + ": " + out->geterror());
  if (!out->close()) throw std::runtime_error(path + ": " + out->geterror());
  return bytes;
}

std::string_view view(const std::vector<unsigned char>& bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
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

std::vector<unsigned char> encodeExr(const std::string& path, const Image& image,
                                     const ImageMetadata& metadata) {
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"R", "G", "B"};
  spec.attribute("compression", "zip");
  for (const auto& [key, value] : metadata) spec.attribute("gspm:" + key, value);
  return encode(path, spec, image.pixels.data(), OIIO::TypeDesc::FLOAT);
}

std::vector<unsigned char> encodePng(const std::string& path, const Image& image,
                                     const ImageMetadata& metadata) {
  std::vector<uint8_t> srgb(image.pixels.size() * 3);
  for (size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) srgb[3 * i + c] = toSrgb8(image.pixels[i][c]);
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
  for (const auto& [key, value] : metadata) spec.attribute("gspm:" + key, value);
  return encode(path, spec, srgb.data(), OIIO::TypeDesc::UINT8);
}

}  // namespace

void writeExr(const std::string& path, const Image& image, const ImageMetadata& metadata) {
  writeFileAtomically(path, view(encodeExr(path, image, metadata)));
}

void writePng(const std::string& path, const Image& image, const ImageMetadata& metadata) {
  writeFileAtomically(path, view(encodePng(path, image, metadata)));
}

std::pair<std::string, std::string> writeExrAndPng(const std::string& path, const Image& image,
                                                   const ImageMetadata& metadata,
                                                   const std::vector<FileContent>& alongside) {
  std::filesystem::path p(path);
  const std::string ext = p.extension().string();
  std::filesystem::path stem = (ext == ".exr" || ext == ".png") ? p.replace_extension("") : p;
  const std::string exr = stem.string() + ".exr", png = stem.string() + ".png";
  // Both encoded, then both written: a PNG that fails replaces no EXR.
  const std::vector<unsigned char> exrBytes = encodeExr(exr, image, metadata);
  const std::vector<unsigned char> pngBytes = encodePng(png, image, {});
  std::vector<FileContent> files = {{exr, view(exrBytes)}, {png, view(pngBytes)}};
  files.insert(files.end(), alongside.begin(), alongside.end());
  writeFilesAtomically(files);
  return {exr, png};
}

namespace {

// Opens `path` and checks the size its header claims before anything is
// decoded: a 69-byte PNG claiming 16000x16000 took 6 GB to find it was short.
std::unique_ptr<OIIO::ImageInput> openChecked(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error(path + ": cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (!settings::kResolution.contains(spec.width) || !settings::kResolution.contains(spec.height))
    throw std::runtime_error(path + ": the image is " + std::to_string(spec.width) + "x" +
                             std::to_string(spec.height) + "; width and height must each be in " +
                             settings::kResolution.text());
  return in;
}

}  // namespace

std::pair<int, int> readImageSize(const std::string& path) {
  const auto in = openChecked(path);
  return {in->spec().width, in->spec().height};
}

Image readImage(const std::string& path) {
  auto in = openChecked(path);
  const OIIO::ImageSpec& spec = in->spec();
  Image image(spec.width, spec.height);
  const int channels = std::min(spec.nchannels, 3);  // (an image may have many more)
  std::vector<float> data(static_cast<size_t>(spec.width) * spec.height * channels);
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, data.data()))
    throw std::runtime_error(path + ": " + in->geterror());
  // Integer images (PNG, JPEG, 8- or 16-bit TIFF) hold sRGB-encoded values,
  // as writePng writes them, unless they say they are linear; floats (EXR,
  // HDR) are linear. Scoring an sRGB PNG as linear would count its encoding
  // as error.
  const std::string space = spec.get_string_attribute("oiio:ColorSpace");
  const bool srgb = !spec.format.is_floating_point() && space != "Linear" && space != "linear";
  for (size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float v = data[i * channels + std::min(c, channels - 1)];
      image.pixels[i][c] = srgb ? fromSrgb(v) : v;
    }
  return image;
}

void writeTextAtomically(const std::string& path, const std::string& text) {
  writeFileAtomically(path, text);
}

}  // namespace gspm
