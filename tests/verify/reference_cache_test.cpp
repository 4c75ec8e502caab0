// The reference cache: the key follows the scene file, its OBJ and MTL, spp,
// resolution and seed, and not the thread count; a second call reads the
// cached file instead of rendering; a corrupt cached file is rendered again;
// the cache folder comes from GSPM_CACHE_DIR, XDG_CACHE_HOME or HOME.
#include "verify/reference_cache.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include "engine/error.hpp"
#include "tests/support/run_gspm.hpp"

namespace gspm {
namespace {

namespace fs = std::filesystem;

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
}

// A light behind an OBJ triangle whose material comes from its MTL.
const char* kScene = R"({
  "camera": {"position": [0.5, 0.5, 3], "look_at": [0.5, 0.5, 0], "resolution": [16, 16]},
  "materials": {"light": {"type": "emissive", "radiance": [4, 4, 4]}},
  "shapes": [
    {"type": "quad", "material": "light",
     "vertices": [[-1, -1, -1], [2, -1, -1], [2, 2, -1], [-1, 2, -1]]},
    {"type": "obj", "file": "mesh.obj"}
  ]
})";
const char* kObj = "mtllib mesh.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl grey\nf 1 2 3\n";
const char* kMtl = "newmtl grey\nKd 0.5 0.5 0.5\n";

// Sets an environment variable for the test's lifetime, then restores it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      ::setenv(name, value, 1);
    else
      ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// A scene folder and a cache folder of its own per test; GSPM_CACHE_DIR
// points at the cache so no test touches the user's.
class ReferenceCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() /
            ("gspm-reference-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "scene");
    writeFile(scenePath(), kScene);
    writeFile(root_ / "scene" / "mesh.obj", kObj);
    writeFile(root_ / "scene" / "mesh.mtl", kMtl);
    cacheEnv_.emplace("GSPM_CACHE_DIR", cacheDir().c_str());
  }
  void TearDown() override {
    cacheEnv_.reset();
    fs::remove_all(root_);
  }

  std::string scenePath() const { return (root_ / "scene" / "scene.json").string(); }
  std::string cacheDir() const { return (root_ / "cache").string(); }
  std::string meshPath(const char* name) const { return (root_ / "scene" / name).string(); }

  static ReferenceSettings tiny() {
    ReferenceSettings s;
    s.spp = 4;
    s.width = s.height = 16;
    return s;
  }
  // Quiet, and the warnings kept for the test to read.
  Reference reference(const ReferenceSettings& s, int threads = 2) {
    ReferenceOptions o;
    o.quiet = true;
    o.warn = [this](const std::string& w) { warnings_.push_back(w); };
    return loadOrRenderReference(scenePath(), s, threads, o);
  }

  fs::path root_;
  std::optional<ScopedEnv> cacheEnv_;
  std::vector<std::string> warnings_;
};

TEST_F(ReferenceCacheTest, KeyChangesWithTheSceneFile) {
  const std::string before = referenceKey(scenePath(), tiny());
  std::string text = kScene;
  text.replace(text.find("[4, 4, 4]"), 9, "[4, 4, 5]");
  writeFile(scenePath(), text);
  EXPECT_NE(referenceKey(scenePath(), tiny()), before);
}

TEST_F(ReferenceCacheTest, KeyChangesWithAVertexOfTheObj) {
  const std::string before = referenceKey(scenePath(), tiny());
  std::string obj = kObj;
  obj.replace(obj.find("v 1 0 0"), 7, "v 1 0.5 0");
  writeFile(meshPath("mesh.obj"), obj);
  EXPECT_NE(referenceKey(scenePath(), tiny()), before);
}

TEST_F(ReferenceCacheTest, KeyChangesWithTheMtl) {
  const std::string before = referenceKey(scenePath(), tiny());
  writeFile(meshPath("mesh.mtl"), "newmtl grey\nKd 0.5 0.5 0.6\n");
  EXPECT_NE(referenceKey(scenePath(), tiny()), before);
}

