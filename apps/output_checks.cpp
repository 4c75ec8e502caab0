#include "apps/output_checks.hpp"

#include <filesystem>

#include "engine/atomic_file.hpp"
#include "engine/error.hpp"

namespace gspm::app {

void checkImageExtension(const std::string& path, const std::string& flag) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".exr" && ext != ".png")
    throw InputError(flag, "",
                     "output must end in .exr or .png (both are written), got '" + path + "'");
}

void checkImageOutput(const std::string& path, const std::string& flag) {
  checkImageExtension(path, flag);
  for (const std::string& file : imageOutputFiles(path)) checkOutputFile(file, flag);
}

void checkOutputFile(const std::string& path, const std::string& flag) {
  const std::string why = whyNotWritable(path);
  if (!why.empty()) throw InputError(flag, "", "cannot write '" + path + "': " + why);
}

namespace {
// The same file, whether or not it exists yet (weakly_canonical resolves the
// parts that do, symlinks included).
bool sameFile(const std::string& a, const std::string& b) {
  std::error_code ea, eb;
  const auto pa = std::filesystem::weakly_canonical(std::filesystem::absolute(a), ea);
  const auto pb = std::filesystem::weakly_canonical(std::filesystem::absolute(b), eb);
  return !ea && !eb && pa == pb;
}
}  // namespace

void checkNotOverwriting(const std::string& path, const std::string& flag,
                         const std::vector<NamedPath>& others) {
  for (const NamedPath& other : others)
    if (!other.path.empty() && sameFile(path, other.path))
      throw InputError(flag, "",
                       "'" + path + "' is also " + other.what + ": refusing to overwrite it");
}

std::vector<std::string> imageOutputFiles(const std::string& path) {
  std::filesystem::path stem(path);
  const std::string ext = stem.extension().string();
  if (ext == ".exr" || ext == ".png") stem.replace_extension("");
  return {stem.string() + ".exr", stem.string() + ".png"};
}

}  // namespace gspm::app
