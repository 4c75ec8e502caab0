// The reference cache: key, cache folder, lookup, render and write.
#include "verify/reference_cache.hpp"

#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/camera.hpp"
#include "engine/embree_scene.hpp"
#include "engine/error.hpp"
#include "engine/image_io.hpp"
#include "engine/light_sampler.hpp"
#include "engine/path_tracer.hpp"
#include "engine/renderer.hpp"
#include "engine/scene_loader.hpp"
#include "engine/setting_ranges.hpp"
#include "photon/render_settings_table.hpp"

namespace gspm {

namespace {

namespace fs = std::filesystem;

// The key cannot see the code. Bump this when the path tracer or the renderer
// changes what a given seed renders, so old cached files are not reused.
constexpr int kReferenceFormat = 1;

std::string hex16(uint64_t h) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

std::string readBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "", "cannot read file to hash it");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void checkSettings(const ReferenceSettings& s) {
  auto fail = [](const std::string& what) { throw InputError("reference settings", "", what); };
  if (!settings::kSpp.contains(s.spp))
    fail("spp must be in " + settings::kSpp.text() + ", got " + std::to_string(s.spp));
  const bool cameraSize = s.width == 0 && s.height == 0;
  if (!cameraSize &&
      (!settings::kResolution.contains(s.width) || !settings::kResolution.contains(s.height)))
    fail("width and height must each be in " + settings::kResolution.text() +
         " (or both 0: the camera's), got " + std::to_string(s.width) + "x" +
         std::to_string(s.height));
  if (s.maxDepth != 0 && !settings::kMaxDepth.contains(s.maxDepth))
    fail("max depth must be 0 (the scene's) or in " + settings::kMaxDepth.text() + ", got " +
         std::to_string(s.maxDepth));
}

ReferenceKey keyOf(const std::string& scenePath, const Scene& scene, ReferenceSettings s) {
  if (s.width == 0) {
    s.width = scene.camera->width;
    s.height = scene.camera->height;
  }
  if (s.maxDepth == 0) s.maxDepth = scene.settings.maxDepth;
  ReferenceKey k;
  k.settings = s;
  k.files.push_back(scenePath);
  k.files.insert(k.files.end(), scene.meshFiles.begin(), scene.meshFiles.end());
  // Contents only, never paths: a copy of the scene elsewhere has the same key,
  // and a mesh's name is already in the bytes of the file that names it.
  std::ostringstream in;
  in << "gspm reference format " << kReferenceFormat << "\n"
     << "integrator path\n"
     << "spp " << s.spp << "\n"
     << "resolution " << s.width << "x" << s.height << "\n"
     << "seed " << s.seed << "\n"
     << "max_depth " << s.maxDepth << "\n";
  for (size_t i = 0; i < k.files.size(); ++i) {
    const std::string bytes = readBytes(k.files[i]);
    in << (i == 0 ? "scene" : "mesh") << " fnv1a64 " << hex16(fnv1a64(bytes)) << " bytes "
       << bytes.size() << "\n";
  }
  k.inputs = in.str();
  k.key = hex16(fnv1a64(k.inputs));
  return k;
}

Scene loadReferenceScene(const std::string& scenePath) {
  Scene scene = loadScene(scenePath, renderSettingDescriptions());
  if (!scene.camera) throw InputError(scenePath, "/camera", "missing camera");
  return scene;
}

// The folder from `variable`, created; a clear error naming the variable if not.
std::string makeCacheDir(const fs::path& dir, const std::string& variable) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(variable, "",
                     "cannot create the reference cache folder '" + dir.string() +
                         "': " + (ec ? ec.message() : "not a directory"));
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw InputError(variable, "",
                     "the reference cache folder '" + dir.string() + "' is not writable");
  return dir.string();
}

// "cornell-box.json" -> "cornell-box": the file name's part for people; the
// key alone finds the file.
std::string readableStem(const std::string& scenePath) {
  std::string stem = fs::path(scenePath).stem().string();
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  return stem.empty() ? "scene" : stem;
}

// The cached file of `key` whatever scene name it was made under, or "".
std::string findCached(const std::string& dir, const std::string& key) {
  const std::string suffix = "-" + key + ".exr";
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() > suffix.size() && name[0] != '.' &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return e.path().string();
  }
  return "";
}

