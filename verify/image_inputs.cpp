#include "verify/image_inputs.hpp"

#include <stdexcept>

#include "engine/error.hpp"
#include "engine/image_io.hpp"
#include "verify/image_metrics.hpp"

namespace gspm {

Image readInputImage(const std::string& path, const std::string& flag) {
  try {
    return readImage(path);
  } catch (const std::exception& e) {
    if (!flag.empty()) throw InputError(flag, "", e.what());
    std::string why = e.what();
    if (why.rfind(path + ": ", 0) == 0) why.erase(0, path.size() + 2);
    throw InputError(path, "", why);
  }
}

Image readReferenceImage(const std::string& path, const std::string& flag, int width, int height,
                         const std::string& expected) {
  Image ref = readInputImage(path, flag);
  if (ref.width != width || ref.height != height)
    throw InputError(flag, "",
                     path + " is " + std::to_string(ref.width) + "x" + std::to_string(ref.height) +
                         ", " + expected);
  checkFinite(ref, path);
  return ref;
}

}  // namespace gspm