TEST_F(ReferenceCacheTest, KeyChangesWithEverySettingThatChangesTheImage) {
  const ReferenceSettings base = tiny();
  const std::string key = referenceKey(scenePath(), base);
  EXPECT_EQ(referenceKey(scenePath(), base), key) << "the same inputs give the same key";
  ReferenceSettings s = base;
  s.spp = 8;
  EXPECT_NE(referenceKey(scenePath(), s), key) << "spp";
  s = base;
  s.width = 32;
  EXPECT_NE(referenceKey(scenePath(), s), key) << "width";
  s = base;
  s.height = 8;
  EXPECT_NE(referenceKey(scenePath(), s), key) << "height";
  s = base;
  s.seed = 1;
  EXPECT_NE(referenceKey(scenePath(), s), key) << "seed";
  s = base;
  s.maxDepth = 3;
  EXPECT_NE(referenceKey(scenePath(), s), key) << "max depth";
  // 0 means the camera's resolution (16x16) and the scene's max depth (64):
  // the same image, so the same key.
  s = base;
  s.width = s.height = 0;
  s.maxDepth = 64;
  EXPECT_EQ(referenceKey(scenePath(), s), key);
}

TEST_F(ReferenceCacheTest, KeyIsOfContentsNotPaths) {
  const std::string key = referenceKey(scenePath(), tiny());
  const fs::path copy = root_ / "copy";
  fs::copy(root_ / "scene", copy);
  fs::rename(copy / "scene.json", copy / "other-name.json");
  EXPECT_EQ(referenceKey((copy / "other-name.json").string(), tiny()), key);
}

TEST_F(ReferenceCacheTest, ThreadCountChangesNeitherTheKeyNorTheImage) {
  const Reference one = reference(tiny(), 1);
  ASSERT_FALSE(one.cached);
  fs::remove(one.path);  // so the second is rendered, not read
  const Reference two = reference(tiny(), 2);
  ASSERT_FALSE(two.cached);
  EXPECT_EQ(one.key, two.key);
  EXPECT_EQ(one.path, two.path);
  ASSERT_EQ(one.image.pixels.size(), two.image.pixels.size());
  for (size_t i = 0; i < one.image.pixels.size(); ++i)
    ASSERT_EQ(one.image.pixels[i], two.image.pixels[i]) << "pixel " << i;
}

TEST_F(ReferenceCacheTest, SecondCallReadsTheCachedFile) {
  ReferenceSettings s = tiny();
  s.spp = 256;  // long enough that reading must be the faster
  const Reference first = reference(s);
  EXPECT_FALSE(first.cached);
  EXPECT_EQ(first.image.width, 16);
  EXPECT_TRUE(fs::exists(first.path));
  EXPECT_EQ(fs::path(first.path).parent_path(), fs::path(cacheDir()));
  EXPECT_NE(first.path.find(first.key), std::string::npos) << first.path;
  const auto written = fs::last_write_time(first.path);

  const Reference second = reference(s);
  EXPECT_TRUE(second.cached);
  EXPECT_EQ(second.path, first.path);
  EXPECT_EQ(fs::last_write_time(second.path), written) << "the cached file is not rewritten";
  EXPECT_LT(second.seconds, first.seconds);
  EXPECT_LT(second.seconds, 1.0);
  // The file holds the image as rendered, bit for bit (float EXR).
  ASSERT_EQ(second.image.pixels.size(), first.image.pixels.size());
  for (size_t i = 0; i < first.image.pixels.size(); ++i)
    ASSERT_EQ(second.image.pixels[i], first.image.pixels[i]) << "pixel " << i;
  EXPECT_TRUE(warnings_.empty());
  // Not a black image: the test scene sees its light.
  double sum = 0.0;
  for (const Color& c : first.image.pixels) sum += double(c.g);
  EXPECT_GT(sum, 0.0);
}

TEST_F(ReferenceCacheTest, ChangedMeshIsRenderedAgain) {
  const Reference first = reference(tiny());
  std::string obj = kObj;
  obj.replace(obj.find("v 1 0 0"), 7, "v 1 0.5 0");
  writeFile(meshPath("mesh.obj"), obj);
  const Reference second = reference(tiny());
  EXPECT_FALSE(second.cached);
  EXPECT_NE(second.path, first.path);
}

TEST_F(ReferenceCacheTest, CorruptCachedFileIsRenderedAgainWithAWarning) {
  const Reference first = reference(tiny());
  for (const bool truncate : {false, true}) {
    if (truncate) {
      // Half of a valid file: the header reads, the pixels do not.
      const auto size = fs::file_size(first.path);
      fs::resize_file(first.path, size / 2);
    } else {
      writeFile(first.path, "not an EXR file");
    }
    warnings_.clear();
    const Reference again = reference(tiny());
    EXPECT_FALSE(again.cached) << "truncated " << truncate;
    EXPECT_EQ(again.path, first.path);
    ASSERT_EQ(warnings_.size(), 1u) << "truncated " << truncate;
    EXPECT_NE(warnings_[0].find(first.path), std::string::npos) << warnings_[0];
    ASSERT_EQ(again.image.pixels.size(), first.image.pixels.size());
    EXPECT_EQ(again.image.pixels, first.image.pixels);
    // Replaced by a good file: the next call reads it.
    EXPECT_TRUE(reference(tiny()).cached) << "truncated " << truncate;
  }
}

