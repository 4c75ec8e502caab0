// The samples of a set without order (random, Poisson disc) sorted into a
// size x size grid of bins over s = p / (1 + |p|) in u and v (about six
// samples a bin), row by row (rows: v) and within a row by column, so that
// a run of bins of one row is one index range; and the rasteriser of
// projected polygons through it.
#pragma once

#include <array>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "gather/affine.hpp"
#include "gather/cpu_isa.hpp"
#include "gather/sample_set.hpp"

namespace gspm {

template <typename Real>
class BinGrid {
 public:
  BinGrid() = default;
  // order is filled with the grid's sample order -> the set's index.
  BinGrid(const SampleSet& set, std::vector<uint32_t>& order);

  // Samples the projected convex polygon (u, v)[0..nv) (inside the window)
  // as LineTables::rasterize does, into depth and ids in the grid's order.
  // isa: whose kernels (cpu_isa.hpp).
  void rasterize(const Real* u, const Real* v, int nv, const Affine<Real>& depthPlane, Real wCap,
                 const Affine<Real>& side, const uint32_t* id, Real* depth, uint32_t* ids,
                 uint64_t& written, Isa isa) const;

 private:
  // rasterize() with all it calls inlined, for each ISA.
  [[gnu::flatten]] void rasterizeBaseline(const Real* u, const Real* v, int nv,
                                          const Affine<Real>& depthPlane, Real wCap,
                                          const Affine<Real>& side, const uint32_t* id, Real* depth,
                                          uint32_t* ids, uint64_t& written) const;
  [[gnu::flatten]] GSPM_TARGET_V3 void rasterizeV3(const Real* u, const Real* v, int nv,
                                                   const Affine<Real>& depthPlane, Real wCap,
                                                   const Affine<Real>& side, const uint32_t* id,
                                                   Real* depth, uint32_t* ids,
                                                   uint64_t& written) const;
  [[gnu::always_inline]] inline void rasterizeWith(const Real* u, const Real* v, int nv,
                                                   const Affine<Real>& depthPlane, Real wCap,
                                                   const Affine<Real>& side, const uint32_t* id,
                                                   Real* depth, uint32_t* ids,
                                                   uint64_t& written) const;
  using Int = std::conditional_t<sizeof(Real) == 4, int32_t, int64_t>;
  int binOf(Real p) const;

  int size_ = 0;
  Real warp_ = 1, halfBins_ = 1;
  std::vector<int32_t> start_;  // size * size + 1: first internal index of each bin
  std::vector<Real> u_, v_;     // per internal index (padded)
};

extern template class BinGrid<float>;
extern template class BinGrid<double>;

}  // namespace gspm
