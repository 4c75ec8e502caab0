#include "gather/ray_gather.hpp"

namespace gspm {

namespace {

// A thread's ray directions and hits, kept between gathers.
struct RayScratch final : GatherScratch {
  std::vector<Vec3> directions;
  std::vector<RayHit> hits;
  size_t bytes() const override {
    return directions.capacity() * sizeof(Vec3) + hits.capacity() * sizeof(RayHit);
  }
};

}  // namespace

void RayGather::gather(const GatherFrame& frame, GatherContext& ctx) const {
  const SampleSet& set = samples();
  const size_t n = set.size();
  RayScratch& scratch = ctx.gatherScratch<RayScratch>();
  std::vector<Vec3>& dirs = scratch.directions;
  std::vector<RayHit>& rayHits = scratch.hits;
  dirs.resize(n);
  rayHits.resize(n);
  ctx.hits.triangle.resize(n);
  ctx.hits.height.resize(n);
  // Unnormalised (u, v, 1) in world space: Embree's t is then the height h.
  const Vec2* uv = set.positions().data();
  for (size_t i = 0; i < n; ++i) dirs[i] = frame.direction(uv[i]);
  // tnear 0: o is already lifted off the surface, as the projection assumes.
  embree_.intersectFromOrigin(frame.origin, dirs.data(), int(n), 0.0f, rayHits.data());
  for (size_t i = 0; i < n; ++i) {
    ctx.hits.triangle[i] = rayHits[i].triangle;
    ctx.hits.height[i] = rayHits[i].hit() ? rayHits[i].t : kInfinity;
  }
}

}  // namespace gspm
