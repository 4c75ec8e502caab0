// What the hierarchy walk asks of the z-buffer (DESIGN.md 7.1): does a
// rectangle of the gradient plane hold a sample that something at w (= 1/h)
// no nearer than wNear could still win? The samples are sorted into a grid
// of cells over s = p / (1 + |p|) in u and v (about kPerCell samples a
// cell), each with its own copy of its z-buffer entry and the cell's
// farthest depth (smallest w: Greene's hierarchical z, one level over the
// samples), refreshed from the z-buffer after each leaf of the walk. A cell
// whose farthest sample is nearer than wNear is passed over whole; in the
// others the samples inside the rectangle are tested, kBlock at a time.
// Stale farthest depths only cost culling power: w only grows while a
// gather runs. Small polygons are rasterised straight through the grid
// (rasterizeSmall: the few samples of the cells their rectangle touches,
// inside by edge functions), writing the z-buffer and the copies at once.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#include "engine/math.hpp"
#include "gather/simd_lanes.hpp"

namespace gspm {

template <typename Real>
class SampleCoverage {
 public:
  static constexpr int kPerCell = 6;

  // Cells [c0, c1] x [r0, r1] that a rectangle touches.
  struct CellRange {
    int c0, c1, r0, r1;
    int count() const { return (c1 - c0 + 1) * (r1 - r0 + 1); }
  };

  SampleCoverage() = default;
  // The samples' (u, v) in the order of the z-buffer it will read.
  explicit SampleCoverage(const std::vector<Vec2>& positions) {
    const size_t n = positions.size();
    size_ = std::max(1, int(std::ceil(std::sqrt(double(n) / double(kPerCell)))));
    halfBins_ = Real(size_) / Real(2);
    const size_t cellCount = size_t(size_) * size_t(size_);
    start_.assign(cellCount + 1, 0);
    std::vector<int32_t> cellOf(n);
    for (size_t i = 0; i < n; ++i) {
      const Real u = Real(positions[i].x), v = Real(positions[i].y);
      const CellRange at = cells(u, u, v, v);  // the same warp as every query's
      cellOf[i] = at.r0 * size_ + at.c0;
      ++start_[size_t(cellOf[i]) + 1];
    }
    for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    u_.assign(n + simd::kBlock, Real(0));
    v_.assign(n + simd::kBlock, Real(0));
    sample_.assign(n + simd::kBlock, 0);
    cell_.assign(n + simd::kBlock, 0);
    std::vector<int32_t> fill(start_.begin(), start_.end() - 1);
    for (size_t i = 0; i < n; ++i) {
      const size_t j = size_t(fill[size_t(cellOf[i])]++);
      u_[j] = Real(positions[i].x);
      v_[j] = Real(positions[i].y);
      sample_[j] = int32_t(i);
      cell_[j] = cellOf[i];
    }
    padded_ = n + simd::kBlock;
    // Empty cells never need a look: their farthest depth is "nearest".
    init_.assign(padded_ + cellCount, Real(0));
    for (size_t c = 0; c < cellCount; ++c)
      if (start_[c] == start_[c + 1]) init_[padded_ + c] = std::numeric_limits<Real>::max();
  }

  // Reals of per-gather scratch: the copies, then the cells' farthest depths.
  size_t scratchSize() const { return init_.size(); }
  void clear(Real* scratch) const { std::copy(init_.begin(), init_.end(), scratch); }

  bool mayBeSeen(const Real* scratch, const CellRange& range, Real u0, Real u1, Real v0, Real v1,
                 Real wNear) const {
    return !scanRectangle(scratch, range, u0, u1, v0, v1, wNear,
                          [](int, unsigned bits) { return bits == 0u; });
  }

  // The samples (cell-ordered indices) inside the rectangle whose copy is
  // no nearer than wNear, into out; their count, or -1 as soon as there are
  // more than max (then the rectangle may be seen, and a list would cost
  // more than the grid).
  int collect(const Real* scratch, const CellRange& range, Real u0, Real u1, Real v0, Real v1,
              Real wNear, int32_t* out, int max) const {
    int count = 0;
    const bool all =
        scanRectangle(scratch, range, u0, u1, v0, v1, wNear, [&](int i, unsigned bits) {
          for (; bits != 0u; bits &= bits - 1u) {
            if (count == max) return false;
            out[count++] = i + __builtin_ctz(bits);
          }
          return true;
        });
    return all ? count : -1;
  }

