// The plan of photon passes: which ones this scene and these settings need,
// with the reason for every pass left out (DESIGN.md §1: leave out what a
// scene does not need). The plan goes to the log and to the stats.
#pragma once

#include <string>

#include "engine/scene.hpp"
#include "engine/stats.hpp"
#include "gather/gather_settings.hpp"
#include "photon/photon_render_settings.hpp"

namespace gspm {

struct PlannedPass {
  std::string name;
  bool run = false;
  std::string why;  // why it runs, or why it is skipped
};

struct PassPlan {
  PlannedPass globalPhotons{"photon_global"};
  PlannedPass causticPhotons{"photon_caustic"};
  // Christensen's precomputed irradiance + the gather's radiance lookup.
  PlannedPass irradiancePrecompute{"irradiance_precompute"};
  // The final gather at each shading point (projection or rays).
  PlannedPass finalGather{"final_gather"};
};

// Decides from the scene and the photon and gather settings (integrator
// "photon" assumed).
PassPlan planPhotonPasses(const Scene& scene, const PhotonRenderSettings& photon,
                          const GatherSettings& gather);

// Adds the passes to stats.passes() and, unless quiet, prints one line per
// pass to stderr.
void recordPlan(const PassPlan& plan, RenderStats& stats, bool quiet);

}  // namespace gspm
