#include "verify/image_inputs.hpp"

#include <stdexcept>

#include "engine/error.hpp"
#include "engine/image_io.hpp"
#include "verify/image_metrics.hpp"

namespace gspm {

namespace {

// read(path), its failure the user's file (or flag), not gspm's: exit code 2.
template <typename Read>
auto asInput(const std::string& path, const std::string& flag, Read read) {
  try {
    return read(path);
  } catch (const std::exception& e) {
    if (!flag.empty()) throw InputError(flag, "", e.what());
    std::string why = e.what();
    if (why.rfind(path + ": ", 0) == 0) why.erase(0, path.size() + 2);  // named once, in front
    throw InputError(path, "", why);
  }
}

}  // namespace

Image readInputImage(const std::string& path, const std::string& flag) {
  return asInput(path, flag, [](const std::string& p) { return readImage(p); });
}

std::pair<int, int> readInputImageSize(const std::string& path, const std::string& flag) {
  return asInput(path, flag, [](const std::string& p) { return readImageSize(p); });
}

Image readReferenceImage(const std::string& path, const std::string& flag, int width, int height,
                         const std::string& expected) {
  // The size from the header first: a short file claiming 16000x16000 is
  // refused before it is decoded.
  const auto [w, h] = readInputImageSize(path, flag);
  if (w != width || h != height)
    throw InputError(flag, "",
                     path + " is " + std::to_string(w) + "x" + std::to_string(h) + ", " + expected);
  Image ref = readInputImage(path, flag);
  checkFinite(ref, path);
  return ref;
}

}  // namespace gspm
