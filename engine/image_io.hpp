// Writing and reading images through OpenImageIO. Every write is atomic: the
// file appears complete under its name or not at all.
#pragma once

#include <map>
#include <string>

#include "engine/film.hpp"

namespace gspm {

using ImageMetadata = std::map<std::string, std::string>;

// Linear float EXR with `metadata` as string attributes.
void writeExr(const std::string& path, const Image& image, const ImageMetadata& metadata);
// Tonemapped (exposure 1, clamp) sRGB 8-bit PNG, `metadata` as text chunks.
void writePng(const std::string& path, const Image& image, const ImageMetadata& metadata = {});
// Both: `path` names either; the other gets the same stem. Returns the two paths written.
std::pair<std::string, std::string> writeExrAndPng(const std::string& path, const Image& image,
                                                   const ImageMetadata& metadata);
// Reads any image OIIO can read (first three channels) as linear float:
// integer formats (PNG, JPEG) are decoded from sRGB unless marked linear.
Image readImage(const std::string& path);

// Writes through a temporary file beside `path`, then renames it into place.
// `write` gets the temporary path; on any exception the temporary is removed.
template <typename WriteFn>
void writeAtomically(const std::string& path, WriteFn&& write);

// Throws std::runtime_error naming `path` when the write fails.
void writeTextAtomically(const std::string& path, const std::string& text);

}  // namespace gspm

#include "engine/image_io_inl.hpp"
