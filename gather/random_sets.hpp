// Unordered sample sets (DESIGN.md 3.3): random and Poisson disc directions,
// cosine-distributed, each weighted pi / N. They have no line structure: the
// projection gather samples them through a 2D bin grid over the window, the
// ray gather as any other set. Deterministic for a seed.
#pragma once

#include <cstdint>
#include <string>

#include "gather/sample_set.hpp"

namespace gspm {

enum class UnorderedKind { Random, Poisson };

// The largest count a spec may ask for (sample_set_factory.hpp).
inline constexpr int kUnorderedMaxCount = 1000000;

struct UnorderedSetParams {
  UnorderedKind kind = UnorderedKind::Random;
  int count = 145;
  uint64_t seed = 1;
};

// Canonical spec, e.g. "random:n=145,seed=1", "poisson:n=2113,seed=1".
std::string unorderedSetName(const UnorderedSetParams& params);

// Minimum distance between the Poisson set's points on the unit disk
// (0.7 of the hexagonal packing distance of `count` points on the disk).
// The lift to the hemisphere only stretches distances, so it is also a
// lower bound of the angle between any two of its directions.
double poissonMinDistance(int count);

// random: points uniform on the unit disk (r = sqrt(xi1), phi = 2 pi xi2),
// lifted to the hemisphere (z = sqrt(1 - r^2)): cosine-distributed.
// poisson: dart throwing on the same disk (uniform candidates, rejected when
// nearer than poissonMinDistance to an accepted point; the process runs on
// past the rim so that the horizon is no wall), lifted. Dart
// throwing with a fixed distance in the disk rather than on the sphere keeps
// the set cosine-distributed, which the weights pi / N assume: a fixed
// angular distance would thin the dense zenith more than the sparse horizon.
SampleSet makeUnorderedSet(const UnorderedSetParams& params);

}  // namespace gspm