Image renderReference(const Scene& scene, const ReferenceSettings& s, int threads, bool quiet) {
  EmbreeScene embree(scene, threads);
  LightSampler lights(scene);
  // What `gspm render --integrator path` renders with the scene's settings
  // (sampler, direct light). Not part of the key: a reference cached with
  // another sampler converges to the same image.
  PathTracer tracer(scene, embree, lights, s.maxDepth, scene.settings.directLight);
  RenderStats unused;
  runWithThreads(threads, [&] { tracer.prepare(unused); });
  RenderOptions opt;
  opt.spp = s.spp;
  opt.seed = s.seed;
  opt.sampler = scene.settings.sampler;
  opt.threads = threads;
  opt.quiet = quiet;
  return renderImage(Camera(scene, s.width, s.height), tracer, opt).image;
}

}  // namespace

uint64_t fnv1a64(std::string_view bytes, uint64_t h) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

ReferenceKey referenceKeyOf(const std::string& scenePath, const ReferenceSettings& settings) {
  checkSettings(settings);
  return keyOf(scenePath, loadReferenceScene(scenePath), settings);
}

std::string referenceKey(const std::string& scenePath, const ReferenceSettings& settings) {
  return referenceKeyOf(scenePath, settings).key;
}

std::string referenceCacheDir() {
  // Empty values count as unset; XDG_CACHE_HOME must be absolute (XDG base
  // directory spec), a relative one is ignored.
  if (const char* d = std::getenv("GSPM_CACHE_DIR"); d && *d)
    return makeCacheDir(d, "GSPM_CACHE_DIR");
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d == '/')
    return makeCacheDir(fs::path(d) / "gspm" / "references", "XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  if (!home || !*home)
    throw InputError("HOME", "",
                     "is not set, nor GSPM_CACHE_DIR or XDG_CACHE_HOME: no folder for the "
                     "reference cache");
  return makeCacheDir(fs::path(home) / ".cache" / "gspm" / "references", "HOME");
}

Reference loadOrRenderReference(const std::string& scenePath, const ReferenceSettings& settings,
                                int threads, const ReferenceOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  auto warn = [&](const std::string& message) {
    if (options.warn)
      options.warn(message);
    else
      std::fprintf(stderr, "gspm: warning: %s\n", message.c_str());
  };
  checkSettings(settings);
  const Scene scene = loadReferenceScene(scenePath);
  const ReferenceKey key = keyOf(scenePath, scene, settings);
  const ReferenceSettings& s = key.settings;
  const std::string dir = options.cacheDir.empty() ? referenceCacheDir()
                                                   : makeCacheDir(options.cacheDir, "cache folder");

  Reference ref;
  ref.key = key.key;
  ref.path = findCached(dir, key.key);
  if (!ref.path.empty()) {
    try {
      ref.image = readImage(ref.path);
      if (ref.image.width == s.width && ref.image.height == s.height) {
        ref.cached = true;
        ref.seconds = elapsed();
        return ref;
      }
      warn("cached reference " + ref.path + " is " + std::to_string(ref.image.width) + "x" +
           std::to_string(ref.image.height) + ", not " + std::to_string(s.width) + "x" +
           std::to_string(s.height) + ": rendering it again");
    } catch (const std::exception& e) {
      warn("cached reference cannot be read (" + std::string(e.what()) + "): rendering it again");
    }
  } else {
    ref.path = (fs::path(dir) / (readableStem(scenePath) + "-" + key.key + ".exr")).string();
  }

  if (!scene.hasEmitters())
    warn(scenePath + " has no light (no emissive material): the reference is black");
  ref.image = renderReference(scene, s, threads, options.quiet);
  const double renderSeconds = elapsed();
  std::string files;
  for (const std::string& f : key.files) files += (files.empty() ? "" : "\n") + f;
  // Everything the key was made of, so `oiiotool --info -v` says what a file is of.
  const ImageMetadata meta = {
      {"key", key.key},
      {"key_inputs", key.inputs},
      {"scene", scenePath},
      {"files", files},
      {"integrator", "path"},
      {"spp", std::to_string(s.spp)},
      {"resolution", std::to_string(s.width) + "x" + std::to_string(s.height)},
      {"seed", std::to_string(s.seed)},
      {"max_depth", std::to_string(s.maxDepth)},
      {"threads", std::to_string(threads) + " (not in the key)"},
      {"render_time_s", std::to_string(renderSeconds)}};
  writeExr(ref.path, ref.image, meta);
  ref.cached = false;
  ref.seconds = elapsed();
  return ref;
}

}  // namespace gspm
