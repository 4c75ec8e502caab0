// Photon emission and tracing: photons leave emissive triangles chosen by
// power, from a uniform point, in a cosine-distributed direction; Embree traces
// them; diffuse hits are stored; Russian roulette on the surface's reflectance
// continues paths through diffuse, mirror and dielectric surfaces.
//
// Determinism: photons are traced in fixed batches (PhotonSettings::batchSize),
// each batch with its own generator seeded from its index, and the batches are
// concatenated in order, so the map is the same for any thread count.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/embree_scene.hpp"
#include "engine/light_sampler.hpp"
#include "engine/scene.hpp"
#include "photon/photon.hpp"
#include "photon/photon_settings.hpp"

namespace gspm {

enum class PhotonPass {
  Global,   // every diffuse hit of every path
  Caustic,  // only light -> specular+ -> diffuse hits; the path ends there
};

struct PhotonTraceResult {
  std::vector<Photon> photons;
  uint64_t emitted = 0;
  uint64_t raysCast = 0;  // every Embree intersect call, for the rays/s figures
  // Per scene triangle: 1 if at least one photon was stored on it (empty if
  // nothing was traced). The lit area, which the lookup's texel size follows.
  std::vector<uint8_t> triangleHoldsPhotons;
};

// Traces `emitted` photons of pass `pass`. Each carries (in expectation) the
// lights' total power / emitted. Uses TBB; the result does not depend on the
// number of threads.
// The probability that a path goes on after bounce `depth` (0-based) whose
// reflectance is `reflectance`: the reflectance itself, capped at 1 for the
// first 16 bounces and at 0.95 after. The cap ends every path in a closed
// scene of albedo-1 surfaces, whose photons would otherwise each store one
// photon a bounce up to max_depth (2^31-1 is allowed).
inline float rouletteSurvival(float reflectance, int depth) {
  return std::min(depth < 16 ? 1.0f : 0.95f, reflectance);
}

PhotonTraceResult tracePhotons(const Scene& scene, const EmbreeScene& embree,
                               const LightSampler& lights, PhotonPass pass, uint64_t emitted,
                               const PhotonSettings& settings);

}  // namespace gspm
