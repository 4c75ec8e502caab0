// Fuzz target: an OBJ file and the MTL file it may name through loadObj.
// The input is the OBJ text, optionally followed by a line "#mtl" and the
// text of fuzz.mtl; both are written to a private temporary folder because
// loadObj reads files. Every input must load or throw InputError.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/error.hpp"
#include "engine/mesh_loader.hpp"

namespace {

struct Folder {
  std::string path;
  Folder() {
    // In memory when the machine has /dev/shm: two file writes per input.
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm")
                                           ? "/dev/shm"
                                           : std::filesystem::temp_directory_path();
    std::string pattern = base / "gspm-obj-fuzz-XXXXXX";
    if (!mkdtemp(pattern.data())) std::abort();
    path = pattern;
  }
  ~Folder() {
    std::error_code ignore;
    std::filesystem::remove_all(path, ignore);
  }
};

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const Folder folder;
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t split = input.find("\n#mtl\n");
  write(folder.path + "/fuzz.obj", input.substr(0, split));
  write(folder.path + "/fuzz.mtl", split == std::string::npos ? "" : input.substr(split + 6));
  try {
    gspm::loadObj(folder.path + "/fuzz.obj", {"fuzz.json", "/shapes/0/file", 1});
  } catch (const gspm::InputError&) {
  }
  return 0;
}
