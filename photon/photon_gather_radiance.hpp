// The final gather's default hit radiance: Lo(y) read from the photon map's
// precomputed-irradiance atlas (O(1) per sample, no k-NN search). This is the
// one bridge between photon/ and gather/.
#pragma once

#include "gather/cpu_isa.hpp"
#include "gather/hit_radiance.hpp"
#include "photon/precomputed_irradiance.hpp"

namespace gspm {

class PhotonMapRadiance final : public HitRadiance {
 public:
  // `lookup` must outlive this and be built (PassPlan ran irradiance_precompute).
  // isa: whose kernel sums the runs (tests compare them).
  explicit PhotonMapRadiance(const RadianceLookup& lookup, Isa isa = activeIsa())
      : lookup_(lookup), isa_(isa) {}

  Color radiance(uint32_t triangle, const Vec3& point, const Vec3& towardOrigin,
                 Rng&) const override {
    return lookup_.outgoing(triangle, point, towardOrigin);
  }
  // Per sample only an affine map and a nearest-texel read: each chart's
  // mapping is set up once per gather point (RadianceLookup::GatherView), and
  // runs of samples on one chart are summed eight at a time (AVX2). The
  // mappings of the charts met live in ctx's radiance scratch, a hash table
  // by chart sized by the charts one gather point touches (chart_table.hpp).
  // The AVX2 kernel where the CPU has it (gather/cpu_isa.hpp).
  Color irradiance(const GatherFrame& frame, const SampleSet& samples, GatherContext& ctx,
                   Rng&) const override;

 private:
  const RadianceLookup& lookup_;
  Isa isa_;
};

}  // namespace gspm
