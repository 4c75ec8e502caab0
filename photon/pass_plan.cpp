#include "photon/pass_plan.hpp"

#include <cstdio>

namespace gspm {

PassPlan planPhotonPasses(const Scene& scene, const PhotonRenderSettings& photon,
                          const GatherSettings& gather) {
  PassPlan plan;
  auto skipAll = [&](const std::string& why) {
    plan.globalPhotons.why = plan.causticPhotons.why = plan.irradiancePrecompute.why = why;
    return plan;
  };
  if (photon.indirect == IndirectMode::None) {
    plan.finalGather.why = "--indirect none: no indirect light to gather";
    return skipAll("--indirect none: no indirect light, so no photons");
  }
  if (gather.method == GatherMethod::None) {
    plan.finalGather.why = "--gather none: indirect light is read from the global map directly";
  } else {
    plan.finalGather.run = true;
    plan.finalGather.why =
        nameOf(gather.method) + " gather over " + gather.samples + ", Lo(y) from " +
        (photon.indirect == IndirectMode::SingleBounce ? "direct light at the hits"
                                                       : "the photon map");
  }
  if (photon.indirect == IndirectMode::SingleBounce)
    return skipAll(
        "--indirect single-bounce: the gather reads direct light at its hits, no photons");
  if (!scene.hasEmitters()) return skipAll("the scene has no emitters");

  if (photon.photons <= 0) {
    plan.globalPhotons.why = "--photons 0";
  } else {
    plan.globalPhotons.run = true;
    plan.globalPhotons.why = "indirect light from photons";
  }

  if (!scene.hasSpecular()) {
    plan.causticPhotons.why = "the scene has no specular (mirror or dielectric) surface";
  } else if (photon.causticPhotons <= 0) {
    plan.causticPhotons.why = "--caustic-photons 0";
  } else {
    plan.causticPhotons.run = true;
    plan.causticPhotons.why = "the scene has specular surfaces: light -> specular -> diffuse paths";
  }

  if (!plan.globalPhotons.run) {
    plan.irradiancePrecompute.why = "no global photon map";
  } else if (gather.method == GatherMethod::None) {
    plan.irradiancePrecompute.why = "--gather none reads the global map directly";
  } else {
    plan.irradiancePrecompute.run = true;
    plan.irradiancePrecompute.why = "the final gather reads Lo(y) from precomputed irradiance";
  }
  return plan;
}

void recordPlan(const PassPlan& plan, RenderStats& stats, bool quiet) {
  for (const PlannedPass* p :
       {&plan.globalPhotons, &plan.causticPhotons, &plan.irradiancePrecompute, &plan.finalGather}) {
    stats.addPass(p->name, p->run, p->why);
    if (!quiet)
      std::fprintf(stderr, "gspm: pass %-22s %-4s (%s)\n", p->name.c_str(), p->run ? "run" : "skip",
                   p->why.c_str());
  }
}

}  // namespace gspm
