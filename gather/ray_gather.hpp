// The ray gather: the same origin, frame and sample directions as the
// projection gather, cast with Embree (packets of 16). The reference the
// projection is compared with, and the fallback for scenes too large to
// project. The calling thread must have called enableFlushToZero().
#pragma once

#include "gather/gather.hpp"

namespace gspm {

class RayGather final : public Gather {
 public:
  RayGather(const EmbreeScene& embree, std::shared_ptr<const SampleSet> samples)
      : Gather(std::move(samples)), embree_(embree) {}

  std::string_view name() const override { return "rays"; }
  void gather(const GatherFrame& frame, GatherContext& ctx) const override;

 private:
  const EmbreeScene& embree_;
};

}  // namespace gspm
