#include "apps/output_checks.hpp"

#include <filesystem>

#include "engine/error.hpp"

namespace gspm::app {

void checkImageOutput(const std::string& path, const std::string& flag) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".exr" && ext != ".png")
    throw InputError(flag, "",
                     "output must end in .exr or .png (both are written), got '" + path + "'");
  checkOutputDirectory(path, flag);
}

void checkOutputDirectory(const std::string& path, const std::string& flag) {
  const auto dir = std::filesystem::path(path).parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw InputError(flag, "", "directory '" + dir.string() + "' does not exist");
}

}  // namespace gspm::app
