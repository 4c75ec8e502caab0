// Sample sets by name: "geodesic:2113", "geodesic:n=33",
// "geodesic:2113,a=0.6,weights=plain", "sillion-puech:1301", "random:145",
// "poisson:2113,seed=3". One explicit table of kinds.
#pragma once

#include <memory>
#include <string>

#include "gather/sample_set.hpp"

namespace gspm {

// Parses `spec` and returns the set, built once per canonical spec and then
// shared (thread-safe). Throws InputError naming the spec on a bad one.
//
//   geodesic:<count>[,<option>...]   count = 2n(n-1)+1: 145, 365, 685, 1301, 2113, ...
//   geodesic:n=<frequency>[,...]     n in 2..1000 (count 5..1998001)
//   options: a=<shape>   in [0.01, 100] (default 0.70710678, the octahedron)
//            weights=exact|plain   (default exact: Lambert cell weights)
//            order=lines|bins      (default lines)
//   sillion-puech:<count>            the (2m+1)^2 or (2m+1)(2m+3) grid nearest to count,
//                                    count in 9..1000000
//   sillion-puech:mu=<m>,mv=<m'>     (2m+1)(2m'+1) crossings, m, m' in 1..2000 (sillion_puech.hpp)
//            option weights=exact|plain (default exact: Lambert cell weights)
//   random:<count>[,seed=<s>]        cosine-distributed, weights pi/N (random_sets.hpp)
//   poisson:<count>[,seed=<s>]       Poisson disc by dart throwing, weights pi/N
//   (count or n= in 1..1000000, seed in 0..2^64-1, default 1; a set is the same
//   for the same count and seed)
// Every number is range-checked before anything is computed from it.
std::shared_ptr<const SampleSet> sampleSetFromSpec(const std::string& spec);

// Checks `spec` as sampleSetFromSpec does without building the set (cheap:
// for checking a scene file's or a flag's spec before any work). Throws the
// same InputError; a spec it accepts builds.
void checkSampleSetSpec(const std::string& spec);

// "Available sample sets: ..." for help texts and error messages.
std::string sampleSetSpecHelp();
// The geodesic dome's shapes a, "[0.01, 100]" (also gspm tables --dome-shape).
std::string domeShapeRange();

}  // namespace gspm
