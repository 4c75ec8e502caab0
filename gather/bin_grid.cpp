#include "gather/bin_grid.hpp"

#include <algorithm>
#include <cmath>

#include "gather/projected_polygon.hpp"
#include "gather/simd_lanes.hpp"

namespace gspm {

namespace {
using projected::Edges;
using projected::extent;
using projected::slack;
using simd::I32;
using simd::kBlock;
using simd::laneBits;
using simd::Lanes;
using simd::load;
using simd::mask32;
using simd::store;
using simd::U32;
}  // namespace

template <typename Real>
BinGrid<Real>::BinGrid(const SampleSet& set, std::vector<uint32_t>& order) {
  // Bins even in s = p / (1 + |p|) (the angle's tangent warped to (-1, 1)),
  // about six samples to a bin.
  const size_t n = set.size();
  size_ = std::max(1, int(std::ceil(std::sqrt(double(n) / 6.0))));
  warp_ = Real(1);
  halfBins_ = Real(size_) / Real(2);
  std::vector<int32_t> binOfSample(n);
  start_.assign(size_t(size_) * size_t(size_) + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    const Vec2 uv = set.positions()[i];
    binOfSample[i] = binOf(Real(uv.y)) * size_ + binOf(Real(uv.x));
    ++start_[size_t(binOfSample[i]) + 1];
  }
  for (size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
  u_.assign(n + kBlock, Real(0));
  v_.assign(n + kBlock, Real(0));
  order.assign(n, 0);
  std::vector<int32_t> fill(start_.begin(), start_.end() - 1);
  for (size_t i = 0; i < n; ++i) {
    const size_t j = size_t(fill[size_t(binOfSample[i])]++);
    u_[j] = Real(set.positions()[i].x);
    v_[j] = Real(set.positions()[i].y);
    order[j] = uint32_t(i);
  }
}

template <typename Real>
int BinGrid<Real>::binOf(Real p) const {
  return std::clamp(int((p / (warp_ + std::abs(p)) + Real(1)) * halfBins_), 0, size_ - 1);
}

// Samples the projected convex polygon (u_k, v_k) through the bin grid of a
// set without order: every sample in the bins its bounding rectangle
// overlaps, kBlock at a time, inside by the vertical family's rule (its
// interval in v at the sample's u, edges inclusive within the slack).
template <typename Real>
void BinGrid<Real>::rasterize(const Real* u, const Real* v, int nv, const Affine<Real>& depthPlane,
                              Real wCap, const Affine<Real>& side, const uint32_t* id, Real* depth,
                              uint32_t* ids, uint64_t& written, Isa isa) const {
#if GSPM_HAVE_V3
  if (isa == Isa::X86_64_V3)
    return rasterizeV3(u, v, nv, depthPlane, wCap, side, id, depth, ids, written);
#endif
  (void)isa;
  rasterizeBaseline(u, v, nv, depthPlane, wCap, side, id, depth, ids, written);
}

template <typename Real>
void BinGrid<Real>::rasterizeBaseline(const Real* u, const Real* v, int nv,
                                      const Affine<Real>& depthPlane, Real wCap,
                                      const Affine<Real>& side, const uint32_t* id, Real* depth,
                                      uint32_t* ids, uint64_t& written) const {
  rasterizeWith(u, v, nv, depthPlane, wCap, side, id, depth, ids, written);
}

template <typename Real>
GSPM_TARGET_V3 void BinGrid<Real>::rasterizeV3(const Real* u, const Real* v, int nv,
                                               const Affine<Real>& depthPlane, Real wCap,
                                               const Affine<Real>& side, const uint32_t* id,
                                               Real* depth, uint32_t* ids,
                                               uint64_t& written) const {
  rasterizeWith(u, v, nv, depthPlane, wCap, side, id, depth, ids, written);
}

template <typename Real>
inline void BinGrid<Real>::rasterizeWith(const Real* u, const Real* v, int nv,
                                         const Affine<Real>& depthPlane, Real wCap,
                                         const Affine<Real>& side, const uint32_t* id, Real* depth,
                                         uint32_t* ids, uint64_t& written) const {
  using V = typename Lanes<Real>::V;
  using I = typename Lanes<Real>::I;
  const auto [umin, umax, vmin, vmax] = extent(u, v, nv);
  // Twice the slack: a bin's edge is computed with rounding too.
  const int c0 = binOf(umin - Real(2) * slack<Real>(umin)),
            c1 = binOf(umax + Real(2) * slack<Real>(umax));
  const int r0 = binOf(vmin - Real(2) * slack<Real>(vmin)),
            r1 = binOf(vmax + Real(2) * slack<Real>(vmax));
  const Edges<Real> edges(u, v, nv);
  const I lanes = __builtin_convertvector(Lanes<Real>::lanes(), I);
  const U32 a = U32{} + id[0], b = U32{} + id[1];
  for (int r = r0; r <= r1; ++r) {
    const int end = start_[size_t(r * size_ + c1 + 1)];
    for (int i = start_[size_t(r * size_ + c0)]; i < end; i += kBlock) {
      const V pu = load<V>(u_.data() + i), pv = load<V>(v_.data() + i);
      V l, h;
      I ok;
      edges.interval(pu, l, h, ok);
      const V w0 = (depthPlane.a * pu + depthPlane.c) + depthPlane.b * pv;
      const V w = w0 < wCap ? w0 : V{} + wCap;
      const V d = load<V>(depth + i);
      const I nearer = ok & (pv >= l) & (pv <= h) & (w > d) & (lanes < Int(end - i));
      written += unsigned(__builtin_popcount(laneBits(nearer)));
      store(depth + i, nearer ? w : d);
      const I32 sideA = mask32(((side.a * pu + side.c) + side.b * pv) >= Real(0));
      const U32 old = load<U32>(ids + i);
      store(ids + i, mask32(nearer) ? (sideA ? a : b) : old);
    }
  }
}

template class BinGrid<float>;
template class BinGrid<double>;

}  // namespace gspm
