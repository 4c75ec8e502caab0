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

// Per-thread scratch of a gather method (its buffers: the projection's
// z-buffer and sample lists, the rays' directions and hits) and of a hit
// radiance (HitRadiance::irradiance: photon/'s lookup keeps its per-chart
// views in one), each of a type only its owner knows. Held by the
// GatherContext, so that it lives and dies with the thread's other gather
// state rather than in a hidden thread_local, and a new gather method or
// lookup adds its own without touching this header.
class GatherScratch {
 public:
  virtual ~GatherScratch() = default;
  virtual size_t bytes() const = 0;  // heap held, for memory checks
};
class RadianceScratch {
 public:
  virtual ~RadianceScratch() = default;
  virtual size_t bytes() const = 0;
};

// A slot holding one Base-derived T, made on first use and kept for the
// next calls; asking for a T while it holds another type replaces it.
template <typename Base>
class ScratchSlot {
 public:
  template <typename T>
  T& get() {
    static_assert(std::is_base_of_v<Base, T>);
    if (type_ != typeKey<T>()) {  // a pointer compare: no dynamic_cast per gather
      held_ = std::make_unique<T>();
      type_ = typeKey<T>();
    }
    return static_cast<T&>(*held_);
  }
  size_t bytes() const { return held_ ? held_->bytes() : 0; }

 private:
  template <typename T>
  static const void* typeKey() {
    static constexpr char key = 0;  // one address per type
    return &key;
  }
  std::unique_ptr<Base> held_;
  const void* type_ = nullptr;  // typeKey of *held_
};

// Per-thread state of the gathers: the hits of the last gather plus scratch,
// so that a gather allocates nothing after its first call on a context.
// Never share one between threads.
class GatherContext {
 public:
  GatherHits hits;
  GatherWork work;  // of the last gather (reset by every gather)

  // The gather method's scratch: a T derived from GatherScratch.
  template <typename T>
  T& gatherScratch() {
    return gather_.get<T>();
  }
  // The hit radiance's scratch: a T derived from RadianceScratch.
  template <typename T>
  T& radianceScratch() {
    return radiance_.get<T>();
  }
  size_t gatherScratchBytes() const { return gather_.bytes(); }
  size_t radianceScratchBytes() const { return radiance_.bytes(); }

 private:
  ScratchSlot<GatherScratch> gather_;
  ScratchSlot<RadianceScratch> radiance_;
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
