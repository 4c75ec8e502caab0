// The library side of `gspm compare`: the projection and the ray gather run
// at the same gather points with the same frames; reports how often they see
// the same triangle, how far their irradiance differs, and what each costs.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/embree_scene.hpp"
#include "gather/gather.hpp"
#include "gather/hit_radiance.hpp"
#include "gather/sample_set.hpp"

namespace gspm {

struct GatherPoint {
  Vec3 x{0.0f};
  Vec3 n{0.0f, 0.0f, 1.0f};  // unit; the side gathered from
  float phi = 0.0f;          // the frame's rotation about n
  // The triangle x lies on (its Scene::surfaceOffset lifts the origin), or
  // kNoTriangle for a point placed by itself (then surfaceOffsetBound()).
  uint32_t triangle = kNoTriangle;
};

// The offset of p's gather origin o = x + offset n.
inline float gatherOffset(const Scene& scene, const GatherPoint& p) {
  return p.triangle != kNoTriangle ? scene.surfaceOffset(p.triangle) : scene.surfaceOffsetBound();
}

// `count` points uniform by area over the scene's diffuse triangles, normal
// = face normal, phi uniform; deterministic from seed (RngDomain::GatherPoints,
// one stream per point index). Empty if the scene has no diffuse area.
std::vector<GatherPoint> randomSurfacePoints(const Scene& scene, size_t count, uint64_t seed);

struct RelativeDifference {  // over gather points, of |Ep - Er| / max(|Ep|, |Er|) (worst channel; 0
                             // if both 0)
  double mean = 0.0, max = 0.0, p99 = 0.0;
};

// The mean, max and 99th percentile of relative differences d (zeros if d is empty).
RelativeDifference summarise(std::vector<double> d);

struct GatherComparisonOptions {
  // Also compare E = sum w L(y) with this radiance and time the gathers with
  // it; without one, emission-only radiance is used for both.
  const HitRadiance* radiance = nullptr;
  uint64_t seed = 0;  // streams of the radiance's random numbers
};

struct GatherComparison {
  std::string scene, samples;
  size_t points = 0, triangles = 0;
  uint64_t samplesCompared = 0, samplesDiffering = 0;
  double agreement = 1.0;       // fraction of samples with the same triangle (misses included)
  RelativeDifference emission;  // irradiance with emission-only radiance
  std::optional<RelativeDifference> radiance;  // with options.radiance
  uint64_t nonFinite = 0;                      // NaN or Inf in any hit height or E (must be 0)
  GatherWork work;  // the projection's, summed over the points (the comparison pass)
  // Single-threaded, microseconds per gather point.
  double usProjection = 0.0, usRays = 0.0;                          // visibility only
  double usProjectionWithRadiance = 0.0, usRaysWithRadiance = 0.0;  // visibility + E
  double speedup() const { return usProjection > 0.0 ? usRays / usProjection : 0.0; }
  double speedupWithRadiance() const {
    return usProjectionWithRadiance > 0.0 ? usRaysWithRadiance / usProjectionWithRadiance : 0.0;
  }
};

// Runs the float projection gather and the ray gather at every point (frames
// from GatherFrame::at(x, n, scene eps, phi)); first a pass comparing them,
// then timed passes of each alone on the calling thread. Sets flush-to-zero
// on the calling thread.
GatherComparison compareGathers(const EmbreeScene& embree, std::shared_ptr<const SampleSet> samples,
                                const std::vector<GatherPoint>& points,
                                const GatherComparisonOptions& options = {});

// {"scene", "samples", "points", "agreement", "irradiance_rel_diff": {"mean",
// "max", "p99"}, "us_per_point": {"projection", "rays"}, "speedup", ...}.
// irradiance_rel_diff is with options.radiance when given, else emission-only.
nlohmann::json toJson(const GatherComparison& c);

}  // namespace gspm
