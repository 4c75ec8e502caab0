// The images gspm diff and gspm sweep score, read as the user's input: a file
// that cannot be read, of the wrong size or with a NaN is an InputError (one
// line, exit code 2), not an internal error.
#pragma once

#include <string>
#include <utility>

#include "engine/film.hpp"

namespace gspm {

// Reads `path`. A failure is an InputError named by `flag` when one is given
// ("--reference: a.exr: cannot read image: ..."), else by the file, named
// once ("a.exr: cannot read image: ...").
Image readInputImage(const std::string& path, const std::string& flag = "");
// Its width and height from the header alone, failures as above.
std::pair<int, int> readInputImageSize(const std::string& path, const std::string& flag = "");

// The reference that renders of width x height are scored against, given by
// `flag`: read as above, of that size, every pixel finite. `expected` ends
// the size error's message, e.g. "the sweep renders 256x256 (--resolution)".
// The size is read from the header, before the image is decoded.
Image readReferenceImage(const std::string& path, const std::string& flag, int width, int height,
                         const std::string& expected);

}  // namespace gspm
