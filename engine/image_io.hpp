// Writing and reading images through OpenImageIO. Every write is atomic and
// checked (atomic_file.hpp): the file appears complete under its name or not
// at all, and the old file is kept when the write fails.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/atomic_file.hpp"
#include "engine/film.hpp"

namespace gspm {

using ImageMetadata = std::map<std::string, std::string>;

// Linear float EXR with `metadata` as string attributes.
void writeExr(const std::string& path, const Image& image, const ImageMetadata& metadata);
// Tonemapped (exposure 1, clamp) sRGB 8-bit PNG, `metadata` as text chunks.
void writePng(const std::string& path, const Image& image, const ImageMetadata& metadata = {});
// Both: `path` names either; the other gets the same stem. Returns the two
// paths written. Both are written, with `alongside` (a run's stats), in one
// batch of writeFilesAtomically: when one fails, none is replaced.
std::pair<std::string, std::string> writeExrAndPng(const std::string& path, const Image& image,
                                                   const ImageMetadata& metadata,
                                                   const std::vector<FileContent>& alongside = {});
// Reads any image OIIO can read (first three channels) as linear float:
// integer formats (PNG, JPEG) are decoded from sRGB unless marked linear.
// An image larger than the renderer's resolution range (16384 each way) is
// refused from its header, before any decoding.
Image readImage(const std::string& path);
// The width and height from the header alone (the same limit checked).
std::pair<int, int> readImageSize(const std::string& path);

// Throws std::runtime_error naming `path` when the write fails (atomic_file.hpp).
void writeTextAtomically(const std::string& path, const std::string& text);

}  // namespace gspm