  // Of a list from collect(), those inside box (u0, u1, v0, v1) whose copy is
  // no nearer than wNear, into out (which may be list); their count.
  int select(const Real* scratch, const int32_t* list, int n, const Real* box, Real wNear,
             int32_t* out) const {
    int count = 0;
    for (int k = 0; k < n; ++k) {
      const int32_t j = list[k];
      const Real u = u_[size_t(j)], v = v_[size_t(j)];
      const bool in =
          (u >= box[0]) & (u <= box[1]) & (v >= box[2]) & (v <= box[3]) & (scratch[j] <= wNear);
      out[count] = j;
      count += int(in);
    }
    return count;
  }

  // A sample's position (its cell-ordered index j, as in the lists).
  Real u(int32_t j) const { return u_[size_t(j)]; }
  Real v(int32_t j) const { return v_[size_t(j)]; }

  // Monotone in u and v up to rounding, which the callers' widened
  // rectangles absorb; the samples are binned by it too.
  CellRange cells(Real u0, Real u1, Real v0, Real v1) const {
    // One vector division for the four warps.
    typedef Real R4 __attribute__((vector_size(4 * sizeof(Real))));
    typedef std::conditional_t<sizeof(Real) == 4, int32_t, int64_t> IntR;
    typedef IntR I4 __attribute__((vector_size(4 * sizeof(Real))));
    const R4 p = {u0, u1, v0, v1};
    const R4 a = p < Real(0) ? -p : p;
    const R4 s = (p / (Real(1) + a) + Real(1)) * halfBins_;
    I4 b = __builtin_convertvector(s, I4);
    b = b < 0 ? b - b : b;
    b = b > size_ - 1 ? b - b + (size_ - 1) : b;
    return {int(b[0]), int(b[1]), int(b[2]), int(b[3])};
  }

  // A small polygon's edge functions e_k = a u + b v + c, >= -tol inside
  // (either winding); a triangle repeats its last edge.
  struct SmallEdges {
    Real ea[4], eb[4], ec[4], tol[4];
    bool set(const Real* u, const Real* v, int nv, Real slackScale) {
      Real area = Real(0);
      for (int k = 0; k < nv; ++k) {
        const int j = k + 1 == nv ? 0 : k + 1;
        area += u[k] * v[j] - u[j] * v[k];
      }
      if (area == Real(0)) return false;
      const Real orient = area > Real(0) ? Real(1) : Real(-1);
      for (int k = 0; k < 4; ++k) {
        const int kk = k < nv ? k : nv - 1;
        const int j = kk + 1 == nv ? 0 : kk + 1;
        ea[k] = orient * (v[kk] - v[j]);
        eb[k] = orient * (u[j] - u[kk]);
        ec[k] = -(ea[k] * u[kk] + eb[k] * v[kk]);
        tol[k] = slackScale * (std::abs(ea[k]) + std::abs(eb[k])) *
                 (Real(1) + std::abs(u[kk]) + std::abs(v[kk]));
      }
      return true;
    }
    // Inside the edges and the rectangle box (u0, u1, v0, v1).
    template <typename V>
    auto inside(const V& U, const V& W, const Real* box) const {
      auto in = (U >= box[0]) & (U <= box[1]) & (W >= box[2]) & (W <= box[3]);
      for (int k = 0; k < 4; ++k) in &= planeAt(ea[k], eb[k], ec[k], U, W) >= -tol[k];
      return in;
    }
  };

  // Rasterises the convex polygon of edges e (inside the window; box: its
  // rectangle, widened by the slack) with depth w = aU u + aV v + aC (at
  // most wCap, its nearest vertex's), id[0] where side . (u, v, 1) >= 0 else
  // id[1], into the z-buffer (depth, ids: its order) and the copies, over
  // the cells `range`. Edges are inclusive within the slack, as the line
  // rasteriser's; the rectangle keeps a sliver seen edge-on from taking
  // samples along its line far beyond its ends. Returns the samples written.
  unsigned rasterizeSmall(Real* scratch, const CellRange& range, const SmallEdges& e,
                          const Real* box, Real aU, Real aV, Real aC, Real wCap, const Real* side,
                          const uint32_t* id, Real* zbuffer, uint32_t* ids) const {
    using V = typename simd::Lanes<Real>::V;
    using I = typename simd::Lanes<Real>::I;
    const I lanes = __builtin_convertvector(simd::Lanes<Real>::lanes(), I);
    Real* depth = scratch;
    Real* farthest = scratch + padded_;
    unsigned written = 0u;
    for (int r = range.r0; r <= range.r1; ++r) {
      const int cBegin = r * size_ + range.c0, cEnd = r * size_ + range.c1;
      const int end = start_[size_t(cEnd) + 1];
      bool wrote = false;
      for (int i = start_[size_t(cBegin)]; i < end; i += simd::kBlock) {
        const V U = simd::load<V>(u_.data() + i), W = simd::load<V>(v_.data() + i);
        const I in = (lanes < typename simd::Lanes<Real>::I{} + (end - i)) & e.inside(U, W, box);
        if (simd::laneBits(in) == 0u) continue;
        const V w = nearest(planeAt(aU, aV, aC, U, W), wCap);
        const V d = simd::load<V>(depth + i);
        const I nearer = in & (w > d);
        unsigned bits = simd::laneBits(nearer);
        if (bits == 0u) continue;
        const I sideA = planeAt(side[0], side[1], side[2], U, W) >= Real(0);
        simd::store(depth + i, nearer ? w : d);
        wrote = true;
        for (; bits != 0u; bits &= bits - 1u) {
          const int q = __builtin_ctz(bits);
          writeSample(sample_[size_t(i + q)], w[q], sideA[q] ? id[0] : id[1], zbuffer, ids);
          ++written;
        }
      }
      if (wrote) updateFarthest(farthest, cBegin, cEnd, depth);
    }
    return written;
  }

