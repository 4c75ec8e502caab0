// The sample lines of a line-ordered set (the dome, Sillion & Puech) as flat
// tables, one per family (vertical lines: u fixed, v along; horizontal: the
// reverse), and the rasteriser of projected polygons over them: per block
// of eight lines each line's interval inside the polygon, then the depth
// test of its run of samples (DESIGN.md 4).
#pragma once

#include <array>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "gather/affine.hpp"
#include "gather/cpu_isa.hpp"
#include "gather/sample_set.hpp"

namespace gspm {

namespace projected {
template <typename Real>
struct Edges;  // projected_polygon.hpp
}

template <typename Real>
class LineTables {
 public:
  LineTables() = default;
  // The tables of a line-ordered set. Where the dome's two families cost
  // more than one family of vertical lines through all its samples, they
  // are regrouped into one: then order is filled with the gather's sample
  // order -> the set's index (else left empty: the set's own order).
  LineTables(const SampleSet& set, std::vector<uint32_t>& order);

  int lineCount(int family) const { return families_[family].lines; }

  // Samples the projected convex polygon (u, v)[0..nv) (arrays of
  // kMaxClippedPolygonVertices, inside the window; box: its rectangle) on
  // both families' lines: depth w = depthPlane(u, v), at most wCap;
  // triangle id[0] where side(u, v) >= 0, else id[1]; into depth and ids
  // (the gather's sample order), counting the samples written.
  // isa: whose kernels (cpu_isa.hpp).
  void rasterize(const Real* u, const Real* v, int nv, const std::array<Real, 4>& box,
                 const Affine<Real>& depthPlane, Real wCap, const Affine<Real>& side,
                 const uint32_t* id, Real* depth, uint32_t* ids, uint64_t& written, Isa isa) const;

 private:
  using Int = std::conditional_t<sizeof(Real) == 4, int32_t, int64_t>;
  // One line family as flat tables, plus an O(1) position -> line lookup
  // through a bin table over s = p / (warp + |p|).
  struct Family {
    // Per line, padded to whole blocks: position, along-coordinate of its
    // first sample, 1/step (0: uneven), count - 1, first sample index.
    std::vector<Real> position, first, invStep, last;
    std::vector<Int> start;
    std::vector<int32_t> binFirst;  // first line with s >= the bin's start
    Real warp = 1, halfBins = 1;
    int lines = 0;
    bool alongWithinPosition = false;  // every sample has |along| <= |position| (the dome)
    bool anyUneven = false;
    bool oneLinePerBin = false;  // then lineAtOrAbove needs one comparison, no loop
    // Lines of at most kShortLine samples: a block of lines is depth-tested
    // as one span of all their samples, each compared with its own line's
    // interval, instead of one run per line (whose fixed cost dominates
    // short runs).
    bool shortLines = false;
    int lineAtOrAbove(Real p) const;  // first line with position >= p
    // The lines [j0, j1) that may hold samples of the polygon with this
    // bounding box (min and max of a, then of b); false if there are none.
    bool linesCrossed(const Real* a, const Real* b, int nv, const std::array<Real, 4>& box, int& j0,
                      int& j1) const;
  };
  // rasterize() with all it calls inlined, for each ISA.
  [[gnu::flatten]] void rasterizeBaseline(const Real* u, const Real* v, int nv,
                                          const std::array<Real, 4>& box,
                                          const Affine<Real>& depthPlane, Real wCap,
                                          const Affine<Real>& side, const uint32_t* id, Real* depth,
                                          uint32_t* ids, uint64_t& written) const;
  [[gnu::flatten]] GSPM_TARGET_V3 void rasterizeV3(const Real* u, const Real* v, int nv,
                                                   const std::array<Real, 4>& box,
                                                   const Affine<Real>& depthPlane, Real wCap,
                                                   const Affine<Real>& side, const uint32_t* id,
                                                   Real* depth, uint32_t* ids,
                                                   uint64_t& written) const;
  [[gnu::always_inline]] inline void rasterizeWith(const Real* u, const Real* v, int nv,
                                                   const std::array<Real, 4>& box,
                                                   const Affine<Real>& depthPlane, Real wCap,
                                                   const Affine<Real>& side, const uint32_t* id,
                                                   Real* depth, uint32_t* ids,
                                                   uint64_t& written) const;
  // The family's lines [j0, j1) (from linesCrossed) inside the polygon,
  // in the family's (across, along) coordinates.
  void rasterizeFamily(const Family& fam, const projected::Edges<Real>& edges,
                       const std::array<Real, 4>& box, int j0, int j1,
                       const Affine<Real>& depthPlane, Real wCap, const Affine<Real>& side,
                       const uint32_t* id, Real* depth, uint32_t* ids, uint64_t& written) const;

  Family families_[2];
  std::vector<Real> along_;      // per sample: its coordinate along its line (v or u), padded
  std::vector<int32_t> lineOf_;  // per sample: its line's index in its family, padded
};

extern template class LineTables<float>;
extern template class LineTables<double>;

}  // namespace gspm
