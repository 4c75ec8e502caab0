// The example interior (scenes/interior/make_interior.py): the script runs,
// and what it writes loads as the scene docs/interior.md describes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "engine/scene_loader.hpp"
#include "photon/render_settings_table.hpp"

namespace gspm {
namespace {

namespace fs = std::filesystem;

TEST(InteriorScene, TheScriptWritesAFurnishedTexturedRoom) {
  const fs::path out = fs::temp_directory_path() / ("gspm-interior-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string cmd = std::string("/usr/bin/python3 ") + GSPM_SOURCE_DIR +
                          "/scenes/interior/make_interior.py " + out.string() + " >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const Scene s = loadScene((out / "interior.json").string(), renderSettingDescriptions());
  EXPECT_TRUE(s.loadWarnings.empty()) << s.loadWarnings[0];
  // Several thousand to a few hundred thousand triangles.
  EXPECT_GT(s.triangleCount(), 5000u);
  EXPECT_LT(s.triangleCount(), 300000u);
  EXPECT_EQ(s.textures.size(), 3u);  // floor, rug, painting
  EXPECT_TRUE(s.hasEmitters());
  EXPECT_FALSE(s.cornerNormal.empty()) << "the vase and the bowl are smooth";
  int glbMaterials = 0;
  for (const Material& m : s.materials) glbMaterials += m.name == "bowl.glb:ceramic";
  EXPECT_EQ(glbMaterials, 1);
  // The files it reads: the JSON's meshes, the three textures.
  EXPECT_EQ(s.meshFiles.size(), 5u);
  fs::remove_all(out);
}

}  // namespace
}  // namespace gspm
