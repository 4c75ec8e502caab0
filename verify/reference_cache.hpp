// References: converged path-traced images of a scene, rendered once and kept
// in a cache on disk, so every render or sweep scored against them pays for
// them only the first time. A cached file is found by a key of everything
// that decides its pixels: the bytes of the scene file and of every mesh file
// the loader reads (OBJ, MTL), and the settings the path tracer reads (spp,
// resolution, seed, max depth). The thread count is not in it: the renderer
// draws each pixel's random numbers from the pixel's index (engine/renderer.cpp),
// and tests/engine/path_tracer_test.cpp and tests/apps/cli_test.cpp check
// that 1, 2 and 3 threads give the same image bit for bit.
//
// kDefaultReferenceSpp = 4096: scenes/cornell-box.json at 256x256 on 2 threads
// took 275 s (about 200 s of CPU, on 2 cores shared with other work) at
// 13b1de7, with a per-pixel RMS noise of about 0.0035 (0.00075 away from the
// light, 1.7% of the mean there); 1024 spp took 52-78 s at twice the noise.
// README.md, "References", says how that was measured.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/film.hpp"

namespace gspm {

inline constexpr int kDefaultReferenceSpp = 4096;

struct ReferenceSettings {
  int spp = kDefaultReferenceSpp;
  int width = 0, height = 0;  // both 0: the scene camera's resolution
  uint64_t seed = 0;          // the reference's own; the scene's render.seed is not used
  int maxDepth = 0;           // 0: the scene's render.max_depth
};

// What the key is computed from, resolved against the scene (the camera's
// resolution, the scene's max depth filled in).
struct ReferenceKey {
  std::string key;                 // 16 hex digits: FNV-1a 64 of `inputs`
  std::string inputs;              // one line per input: settings, then each file's hash and size
  ReferenceSettings settings;      // resolved: no zeros left
  std::vector<std::string> files;  // the scene file, then its mesh files, in reading order
};

// Loads the scene (throws InputError for bad input or bad settings) and
// hashes it with its mesh files and the settings.
ReferenceKey referenceKeyOf(const std::string& scenePath, const ReferenceSettings& settings);
std::string referenceKey(const std::string& scenePath, const ReferenceSettings& settings);

// $GSPM_CACHE_DIR if set, else $XDG_CACHE_HOME/gspm/references, else
// ~/.cache/gspm/references; created if missing. Throws InputError naming the
// variable the folder came from when it cannot be created or written.
std::string referenceCacheDir();

struct ReferenceOptions {
  bool quiet = false;  // no progress bar
  // Where warnings go (a corrupt cached file, a scene without light);
  // unset: "gspm: warning: ..." on stderr.
  std::function<void(const std::string&)> warn;
  std::string cacheDir;  // empty: referenceCacheDir()
};

struct Reference {
  Image image;
  std::string path;  // the cached EXR
  std::string key;
  bool cached = false;   // found in the cache, not rendered
  double seconds = 0.0;  // of this call: the render, or reading the cached file
};

// The cached reference of the scene with these settings, rendered on `threads`
// (0: every core) and written to the cache first if there is none. A cached
// file that cannot be read, or of the wrong size, is rendered again (with a
// warning) and replaced.
Reference loadOrRenderReference(const std::string& scenePath, const ReferenceSettings& settings,
                                int threads, const ReferenceOptions& options = {});

// 64-bit FNV-1a; `h` chains several pieces into one hash.
uint64_t fnv1a64(std::string_view bytes, uint64_t h = 0xcbf29ce484222325ull);

}  // namespace gspm
