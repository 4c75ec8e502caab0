// The image loop: tiles in parallel (TBB), a deterministic random stream per
// pixel, a progress bar, and cancellation that keeps the finished tiles.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

#include "engine/camera.hpp"
#include "engine/film.hpp"
#include "engine/integrator.hpp"
#include "engine/render_settings.hpp"

namespace gspm {

struct RenderOptions {
  int spp = 16;
  // Final gathers per pixel, 1..spp (0: spp): the first G samples of each
  // pixel gather, weighted spp / G, the others do not (Sampler::gatherWeight).
  int gathersPerPixel = 0;
  SamplerKind sampler = SamplerKind::Independent;  // engine/sampler.hpp
  uint64_t seed = 0;
  int threads = 0;  // 0: every core
  bool quiet = false;
  int tileSize = 16;
  // Polled between tiles; when it becomes true the render stops and returns
  // what it has (unfinished tiles black).
  const std::atomic<bool>* cancel = nullptr;
};

// The G the render uses: gathersPerPixel in 1..spp, else spp.
inline int effectiveGathersPerPixel(const RenderOptions& o) {
  return o.gathersPerPixel > 0 && o.gathersPerPixel < o.spp ? o.gathersPerPixel : o.spp;
}

struct RenderResult {
  Image image;
  int tilesDone = 0;
  int tilesTotal = 0;
  bool cancelled = false;
};

// The options that a scene's render settings choose: spp, sampler, gathers
// per pixel and seed (threads, quiet, tiles and cancel stay the caller's).
inline RenderOptions renderOptionsFrom(const RenderSettings& s) {
  RenderOptions o;
  o.spp = s.spp;
  o.sampler = s.sampler;
  o.gathersPerPixel = s.gathersPerPixel;
  o.seed = s.seed;
  return o;
}

RenderResult renderImage(const Camera& camera, const Integrator& integrator,
                         const RenderOptions& options);

// Runs `fn` on an arena of `threads` workers (0: all cores), each with
// flush-to-zero set for Embree. Every parallel pass of gspm goes through it.
void runWithThreads(int threads, const std::function<void()>& fn);

}  // namespace gspm
