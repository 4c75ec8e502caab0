#include "engine/renderer.hpp"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_scheduler_observer.h>

#include <functional>

#include "engine/embree_scene.hpp"
#include "engine/progress.hpp"
#include "engine/sampler.hpp"

namespace gspm {

namespace {

// Sets flush-to-zero in each worker that joins the arena (Embree needs it).
class FlushToZeroObserver : public tbb::task_scheduler_observer {
 public:
  explicit FlushToZeroObserver(tbb::task_arena& arena) : tbb::task_scheduler_observer(arena) {
    observe(true);
  }
  ~FlushToZeroObserver() override { observe(false); }
  void on_scheduler_entry(bool) override { enableFlushToZero(); }
};

}  // namespace

void runWithThreads(int threads, const std::function<void()>& fn) {
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  FlushToZeroObserver observer(arena);
  arena.execute([&] {
    enableFlushToZero();
    fn();
  });
}

RenderResult renderImage(const Camera& camera, const Integrator& integrator,
                         const RenderOptions& options) {
  const int w = camera.width(), h = camera.height(), ts = options.tileSize;
  const int tilesX = (w + ts - 1) / ts, tilesY = (h + ts - 1) / ts;
  RenderResult result;
  result.image = Image(w, h);
  result.tilesTotal = tilesX * tilesY;
  std::atomic<int> tilesDone{0};
  std::atomic<bool> cancelled{false};
  ProgressBar progress("render", result.tilesTotal, options.quiet);
  const int gathers = effectiveGathersPerPixel(options);
  const float gatherWeight = static_cast<float>(options.spp) / static_cast<float>(gathers);
  // One sampler per worker thread; its values do not depend on which.
  tbb::enumerable_thread_specific<std::unique_ptr<Sampler>> samplers(
      [&] { return makeSampler(options.sampler, options.spp, options.seed, w); });

  runWithThreads(options.threads, [&] {
    // grain 1: one tile per task; the result does not depend on the split.
    tbb::parallel_for(tbb::blocked_range<int>(0, result.tilesTotal, 1), [&](const auto& range) {
      for (int tile = range.begin(); tile != range.end(); ++tile) {
        if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
          cancelled = true;
          return;
        }
        const int x0 = (tile % tilesX) * ts, y0 = (tile / tilesX) * ts;
        Sampler& sampler = *samplers.local();
        for (int y = y0; y < std::min(y0 + ts, h); ++y) {
          for (int x = x0; x < std::min(x0 + ts, w); ++x) {
            Color sum(0.0f);
            for (int s = 0; s < options.spp; ++s) {
              // Every value from (seed, pixel, s, dimension): thread-count independent.
              sampler.startPixelSample(x, y, s);
              sampler.setGatherWeight(s < gathers ? gatherWeight : 0.0f);
              const Vec2 j = sampler.getPixel2D();
              const Color L = integrator.radiance(camera.generateRay(x + j.x, y + j.y), sampler);
              // A NaN or Inf sample would poison the pixel: drop it (counted as black).
              if (isFinite(L)) sum += L;
            }
            result.image.at(x, y) = sum / static_cast<float>(options.spp);
          }
        }
        tilesDone.fetch_add(1);
        progress.advance();
      }
    });
  });
  result.tilesDone = tilesDone.load();
  result.cancelled = cancelled.load() || result.tilesDone < result.tilesTotal;
  return result;
}

}  // namespace gspm
