#include "gather/gather.hpp"

#include "engine/error.hpp"
#include "gather/gradient_space_gather.hpp"
#include "gather/ray_gather.hpp"

namespace gspm {

std::string gatherNamesHelp() {
  return "projection | rays | projection-double";
}

std::unique_ptr<Gather> makeGather(std::string_view name, const EmbreeScene& embree,
                                   std::shared_ptr<const SampleSet> samples) {
  GSPM_CHECK(samples != nullptr);
  if (name == "projection")
    return std::make_unique<GradientSpaceGather<float>>(embree.scene(), std::move(samples));
  if (name == "projection-double")
    return std::make_unique<GradientSpaceGather<double>>(embree.scene(), std::move(samples));
  if (name == "rays") return std::make_unique<RayGather>(embree, std::move(samples));
  throw InputError("gather \"" + std::string(name) + "\"", "",
                   "unknown gather method; available: " + gatherNamesHelp());
}

}  // namespace gspm
