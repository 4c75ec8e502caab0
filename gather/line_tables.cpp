#include "gather/line_tables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>

#include "gather/projected_polygon.hpp"
#include "gather/simd_lanes.hpp"

namespace gspm {

namespace {

using projected::Edges;
using projected::kEdgeSlack;
using projected::slack;
using simd::I32;
using simd::kBlock;
using simd::laneBits;
using simd::Lanes;
using simd::load;
using simd::mask32;
using simd::store;
using simd::U32;

// The longest line for which a family is sampled span by span (Family::
// shortLines): up to it, testing every sample of the lines crossed beats
// finding each line's run (gather_bench Scheme/*: the dome's lines, at most
// 33 samples at 2113, and Sillion & Puech's up to 46 all gain).
constexpr uint32_t kShortLine = 64;

// The depth test of samples [i, iEnd] of one line, kBlock at a time (the
// arrays are padded; lanes past iEnd are written back unchanged):
// w = base + bCoef * along, nearer if w > depth; the triangle is idA where
// sBase + sB * along >= 0 (its side of a quad's diagonal), else idB.
template <typename Real, typename Int>
inline void depthTestRun(Int i, Int iEnd, Real base, Real bCoef, Real wCap, Real sBase, Real sB,
                         uint32_t idA, uint32_t idB, const Real* along, Real* depth, uint32_t* ids,
                         uint64_t& written) {
  using V = typename Lanes<Real>::V;
  using I = typename Lanes<Real>::I;
  const I lanes = __builtin_convertvector(Lanes<Real>::lanes(), I);
  const U32 a = U32{} + idA, b = U32{} + idB;
  for (; i <= iEnd; i += kBlock) {
    const V al = load<V>(along + i);
    const V w0 = base + bCoef * al;
    const V w = w0 < wCap ? w0 : V{} + wCap;
    const V d = load<V>(depth + i);
    const I nearer = (w > d) & (lanes <= iEnd - i);
    written += unsigned(__builtin_popcount(laneBits(nearer)));
    store(depth + i, nearer ? w : d);
    const I32 sideA = mask32((sBase + sB * al) >= Real(0));
    const U32 old = load<U32>(ids + i);
    store(ids + i, mask32(nearer) ? (sideA ? a : b) : old);
  }
}

// The depth test of samples [i, iEnd], which lie on the lines jb..jb+7 of a
// block, kBlock at a time: sample k, on line j = lineOf[k], is inside if its
// along-coordinate is within that line's [l, h]; w = base + bCoef * along
// with base, and the side of a quad's diagonal sBase, per line (lane j - jb).
template <typename Real, typename Int>
inline void depthTestSpan(Int i, Int iEnd, int jb, typename Lanes<Real>::V l,
                          typename Lanes<Real>::V h, typename Lanes<Real>::V base, Real bCoef,
                          Real wCap, typename Lanes<Real>::V sBase, Real sB, uint32_t idA,
                          uint32_t idB, const Real* along, const int32_t* lineOf, Real* depth,
                          uint32_t* ids, uint64_t& written) {
  using V = typename Lanes<Real>::V;
  using I = typename Lanes<Real>::I;
  const I lanes = __builtin_convertvector(Lanes<Real>::lanes(), I);
  const U32 a = U32{} + idA, b = U32{} + idB;
  for (; i <= iEnd; i += kBlock) {
    // Lane indices wrap modulo kBlock in the shuffle (past iEnd: masked).
    const I lane = __builtin_convertvector(load<I32>(lineOf + i) - jb, I);
    const V al = load<V>(along + i);
    const V w0 = __builtin_shuffle(base, lane) + bCoef * al;
    const V w = w0 < wCap ? w0 : V{} + wCap;
    const V d = load<V>(depth + i);
    const I nearer = (al >= __builtin_shuffle(l, lane)) & (al <= __builtin_shuffle(h, lane)) &
                     (w > d) & (lanes <= iEnd - i);
    const I32 sideA = mask32((__builtin_shuffle(sBase, lane) + sB * al) >= Real(0));
    written += unsigned(__builtin_popcount(laneBits(nearer)));
    // (Blends and whole stores: AVX2's masked stores measured slower here.)
    store(depth + i, nearer ? w : d);
    store(ids + i, mask32(nearer) ? (sideA ? a : b) : load<U32>(ids + i));
  }
}

// The first of a line's count sorted along-coordinates x that is >= key
// (lower_bound), or with kAbove that is > key (upper_bound), without
// data-dependent branches (the comparisons become conditional moves): the
// loop runs log2(count) times whatever the key, so it never mispredicts.
template <bool kAbove, typename Real, typename Int>
Int firstPast(const Real* x, Int count, Real key) {
  auto before = [key](Real value) { return kAbove ? value <= key : value < key; };
  const Real* base = x;
  for (Int len = count; len > 1;) {
    const Int half = len / 2;
    base = before(base[half]) ? base + half : base;
    len -= half;
  }
  return Int(base - x) + Int(count > 0 && before(*base));
}

// A set with two line families (the dome) as one family of vertical lines
// through all of its samples, if that costs few more lines (the dome at 145:
// 37 lines instead of 17 + 14; every line's samples sorted by v). Rasterised
// once per polygon instead of once per family, which is what small sets pay
// for. order: the gather's sample order -> the set's index.
std::optional<LineFamily> oneVerticalFamily(const SampleSet& set, std::vector<uint32_t>& order) {
  const LineFamily &vertical = set.lines(LineAxis::Vertical),
                   &horizontal = set.lines(LineAxis::Horizontal);
  if (horizontal.lines.empty()) return std::nullopt;
  const std::span<const Vec2> p = set.positions();
  std::vector<uint32_t> sorted(p.size());
  for (uint32_t i = 0; i < sorted.size(); ++i) sorted[i] = i;
  std::sort(sorted.begin(), sorted.end(), [&](uint32_t a, uint32_t b) {
    return p[a].x != p[b].x ? p[a].x < p[b].x : p[a].y < p[b].y;
  });
  LineFamily one;
  one.warpScale = vertical.warpScale;
  for (uint32_t k = 0; k < sorted.size(); ++k) {
    const Vec2 q = p[sorted[k]];
    if (one.lines.empty() || one.lines.back().position != q.x)
      one.lines.push_back(SampleLine{q.x, q.y, 0.0f, k, 0});
    ++one.lines.back().count;
  }
  const size_t twoFamilies = vertical.lines.size() + horizontal.lines.size();
  if (4 * one.lines.size() > 5 * twoFamilies) return std::nullopt;
  order = std::move(sorted);
  return one;
}

}  // namespace

template <typename Real>
LineTables<Real>::LineTables(const SampleSet& set, std::vector<uint32_t>& order) {
  along_.assign(set.size() + kBlock, Real(0));
  lineOf_.assign(set.size() + kBlock, 0);
  std::array<LineFamily, 2> families = {set.lines(LineAxis::Vertical),
                                        set.lines(LineAxis::Horizontal)};
  if (std::optional<LineFamily> one = oneVerticalFamily(set, order)) {
    families[0] = std::move(*one);
    families[1] = LineFamily{};
  }
  // Sample k of the gather's own order (the set's unless regrouped).
  auto position = [&](size_t k) { return set.positions()[order.empty() ? k : order[k]]; };
  for (int axis = 0; axis < 2; ++axis) {
    const LineFamily& src = families[size_t(axis)];
    Family& fam = families_[axis];
    fam.lines = int(src.lines.size());
    fam.warp = Real(src.warpScale);
    uint32_t longest = 0;
    for (const SampleLine& line : src.lines) {
      fam.position.push_back(Real(line.position));
      // One-sample lines count as evenly spaced with any step.
      const Real step = line.count == 1 ? Real(1) : Real(line.step);
      fam.first.push_back(Real(line.first));
      fam.invStep.push_back(step > Real(0) ? Real(1) / step : Real(0));
      fam.anyUneven |= !(step > Real(0));
      fam.last.push_back(Real(line.count - 1));
      fam.start.push_back(Int(line.firstIndex));
      for (uint32_t k = 0; k < line.count; ++k) {
        const Vec2 uv = position(line.firstIndex + k);
        along_[line.firstIndex + k] = Real(axis == 0 ? uv.y : uv.x);
        lineOf_[line.firstIndex + k] = int32_t(&line - src.lines.data());
      }
      longest = std::max(longest, line.count);
    }
    fam.shortLines = longest <= kShortLine;
    // Bins for the position -> line lookup, refined until no bin holds two
    // lines (the dome's lines are even in s: 4 bins a line suffice).
    for (int bins = std::max(16, 4 * fam.lines);; bins *= 2) {
      fam.halfBins = Real(bins) / Real(2);
      fam.binFirst.assign(size_t(bins), fam.lines);
      int previous = -1;
      fam.oneLinePerBin = true;
      for (int j = fam.lines - 1; j >= 0; --j) {
        const Real p = fam.position[size_t(j)];
        const int bin =
            std::clamp(int((p / (fam.warp + std::abs(p)) + Real(1)) * fam.halfBins), 0, bins - 1);
        fam.oneLinePerBin &= bin != previous;
        previous = bin;
        for (int b = bin; b >= 0 && fam.binFirst[size_t(b)] > j; --b) fam.binFirst[size_t(b)] = j;
      }
      if (fam.oneLinePerBin || bins >= (1 << 16)) break;
    }
    // Pad to whole blocks plus one: padding lines lie beyond every polygon
    // and hold no samples.
    const size_t padded = (size_t(fam.lines) / kBlock + 2) * kBlock;
    fam.position.resize(padded, std::numeric_limits<Real>::max());
    fam.first.resize(padded, Real(0));
    fam.invStep.resize(padded, Real(1));
    fam.last.resize(padded, Real(-1));
    fam.start.resize(padded, 0);
    fam.alongWithinPosition = true;
    for (const SampleLine& line : src.lines)
      for (uint32_t k = 0; k < line.count; ++k)
        if (std::abs(along_[line.firstIndex + k]) > std::abs(Real(line.position)))
          fam.alongWithinPosition = false;
  }
}

template <typename Real>
inline int LineTables<Real>::Family::lineAtOrAbove(Real p) const {
  // binFirst[b] is the first line whose own bin is >= b, with bins computed
  // by this same expression, so the lines before it lie below p (up to
  // rounding at a bin's edge, which the callers' slack absorbs).
  const int bin =
      std::clamp(int((p / (warp + std::abs(p)) + Real(1)) * halfBins), 0, int(binFirst.size()) - 1);
  int j = binFirst[size_t(bin)];
  // (position is padded past the last line with +max, so j = lines reads that.)
  if (oneLinePerBin) return j + int(position[size_t(j)] < p);
  while (j < lines && position[size_t(j)] < p) ++j;
  return j;
}

template <typename Real>
inline bool LineTables<Real>::Family::linesCrossed(const Real* a, const Real* b, int nv,
                                                   const std::array<Real, 4>& box, int& j0,
                                                   int& j1) const {
  const auto [amin, amax, bmin, bmax] = box;
  if (lines == 0) return false;
  if (alongWithinPosition) {
    // The dome's samples have |b| <= |a|: none lies in a polygon inside the
    // (convex) wedge b > |a| or b < -|a|, beyond the edge slack.
    using V = typename Lanes<Real>::V;
    using I = typename Lanes<Real>::I;
    const Real margin = Real(4) * kEdgeSlack<Real> * (Real(1) + std::max(-bmin, bmax));
    const V av = load<V>(a), bv = load<V>(b);  // kMaxClippedPolygonVertices = kBlock entries
    const V absA = av < Real(0) ? -av : av;
    const I used = __builtin_convertvector(Lanes<Real>::lanes(), I) < nv;
    const unsigned mask = laneBits(used);
    if (laneBits(used & (bv - absA > margin)) == mask ||
        laneBits(used & (-bv - absA > margin)) == mask)
      return false;
  }
  // Lines within the polygon's a-range (and a hair beyond it).
  const Real lowA = amin - slack<Real>(amin);
  const Real highA = amax + slack<Real>(amax);
  j0 = lineAtOrAbove(lowA);
  j1 = lineAtOrAbove(highA);
  j1 += position[size_t(j1)] <= highA;  // (padded with +max past the last line)
  return j0 < j1;
}

template <typename Real>
void LineTables<Real>::rasterize(const Real* u, const Real* v, int nv,
                                 const std::array<Real, 4>& box, const Affine<Real>& depthPlane,
                                 Real wCap, const Affine<Real>& side, const uint32_t* id,
                                 Real* depth, uint32_t* ids, uint64_t& written, Isa isa) const {
#if GSPM_HAVE_V3
  if (isa == Isa::X86_64_V3)
    return rasterizeV3(u, v, nv, box, depthPlane, wCap, side, id, depth, ids, written);
#endif
  (void)isa;
  rasterizeBaseline(u, v, nv, box, depthPlane, wCap, side, id, depth, ids, written);
}

template <typename Real>
void LineTables<Real>::rasterizeBaseline(const Real* u, const Real* v, int nv,
                                         const std::array<Real, 4>& box,
                                         const Affine<Real>& depthPlane, Real wCap,
                                         const Affine<Real>& side, const uint32_t* id, Real* depth,
                                         uint32_t* ids, uint64_t& written) const {
  rasterizeWith(u, v, nv, box, depthPlane, wCap, side, id, depth, ids, written);
}

template <typename Real>
GSPM_TARGET_V3 void LineTables<Real>::rasterizeV3(const Real* u, const Real* v, int nv,
                                                  const std::array<Real, 4>& box,
                                                  const Affine<Real>& depthPlane, Real wCap,
                                                  const Affine<Real>& side, const uint32_t* id,
                                                  Real* depth, uint32_t* ids,
                                                  uint64_t& written) const {
  rasterizeWith(u, v, nv, box, depthPlane, wCap, side, id, depth, ids, written);
}

template <typename Real>
inline void LineTables<Real>::rasterizeWith(const Real* u, const Real* v, int nv,
                                            const std::array<Real, 4>& box,
                                            const Affine<Real>& depthPlane, Real wCap,
                                            const Affine<Real>& side, const uint32_t* id,
                                            Real* depth, uint32_t* ids, uint64_t& written) const {
  // The horizontal family sees (v, u): its planes with a and b swapped.
  const std::array<Real, 4> boxVU = {box[2], box[3], box[0], box[1]};
  int j[2][2] = {};
  const bool cross0 = families_[0].linesCrossed(u, v, nv, box, j[0][0], j[0][1]);
  const bool cross1 = families_[1].linesCrossed(v, u, nv, boxVU, j[1][0], j[1][1]);
  if (!cross0 && !cross1) return;
  Edges<Real> uv, vu;  // both families' edges in one pass
  Edges<Real>::build(u, v, nv, cross0 ? &uv : nullptr, cross1 ? &vu : nullptr);
  if (cross0)
    rasterizeFamily(families_[0], uv, box, j[0][0], j[0][1], depthPlane, wCap, side, id, depth, ids,
                    written);
  if (cross1)
    rasterizeFamily(families_[1], vu, boxVU, j[1][0], j[1][1],
                    Affine<Real>{depthPlane.b, depthPlane.a, depthPlane.c}, wCap,
                    Affine<Real>{side.b, side.a, side.c}, id, depth, ids, written);
}

// Samples the projected convex polygon (a_k, b_k) on the lines of one family:
// a is the coordinate across the lines (u for vertical lines), b along them.
template <typename Real>
void LineTables<Real>::rasterizeFamily(const Family& fam, const Edges<Real>& edges,
                                       const std::array<Real, 4>& box, int j0, int j1,
                                       const Affine<Real>& depthPlane, Real wCap,
                                       const Affine<Real>& side, const uint32_t* id, Real* depth,
                                       uint32_t* ids, uint64_t& written) const {
  const Real* pos = fam.position.data();
  const int lines = fam.lines;
  const auto [amin, amax, bmin, bmax] = box;
  // Of the lines crossed, the dome's hold samples only where |b| <= |a|:
  // skip the lines nearer to a = 0 than the polygon is to b = 0 (not on
  // short lines: their spans are cheaper than the two extra line searches,
  // 3-6% faster from 365 to 2113 without them).
  int ranges[2][2] = {{j0, j1}, {j1, j1}};
  if (fam.alongWithinPosition && !fam.shortLines) {
    const Real gap = (bmin > Real(0)   ? bmin
                      : bmax < Real(0) ? -bmax
                                       : Real(0)) *
                     (Real(1) - kEdgeSlack<Real>);
    if (gap > Real(0)) {
      const int neg = fam.lineAtOrAbove(-gap);  // lines before it: position < -gap
      int negEnd = neg + (neg < lines && pos[neg] <= -gap);
      const int posBegin = fam.lineAtOrAbove(gap);
      ranges[0][1] = std::min(j1, negEnd);
      ranges[1][0] = std::max(j0, posBegin);
      ranges[1][1] = j1;
      if (ranges[0][0] >= ranges[0][1] && ranges[1][0] >= ranges[1][1]) return;
    }
  }

  // Lines in blocks of kBlock: each line's interval [lo, hi], computed
  // across the block's lines at once (GCC's vector extensions: one AVX
  // register or two SSE ones for float); then either one span over the
  // block's samples (short lines) or each line's contiguous index range and
  // the depth tests of its run, kBlock samples at a time.
  using V = typename Lanes<Real>::V;
  using I = typename Lanes<Real>::I;
  const Real* along = along_.data();
  const V lanes = Lanes<Real>::lanes();
  for (const auto& range : ranges) {
    for (int jb = range[0]; jb < range[1]; jb += kBlock) {
      const V p = load<V>(pos + jb);  // padded: reading past the last line is safe
      V l, h;
      I nonEmpty;
      edges.interval(p, l, h, nonEmpty);
      if (fam.shortLines) {
        // Every sample of the block's lines, each tested against its line's
        // interval. The span comes from the tables alone, not from the
        // intervals (which are not empty on the lines crossed, up to the
        // slack): so the loop's bounds are known early and the CPU runs
        // ahead while the intervals are computed (measured 15% faster at 145
        // samples than trimming the span to the lines or runs found).
        const int jLast = std::min(jb + kBlock, range[1]) - 1;
        depthTestSpan<Real, Int>(
            fam.start[size_t(jb)], fam.start[size_t(jLast)] + Int(fam.last[size_t(jLast)]), jb, l,
            h, depthPlane.a * p + depthPlane.c, depthPlane.b, wCap, side.a * p + side.c, side.b,
            id[0], id[1], along, lineOf_.data(), depth, ids, written);
        continue;
      }
      const V first = load<V>(fam.first.data() + jb);
      const V inv = load<V>(fam.invStep.data() + jb);
      const V last = load<V>(fam.last.data() + jb);
      V x0 = (l - first) * inv, x1 = (h - first) * inv;
      const I ok = (lanes < Real(range[1] - jb)) & nonEmpty & (x1 >= Real(0)) & (x0 <= last);
      x0 = x0 > Real(0) ? x0 : p * Real(0);
      x1 = x1 < last ? x1 : last;
      x1 = x1 > Real(0) ? x1 : p * Real(0);
      // ceil and floor of non-negative values by truncation.
      const I t0 = __builtin_convertvector(x0, I);
      const I i0 = t0 - (__builtin_convertvector(t0, V) < x0);  // true is -1
      const I i1 = __builtin_convertvector(x1, I);
      const I start = load<I>(fam.start.data() + jb);
      const I s0 = ok ? start + i0 : start - start + 1;
      const I s1 = ok ? start + i1 : start - start;
      // Only the lines with samples to test (uneven lines: every non-empty
      // one, for the binary search below), as a bit mask.
      const I live = (lanes < Real(range[1] - jb)) & (fam.anyUneven ? nonEmpty : (s0 <= s1));
      for (unsigned bits = laneBits(live); bits != 0u; bits &= bits - 1u) {
        const int q = __builtin_ctz(bits);
        Int i = s0[q], iEnd = s1[q];
        if (fam.anyUneven) {
          const int j = jb + q;
          if (!(fam.invStep[size_t(j)] >
                Real(0))) {  // uneven line: binary search of its sorted coordinates
            const Real* begin = along + fam.start[size_t(j)];
            const Int count = Int(fam.last[size_t(j)]) + 1;
            i = fam.start[size_t(j)] + firstPast<false>(begin, count, l[q]);
            iEnd = fam.start[size_t(j)] + firstPast<true>(begin, count, h[q]) - 1;
          }
        }
        if (i > iEnd) continue;
        const Real pq = p[q];
        depthTestRun<Real, Int>(i, iEnd, depthPlane.a * pq + depthPlane.c, depthPlane.b, wCap,
                                side.a * pq + side.c, side.b, id[0], id[1], along, depth, ids,
                                written);
      }
    }
  }
}

template class LineTables<float>;
template class LineTables<double>;

}  // namespace gspm
