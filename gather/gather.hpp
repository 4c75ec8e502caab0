// The final gather's one interface: from a gather frame, find for every sample
// direction of a set the triangle it sees and the hit's height above the
// tangent plane. Two methods behind it, chosen by name:
//   projection  gradient-space projection (the default; gradient_space_gather.hpp)
//   rays        Embree rays along the same directions from the same origin (ray_gather.hpp)
// What is gathered at the hits is chosen separately (hit_radiance.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "engine/embree_scene.hpp"
#include "gather/gather_frame.hpp"
#include "gather/sample_set.hpp"

namespace gspm {

// Per-sample result of one gather, indexed like the sample set.
struct GatherHits {
  std::vector<uint32_t> triangle;  // scene triangle seen, kNoTriangle on a miss
  // h_i, the hit's height above the tangent plane through o (+inf on a miss):
  // y_i = o + h_i (u_i t + v_i b + n), distance h_i sqrt(1 + u_i^2 + v_i^2).
  std::vector<float> height;
};

// What one gather did, so a user can see why a scene is fast or slow: the
// projection's hierarchy nodes tested, polygons projected (clipped, set up
// and rasterised) and samples written (depth tests won). The ray gather
// reports none of them (zeros).
struct GatherWork {
  uint64_t nodesVisited = 0, polygonsProjected = 0, samplesWritten = 0;
};

// Per-thread scratch of a hit radiance (HitRadiance::irradiance), of a type
// gather/ does not know (photon/'s lookup keeps its per-chart views in one).
// Held by the GatherContext, so that it lives and dies with the thread's
// other gather state rather than in a hidden thread_local.
class RadianceScratch {
 public:
  virtual ~RadianceScratch() = default;
  virtual size_t bytes() const = 0;  // heap held, for memory checks
};

// Per-thread state of the gathers: the hits of the last gather plus scratch,
// so that a gather allocates nothing after its first call on a context.
// Never share one between threads.
class GatherContext {
 public:
  GatherHits hits;
  GatherWork work;  // of the last gather (reset by every gather)

  // Scratch of the gather implementations.
  template <typename Real>
  std::vector<Real>& depthScratch() {
    if constexpr (sizeof(Real) == sizeof(float))
      return depthF_;
    else
      return depthD_;
  }
  std::vector<Vec3>& rayDirections() { return rayDirs_; }
  std::vector<RayHit>& rayHits() { return rayHits_; }
  // The projection walk's lists of samples per pending node.
  std::vector<int32_t>& sampleLists() { return sampleLists_; }

  // Scratch of the hit radiance summed over these hits: a T (derived from
  // RadianceScratch), made on first use and kept for the next gathers;
  // asking for a T while the slot holds another type replaces it.
  template <typename T>
  T& radianceScratch() {
    static_assert(std::is_base_of_v<RadianceScratch, T>);
    if (radianceType_ != typeKey<T>()) {  // a pointer compare: no dynamic_cast per gather
      radiance_ = std::make_unique<T>();
      radianceType_ = typeKey<T>();
    }
    return static_cast<T&>(*radiance_);
  }
  size_t radianceScratchBytes() const { return radiance_ ? radiance_->bytes() : 0; }

 private:
  std::vector<float> depthF_;
  std::vector<double> depthD_;
  std::vector<Vec3> rayDirs_;
  std::vector<RayHit> rayHits_;
  std::vector<int32_t> sampleLists_;

  template <typename T>
  static const void* typeKey() {
    static constexpr char key = 0;  // one address per type
    return &key;
  }
  std::unique_ptr<RadianceScratch> radiance_;
  const void* radianceType_ = nullptr;  // typeKey of *radiance_
};

class Gather {
 public:
  explicit Gather(std::shared_ptr<const SampleSet> samples) : samples_(std::move(samples)) {}
  virtual ~Gather() = default;
  Gather(const Gather&) = delete;
  Gather& operator=(const Gather&) = delete;

  virtual std::string_view name() const = 0;
  // Fills ctx.hits (resized to samples().size()). Thread-safe for distinct contexts.
  virtual void gather(const GatherFrame& frame, GatherContext& ctx) const = 0;

  const SampleSet& samples() const { return *samples_; }
  const std::shared_ptr<const SampleSet>& samplesPtr() const { return samples_; }

 private:
  std::shared_ptr<const SampleSet> samples_;
};

// "projection" (float), "projection-double" (the double-precision check) or
// "rays". The scene is embree.scene(); both must outlive the gather. Throws
// InputError listing the names on an unknown one.
std::unique_ptr<Gather> makeGather(std::string_view name, const EmbreeScene& embree,
                                   std::shared_ptr<const SampleSet> samples);
std::string gatherNamesHelp();  // "projection | rays | projection-double"

}  // namespace gspm