  // rasterizeSmall over the samples of a list (the leaf's) instead of
  // the cells: the same edge functions, rectangle and depth, so the same
  // samples are won.
  unsigned rasterizeList(Real* scratch, const int32_t* list, int n, const SmallEdges& e,
                         const Real* box, Real aU, Real aV, Real aC, Real wCap, const Real* side,
                         const uint32_t* id, Real* zbuffer, uint32_t* ids) const {
    using V = typename simd::Lanes<Real>::V;
    using I = typename simd::Lanes<Real>::I;
    const I lanes = __builtin_convertvector(simd::Lanes<Real>::lanes(), I);
    Real* depth = scratch;
    Real* farthest = scratch + padded_;
    unsigned written = 0u;
    for (int b = 0; b < n; b += simd::kBlock) {
      alignas(64) Real uu[simd::kBlock], vv[simd::kBlock], dd[simd::kBlock];
      for (int q = 0; q < simd::kBlock; ++q) {
        const size_t j = size_t(list[b + q < n ? b + q : n - 1]);
        uu[q] = u_[j];
        vv[q] = v_[j];
        dd[q] = depth[j];
      }
      const V U = simd::load<V>(uu), W = simd::load<V>(vv), d = simd::load<V>(dd);
      const V w = nearest(planeAt(aU, aV, aC, U, W), wCap);
      const I nearer =
          (lanes < typename simd::Lanes<Real>::I{} + (n - b)) & e.inside(U, W, box) & (w > d);
      unsigned bits = simd::laneBits(nearer);
      if (bits == 0u) continue;
      const I sideA = planeAt(side[0], side[1], side[2], U, W) >= Real(0);
      for (; bits != 0u; bits &= bits - 1u) {
        const int q = __builtin_ctz(bits);
        const int32_t j = list[b + q];
        const Real old = depth[j];
        depth[j] = w[q];
        writeSample(sample_[size_t(j)], w[q], sideA[q] ? id[0] : id[1], zbuffer, ids);
        // The cell's farthest changes only where this sample was it.
        const int32_t c = cell_[size_t(j)];
        if (old <= farthest[c]) updateFarthest(farthest, c, c, depth);
        ++written;
      }
    }
    return written;
  }

  // Copies the z-buffer's entries of the cells the rectangle touches.
  void refresh(Real* scratch, const Real* zbuffer, Real u0, Real u1, Real v0, Real v1) const {
    Real* depth = scratch;
    Real* farthest = scratch + padded_;
    const auto [c0, c1, r0, r1] = cells(u0, u1, v0, v1);
    for (int r = r0; r <= r1; ++r)
      for (int c = r * size_ + c0, cEnd = r * size_ + c1; c <= cEnd; ++c) {
        // The cell's farthest as its copies are made (an empty cell: the
        // largest Real, as farthestOf gives).
        Real m = std::numeric_limits<Real>::max();
        for (int i = start_[size_t(c)], end = start_[size_t(c) + 1]; i < end; ++i) {
          const Real d = zbuffer[sample_[size_t(i)]];
          depth[i] = d;
          m = d < m ? d : m;
        }
        farthest[c] = m;
      }
  }

  void updateFarthest(Real* farthest, int cBegin, int cEnd, const Real* depth) const {
    for (int c = cBegin; c <= cEnd; ++c) farthest[c] = farthestOf(depth, c);
  }

