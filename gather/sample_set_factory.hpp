// Sample sets by name: "geodesic:2113", "geodesic:n=33",
// "geodesic:2113,a=0.6,weights=plain". One explicit table of kinds; later
// kinds (Sillion & Puech, random, Poisson) are added to it.
#pragma once

#include <memory>
#include <string>

#include "gather/sample_set.hpp"

namespace gspm {

// Parses `spec` and returns the set, built once per canonical spec and then
// shared (thread-safe). Throws InputError naming the spec on a bad one.
//
//   geodesic:<count>[,<option>...]   count = 2n(n-1)+1: 145, 365, 685, 1301, 2113, ...
//   geodesic:n=<frequency>[,...]
//   options: a=<shape>   (default 0.70710678, the octahedron)
//            weights=exact|plain   (default exact: Lambert cell weights)
std::shared_ptr<const SampleSet> sampleSetFromSpec(const std::string& spec);

// "Available sample sets: ..." for help texts and error messages.
std::string sampleSetSpecHelp();

}  // namespace gspm
