// The extreme cases of the numerical stability suite (DESIGN.md 6, issue 6):
// each case is a small scene built in code (or read from scenes/), the gather
// points where it is probed, and what can be said of it — whether Lambert's
// formula gives the exact answer, whether it is built so that samples sit on
// a shared edge (where the gathers may legitimately see different
// triangles). scenes/extreme/README.md has one line per case.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/scene.hpp"
#include "gather/gather_comparison.hpp"

namespace gspm {

enum class StabilityCaseKind {
  Gather,    // the three gathers (+ the double-precision reference) on emission
  Photon,    // photon pass, then the gathers on the photon map's radiance and a tiny image
  BadInput,  // a scene file the loader must reject with one clear error
};

struct StabilityCase {
  std::string name;      // e.g. "grazing-1e-12"
  std::string stresses;  // one line: what the case is for
  StabilityCaseKind kind = StabilityCaseKind::Gather;
  Scene scene;                      // finalized (not for BadInput)
  std::vector<GatherPoint> points;  // where the gathers look from

  // The emitters are mutually unoccluded from every point and nothing else
  // is above the points' horizons: E = sum of L * Lambert over front-facing
  // emitter triangles is the exact irradiance.
  bool analytic = false;
  // Built so that sample directions pass exactly through shared edges or
  // vertices: projection and rays may pick different (equally valid)
  // triangles there. `edgeNote` says why.
  bool onEdge = false;
  std::string edgeNote;

  // Transformed copy of another case (same triangles in the same order, same
  // points mapped): its irradiance must match that case's at every point.
  std::string sameAs;

  // Photon cases: the render settings of the photon pass.
  RenderSettings photon;

  // BadInput cases: the scene file (relative to the scenes dir) and a piece
  // of the expected one-line error.
  std::string badFile, expectedError;
};

struct StabilityCaseOptions {
  std::string scenesDir;      // the repository's scenes/ (cornell-box.json, extreme/)
  size_t pointsPerCase = 48;  // random / swept points per case (designed points come on top)
  uint64_t seed = 1;
};

// Every case, in the order of the table. Throws InputError if a scene file
// it needs (scenes/cornell-box.json) cannot be read.
std::vector<StabilityCase> stabilityCases(const StabilityCaseOptions& options);

// The scenes dir this build was configured with (the source tree's scenes/).
std::string defaultScenesDir();

}  // namespace gspm