 private:
  // Calls f(i, bits) for each block of kBlock samples from i on, in the
  // rows' runs (rowSpan), bits: those inside the rectangle whose copy is no
  // nearer than wNear; stops, returning false, when f does.
  template <typename F>
  bool scanRectangle(const Real* scratch, const CellRange& range, Real u0, Real u1, Real v0,
                     Real v1, Real wNear, F&& f) const {
    using V = typename simd::Lanes<Real>::V;
    using I = typename simd::Lanes<Real>::I;
    const I lanes = __builtin_convertvector(simd::Lanes<Real>::lanes(), I);
    const Real* depth = scratch;
    for (int r = range.r0; r <= range.r1; ++r) {
      int begin, end;
      if (!rowSpan(scratch, r, range, wNear, begin, end)) continue;
      for (int i = begin; i < end; i += simd::kBlock) {
        const V u = simd::load<V>(u_.data() + i), v = simd::load<V>(v_.data() + i);
        const V d = simd::load<V>(depth + i);
        const I in = (u >= u0) & (u <= u1) & (v >= v0) & (v <= v1) & (d <= wNear) &
                     (lanes < typename simd::Lanes<Real>::I{} + (end - i));
        if (!f(i, simd::laneBits(in))) return false;
      }
    }
    return true;
  }
  // Row r's samples from the first to the last cell of `range` whose
  // farthest copy is no nearer than wNear, one contiguous run [begin, end)
  // (a row's cells are consecutive): scanned whole rather than cell by cell
  // (about 6 samples a cell, a part-filled block each). The cells passed
  // over inside the run hold no sample at or beyond wNear, so the callers'
  // depth test drops their samples; false if there is no such cell.
  bool rowSpan(const Real* scratch, int r, const CellRange& range, Real wNear, int& begin,
               int& end) const {
    const Real* farthest = scratch + padded_;
    int first = r * size_ + range.c0, last = r * size_ + range.c1;
    while (first <= last && farthest[first] > wNear) ++first;
    while (last >= first && farthest[last] > wNear) --last;
    if (first > last) return false;
    begin = start_[size_t(first)];
    end = start_[size_t(last) + 1];
    return true;
  }
  // The smallest w of cell c's copies (an empty cell: the largest Real, so it
  // is never looked into): its first kBlock at once, any more one by one.
  Real farthestOf(const Real* depth, int c) const {
    using V = typename simd::Lanes<Real>::V;
    using I = typename simd::Lanes<Real>::I;
    const int begin = start_[size_t(c)], n = start_[size_t(c) + 1] - begin;
    const I lanes = __builtin_convertvector(simd::Lanes<Real>::lanes(), I);
    V m = simd::load<V>(depth + begin);  // (the copies are padded by kBlock)
    m = lanes < typename simd::Lanes<Real>::I{} + n ? m : V{} + std::numeric_limits<Real>::max();
    const V half = __builtin_shufflevector(m, m, 4, 5, 6, 7, 0, 1, 2, 3);
    m = m < half ? m : half;
    const V quarter = __builtin_shufflevector(m, m, 2, 3, 0, 1, 6, 7, 4, 5);
    m = m < quarter ? m : quarter;
    Real r = m[0] < m[1] ? m[0] : m[1];
    for (int i = begin + simd::kBlock; i < begin + n; ++i) r = depth[i] < r ? depth[i] : r;
    return r;
  }
  // Sample `at` of the z-buffer won at depth w by triangle `seen`.
  static void writeSample(int32_t at, Real w, uint32_t seen, Real* zbuffer, uint32_t* ids) {
    zbuffer[at] = w;
    std::memcpy(ids + at, &seen, sizeof seen);  // (ids may live in a Real scratch)
  }
  // a u + b v + c, rounded the same in every caller (rasterizeSmall and
  // rasterizeList must take the same samples).
  template <typename V>
  static V planeAt(Real a, Real b, Real c, const V& U, const V& W) {
    return simd::fmadd(b, W, simd::fmadd(a, U, V{} + c));
  }
  // The plane's w, at most wCap: within the edge slack of a polygon seen
  // nearly edge-on the plane runs far nearer than any point of the polygon.
  template <typename V>
  static V nearest(const V& w, Real wCap) {
    return w < wCap ? w : V{} + wCap;
  }
  int size_ = 1;
  Real halfBins_ = Real(0.5);
  size_t padded_ = simd::kBlock;
  std::vector<int32_t> start_;   // size * size + 1: first cell-ordered index of each cell
  std::vector<Real> u_, v_;      // per cell-ordered sample (padded)
  std::vector<int32_t> sample_;  // cell-ordered index -> z-buffer index
  std::vector<int32_t> cell_;    // cell-ordered index -> its cell
  std::vector<Real> init_;       // scratch with nothing seen
};

}  // namespace gspm