TEST_F(ReferenceCacheTest, CachedFileOfTheWrongSizeIsRenderedAgain) {
  const Reference first = reference(tiny());
  ReferenceSettings other = tiny();
  other.width = 8;
  const Reference small = reference(other);
  fs::copy_file(small.path, first.path, fs::copy_options::overwrite_existing);
  const Reference again = reference(tiny());
  EXPECT_FALSE(again.cached);
  EXPECT_EQ(again.image.width, 16);
  ASSERT_EQ(warnings_.size(), 1u);
  EXPECT_NE(warnings_[0].find("8x16"), std::string::npos) << warnings_[0];
}

TEST_F(ReferenceCacheTest, MetadataSaysWhatTheFileIsOf) {
  const Reference ref = reference(tiny());
  const ReferenceKey key = referenceKeyOf(scenePath(), tiny());
  auto in = OIIO::ImageInput::open(ref.path);
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.get_string_attribute("gspm:key"), ref.key);
  EXPECT_EQ(spec.get_string_attribute("gspm:key_inputs"), key.inputs);
  EXPECT_EQ(spec.get_string_attribute("gspm:spp"), "4");
  EXPECT_EQ(spec.get_string_attribute("gspm:resolution"), "16x16");
  EXPECT_EQ(spec.get_string_attribute("gspm:seed"), "0");
  EXPECT_EQ(spec.get_string_attribute("gspm:max_depth"), "64");
  const std::string files = spec.get_string_attribute("gspm:files");
  for (const char* f : {"scene.json", "mesh.obj", "mesh.mtl"})
    EXPECT_NE(files.find(f), std::string::npos) << files;
  // The key is the hash of the inputs stored beside it: anyone can check it.
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(key.inputs)));
  EXPECT_EQ(ref.key, hex);
}

TEST_F(ReferenceCacheTest, BadSettingsAreInputErrors) {
  ReferenceSettings s = tiny();
  s.spp = 0;
  EXPECT_THROW(referenceKey(scenePath(), s), InputError);
  s = tiny();
  s.width = 0;  // only one of the two: not "the camera's"
  EXPECT_THROW(referenceKey(scenePath(), s), InputError);
  EXPECT_THROW(referenceKey((root_ / "missing.json").string(), tiny()), InputError);
  writeFile(meshPath("mesh.obj"), "mtllib mesh.mtl\nv nan 0 0\n");
  EXPECT_THROW(reference(tiny()), InputError);
  EXPECT_FALSE(fs::exists(cacheDir()) && !fs::is_empty(cacheDir())) << "nothing cached";
}

TEST(Fnv1a64, KnownValues) {
  // The published FNV-1a 64 test vectors.
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
}

TEST(ReferenceCacheDir, GspmCacheDirThenXdgThenHome) {
  const fs::path root =
      fs::temp_directory_path() / ("gspm-cache-dir-" + std::to_string(::getpid()));
  fs::remove_all(root);
  {
    ScopedEnv gspm("GSPM_CACHE_DIR", (root / "gspm").c_str());
    ScopedEnv xdg("XDG_CACHE_HOME", (root / "xdg").c_str());
    ScopedEnv home("HOME", (root / "home").c_str());
    EXPECT_EQ(referenceCacheDir(), (root / "gspm").string());
    EXPECT_TRUE(fs::is_directory(root / "gspm")) << "created";
    {
      ScopedEnv unset("GSPM_CACHE_DIR", nullptr);
      EXPECT_EQ(referenceCacheDir(), (root / "xdg" / "gspm" / "references").string());
      ScopedEnv relative("XDG_CACHE_HOME", "relative/xdg");  // not absolute: ignored
      EXPECT_EQ(referenceCacheDir(), (root / "home" / ".cache" / "gspm" / "references").string());
    }
  }
  {
    // A file where the folder should be: an error naming the variable.
    writeFile(root / "file", "x");
    ScopedEnv gspm("GSPM_CACHE_DIR", (root / "file" / "sub").c_str());
    try {
      referenceCacheDir();
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("GSPM_CACHE_DIR"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("cannot create"), std::string::npos) << e.what();
    }
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace gspm
