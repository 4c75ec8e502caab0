// The fuzz targets' inputs replayed through the loaders in the normal build:
// every seed of tests/fuzz/seeds/ loads, and every finding kept in
// tests/fuzz/regressions/ (crashes, hangs, leaks the fuzzer found, now fixed)
// loads or is an InputError, within the fuzz run's 2 s per input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/error.hpp"
#include "engine/mesh_loader.hpp"
#include "engine/scene_loader.hpp"
#include "photon/render_settings_table.hpp"

namespace gspm {
namespace {

namespace fs = std::filesystem;
const fs::path kFuzz = fs::path(GSPM_SOURCE_DIR) / "tests" / "fuzz";

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;  // no finding of that target yet
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file()) files.push_back(entry);
  std::sort(files.begin(), files.end());
  return files;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// As scene_fuzzer.cpp reads its input. Returns the InputError's text, "" if it loaded.
std::string loadSceneInput(const std::string& text) {
  try {
    parseScene(text, "fuzz.json", (kFuzz / "meshes").string(), renderSettingDescriptions());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// As obj_fuzzer.cpp reads its input: the OBJ, then after a line "#mtl" fuzz.mtl.
std::string loadObjInput(const std::string& input) {
  std::string name = "gspm-fuzz-replay-";  // (appended: GCC 12 warns falsely on a + chain)
  name += std::to_string(getpid());
  const fs::path dir = fs::temp_directory_path() / name;
  fs::create_directories(dir);
  const size_t split = input.find("\n#mtl\n");
  std::ofstream(dir / "fuzz.obj", std::ios::binary) << input.substr(0, split);
  std::ofstream(dir / "fuzz.mtl", std::ios::binary)
      << (split == std::string::npos ? "" : input.substr(split + 6));
  std::string error;
  try {
    loadObj((dir / "fuzz.obj").string(), {"fuzz.json", "/shapes/0/file", 1});
  } catch (const InputError& e) {
    error = e.what();
  }
  fs::remove_all(dir);
  return error;
}

template <typename Load>
void replay(const fs::path& dir, bool mustLoad, Load load) {
  for (const fs::path& file : filesIn(dir)) {
    const auto start = std::chrono::steady_clock::now();
    const std::string error = load(readAll(file));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (mustLoad) {
      EXPECT_EQ(error, "") << file;
    }
    EXPECT_LT(seconds, 2.0) << file;
  }
}

TEST(FuzzRegression, SceneSeedsLoad) {
  replay(kFuzz / "seeds" / "scene", true, loadSceneInput);
}

TEST(FuzzRegression, ObjSeedsLoad) {
  replay(kFuzz / "seeds" / "obj", true, loadObjInput);
}

TEST(FuzzRegression, SceneFindingsLoadOrFailCleanly) {
  replay(kFuzz / "regressions" / "scene", false, loadSceneInput);
}

TEST(FuzzRegression, ObjFindingsLoadOrFailCleanly) {
  replay(kFuzz / "regressions" / "obj", false, loadObjInput);
}

}  // namespace
}  // namespace gspm
