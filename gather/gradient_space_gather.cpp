#include "gather/gradient_space_gather.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstring>
#include <iterator>
#include <map>
#include <optional>
#include <span>
#include <tuple>

#include "engine/error.hpp"
#include "gather/sample_coverage.hpp"
#include "gather/sample_window_clip.hpp"
#include "gather/simd_lanes.hpp"

namespace gspm {

namespace {

// Guard on the plane offset c, only against division by zero (DESIGN.md 2.2):
// a polygon whose plane passes within eps of o is still projected.
template <typename Real>
constexpr Real kTinyOffset = Real(1e-30);

// Samples within rounding of a polygon's edge count as inside (Embree's
// edge tests are inclusive too): without it a sample exactly on a silhouette
// edge, such as the apex under the ceiling's edge at a floor point touching a
// wall, is seen or not by chance. Relative to the coordinate, absolute near 0.
// No wider than that: near the horizon a face seen edge-on projects to a
// sliver not much wider than the slack, and 16 eps took samples that pass
// beside a box's silhouette (0.2 of a dark point's irradiance on the
// occlusion box, against rays); 2 eps agrees with rays better on every scale
// scene (docs/gather.md).
template <typename Real>
constexpr Real kEdgeSlack = Real(2) * std::numeric_limits<Real>::epsilon();

using simd::F32;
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

template <typename Real>
Real clampTo(Real x, Real bound) {  // also maps NaN to -bound
  return x > -bound ? (x < bound ? x : bound) : -bound;
}

// The edge slack at x, relative to |x| and absolute near 0; x is a Real or
// kBlock lanes of one.
template <typename Real, typename T>
T slack(const T& x) {
  return kEdgeSlack<Real> * (Real(1) + (x < Real(0) ? -x : x));
}

}  // namespace

// The projected polygon's edges as b = alpha + beta a over their a-span (a
// hair wider), clamped to their b-extent; an edge along a line (da = 0) gives
// its whole extent. interval() gives the polygon's [lo, hi] in b at kBlock
// values of a at once (empty, lo > hi, where no edge spans a).
template <typename Real>
struct GradientSpaceGather<Real>::Edges {
  using V = typename Lanes<Real>::V;
  using I = typename Lanes<Real>::I;
  Real alphaLo[kMaxClippedPolygonVertices], alphaHi[kMaxClippedPolygonVertices],
      beta[kMaxClippedPolygonVertices];
  Real min[kMaxClippedPolygonVertices], max[kMaxClippedPolygonVertices];
  Real from[kMaxClippedPolygonVertices], to[kMaxClippedPolygonVertices];
  int count = 0;
  bool anyAlong = false;  // an edge along a line (da = 0)

  Edges() = default;
  Edges(const Real* a, const Real* b, int nv) { build(a, b, nv, this, nullptr); }

  // The edges in (a, b) into ab and those in (b, a) into ba (either may be
  // null), all at once, one per lane: a and b hold kMaxClippedPolygonVertices
  // = kBlock entries (the ones past nv initialised, unused).
  [[gnu::always_inline]] static void build(const Real* a, const Real* b, int nv, Edges* ab,
                                           Edges* ba) {
    static_assert(kMaxClippedPolygonVertices == kBlock);
    const I lane = __builtin_convertvector(Lanes<Real>::lanes(), I);
    const I next = lane + 1 == nv ? lane - lane : lane + 1;
    const V a0 = load<V>(a), b0 = load<V>(b);
    const V a1 = __builtin_shuffle(a0, next), b1 = __builtin_shuffle(b0, next);
    const I used = lane < nv;
    if (ab) ab->set(a0, b0, a1, b1, used, nv);
    if (ba) ba->set(b0, a0, b1, a1, used, nv);
    // interval() broadcasts each edge's values from memory (one instruction
    // each); without this the compiler keeps them in registers and extracts
    // every lane with two shuffles.
    asm volatile("" ::: "memory");
  }

  // Edge k from (a0[k], b0[k]) to (a1[k], b1[k]).
  [[gnu::always_inline]] void set(const V& a0, const V& b0, const V& a1, const V& b1, const I& used,
                                  int nv) {
    count = nv;
    const V ea = a0 < a1 ? a0 : a1, eb = a0 < a1 ? a1 : a0;
    const V fa = b0 < b1 ? b0 : b1, fb = b0 < b1 ? b1 : b0;
    store(from, ea - slack<Real>(ea));
    store(to, eb + slack<Real>(eb));
    store(min, fa);
    store(max, fb);
    const V da = a1 - a0;
    const I along = da == Real(0);
    const V slope = along ? a0 * Real(0) : (b1 - b0) / (along ? a0 * Real(0) + Real(1) : da);
    const V alpha = b0 - slope * a0;
    store(beta, slope);
    store(alphaLo, along ? fa : alpha);
    store(alphaHi, along ? fb : alpha);
    anyAlong = laneBits(along & used) != 0u;
  }

  // [lo - slack, hi + slack] at a = p; ok: not empty.
  void interval(const V& p, V& l, V& h, I& ok) const {
    V lo = p * Real(0) + std::numeric_limits<Real>::max();
    V hi = p * Real(0) - std::numeric_limits<Real>::max();
    if (anyAlong) {
      for (int k = 0; k < count; ++k) {
        const V cmin = p * Real(0) + min[k], cmax = p * Real(0) + max[k];
        V vl = alphaLo[k] + beta[k] * p, vh = alphaHi[k] + beta[k] * p;
        vl = vl < cmin ? cmin : vl;
        vl = vl > cmax ? cmax : vl;
        vh = vh < cmin ? cmin : vh;
        vh = vh > cmax ? cmax : vh;
        const I in = (p >= from[k]) & (p <= to[k]);
        lo = in & (vl < lo) ? vl : lo;
        hi = in & (vh > hi) ? vh : hi;
      }
    } else {  // the same with alphaLo = alphaHi: one value per edge
      for (int k = 0; k < count; ++k) {
        const V cmin = p * Real(0) + min[k], cmax = p * Real(0) + max[k];
        V x = alphaLo[k] + beta[k] * p;
        x = x < cmin ? cmin : x;
        x = x > cmax ? cmax : x;
        const I in = (p >= from[k]) & (p <= to[k]);
        lo = in & (x < lo) ? x : lo;
        hi = in & (x > hi) ? x : hi;
      }
    }
    ok = lo <= hi;
    l = lo - slack<Real>(lo);
    h = hi + slack<Real>(hi);
  }
};

namespace {

// The depth test of samples [i, iEnd] of one line, kBlock at a time (the
// arrays are padded; lanes past iEnd are written back unchanged):
// w = base + bCoef * along, nearer if w > depth; the triangle is idA where
// sBase + sB * along >= 0 (its side of a quad's diagonal), else idB.
template <typename Real, typename Int>
inline void depthTestRun(Int i, Int iEnd, Real base, Real bCoef, Real wCap, Real sBase, Real sB,
                         uint32_t idA,
                         uint32_t idB, const Real* along, Real* depth, uint32_t* ids,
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
                          Real wCap, typename Lanes<Real>::V sBase, Real sB, uint32_t idA, uint32_t idB,
                          const Real* along, const int32_t* lineOf, Real* depth, uint32_t* ids,
                          uint64_t& written) {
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

// The bounding rectangle of a projected polygon: min and max of a, then of b.
template <typename Real>
[[gnu::always_inline]] inline std::array<Real, 4> extent(const Real* a, const Real* b, int nv) {
  std::array<Real, 4> e = {a[0], a[0], b[0], b[0]};
  for (int k = 1; k < nv; ++k) {
    e[0] = std::min(e[0], a[k]);
    e[1] = std::max(e[1], a[k]);
    e[2] = std::min(e[2], b[k]);
    e[3] = std::max(e[3], b[k]);
  }
  return e;
}

// A rectangle widened by twice the edge slack: it holds every sample a
// polygon with that rectangle may take.
template <typename Real>
inline std::array<Real, 4> widened(const std::array<Real, 4>& e) {
  const Real pad = Real(2) * kEdgeSlack<Real>;
  return {e[0] - pad * (Real(1) + std::abs(e[0])), e[1] + pad * (Real(1) + std::abs(e[1])),
          e[2] - pad * (Real(1) + std::abs(e[2])), e[3] + pad * (Real(1) + std::abs(e[3]))};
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

}  // namespace

template <typename Real>
inline int GradientSpaceGather<Real>::Family::lineAtOrAbove(Real p) const {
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
int GradientSpaceGather<Real>::BinGrid::binOf(Real p) const {
  return std::clamp(int((p / (warp + std::abs(p)) + Real(1)) * halfBins), 0, size - 1);
}

template <typename Real>
size_t GradientSpaceGather<Real>::quadCount() const {
  return size_t(std::count_if(polygons_.begin(), polygons_.end(),
                              [](const Polygon& p) { return p.count == 4; }));
}

namespace {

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
GradientSpaceGather<Real>::GradientSpaceGather(const Scene& scene,
                                               std::shared_ptr<const SampleSet> samplesIn,
                                               Walk walkMode)
    : Gather(std::move(samplesIn)) {
  const SampleSet& set = samples();
  wide_ = widenedWindow(Real(set.window()));
  ordered_ = set.lineOrdered();
  // The gather's sample order -> the set's index; empty if they are the same.
  std::vector<uint32_t> order;

  if (ordered_) {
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
  } else {
    // Bins even in s = p / (1 + |p|) (the angle's tangent warped to (-1, 1)),
    // about six samples to a bin.
    BinGrid& g = bins_;
    const size_t n = set.size();
    g.size = std::max(1, int(std::ceil(std::sqrt(double(n) / 6.0))));
    g.warp = Real(1);
    g.halfBins = Real(g.size) / Real(2);
    std::vector<int32_t> binOfSample(n);
    g.start.assign(size_t(g.size) * size_t(g.size) + 1, 0);
    for (size_t i = 0; i < n; ++i) {
      const Vec2 uv = set.positions()[i];
      binOfSample[i] = g.binOf(Real(uv.y)) * g.size + g.binOf(Real(uv.x));
      ++g.start[size_t(binOfSample[i]) + 1];
    }
    for (size_t b = 1; b < g.start.size(); ++b) g.start[b] += g.start[b - 1];
    g.u.assign(n + kBlock, Real(0));
    g.v.assign(n + kBlock, Real(0));
    order.assign(n, 0);
    std::vector<int32_t> fill(g.start.begin(), g.start.end() - 1);
    for (size_t i = 0; i < n; ++i) {
      const size_t j = size_t(fill[size_t(binOfSample[i])]++);
      g.u[j] = Real(set.positions()[i].x);
      g.v[j] = Real(set.positions()[i].y);
      order[j] = uint32_t(i);
    }
  }

  // The set's index -> the gather's, padded with a valid index.
  if (!order.empty()) {
    inverse_.assign(order.size() + kBlock, 0);
    for (size_t j = 0; j < order.size(); ++j) inverse_[order[j]] = int32_t(j);
  }

  // The polygons, in the hierarchy's leaf order where there is one.
  const std::vector<SoupPolygon> soup = buildPolygonSoup(scene);
  if (walkMode != Walk::Auto || soup.size() > kFlatPolygons) {
    std::vector<PolygonBox> boxes(soup.size());
    for (size_t k = 0; k < soup.size(); ++k) {
      boxes[k] = {soup[k].vertex[0], soup[k].vertex[0]};
      for (uint32_t j = 1; j < soup[k].count; ++j) {
        boxes[k].lo = glm::min(boxes[k].lo, soup[k].vertex[j]);
        boxes[k].hi = glm::max(boxes[k].hi, soup[k].vertex[j]);
      }
    }
    hierarchy_ = PolygonHierarchy(boxes);
  }
  cull_ = walkMode != Walk::Unculled && !hierarchy_.nodes().empty();
  polygons_.reserve(soup.size());
  for (size_t k = 0; k < soup.size(); ++k) {
    const SoupPolygon& sp = soup[hierarchy_.nodes().empty() ? k : hierarchy_.order()[k]];
    Polygon poly{};
    for (int j = 0; j < 4; ++j) {
      vx_.push_back(Real(sp.vertex[j].x));
      vy_.push_back(Real(sp.vertex[j].y));
      vz_.push_back(Real(sp.vertex[j].z));
    }
    poly.normal = V3(sp.normal);
    poly.planeVertex = sp.planeVertex;
    poly.id[0] = sp.id[0];
    poly.id[1] = sp.id[1];
    poly.count = sp.count;
    polygons_.push_back(poly);
  }
  for (std::vector<Real>* c : {&vx_, &vy_, &vz_}) c->resize(c->size() + kBlock, Real(0));

  // What the walk asks of the z-buffer, in the gather's own sample order
  // (also with culling off: small polygons are rasterised through it).
  if (!hierarchy_.nodes().empty()) {
    std::vector<Vec2> own(set.size());
    for (size_t k = 0; k < own.size(); ++k) own[k] = set.positions()[order.empty() ? k : order[k]];
    coverage_ = std::make_unique<SampleCoverage<Real>>(own);
  }
}

template <typename Real>
GradientSpaceGather<Real>::~GradientSpaceGather() = default;

template <typename Real>
size_t GradientSpaceGather<Real>::bytes() const {
  return polygons_.size() * sizeof(Polygon) + 3 * vx_.size() * sizeof(Real) + hierarchy_.bytes() +
         hierarchy_.order().size() * sizeof(uint32_t);
}

template <typename Real>
std::string_view GradientSpaceGather<Real>::name() const {
  return sizeof(Real) == sizeof(float) ? "projection" : "projection-double";
}

template <typename Real>
inline bool GradientSpaceGather<Real>::Family::linesCrossed(const Real* a, const Real* b, int nv,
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

// Samples the projected convex polygon (a_k, b_k) on the lines of one family:
// a is the coordinate across the lines (u for vertical lines), b along them.
template <typename Real>
inline void GradientSpaceGather<Real>::rasterize(const Family& fam, const Edges& edges,
                                                 const std::array<Real, 4>& box, int j0, int j1,
                                                 const Affine& depthPlane, Real wCap,
                                                 const Affine& side, const uint32_t* id,
                                                 Real* depth, uint32_t* ids,
                                                 uint64_t& written) const {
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
  // across the block's lines at once (GCC/Clang vector extensions: one AVX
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
        depthTestSpan<Real, Int>(fam.start[size_t(jb)],
                                 fam.start[size_t(jLast)] + Int(fam.last[size_t(jLast)]), jb, l, h,
                                 depthPlane.a * p + depthPlane.c, depthPlane.b, wCap,
                                 side.a * p + side.c,
                                 side.b, id[0], id[1], along, lineOf_.data(), depth, ids, written);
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

// Samples the projected convex polygon (u_k, v_k) through the bin grid of a
// set without order: every sample in the bins its bounding rectangle
// overlaps, kBlock at a time, inside by the vertical family's rule (its
// interval in v at the sample's u, edges inclusive within the slack).
template <typename Real>
void GradientSpaceGather<Real>::rasterizeBins(const Real* u, const Real* v, int nv,
                                              const Affine& depthPlane, Real wCap,
                                              const Affine& side, const uint32_t* id, Real* depth,
                                              uint32_t* ids, uint64_t& written) const {
  using V = typename Lanes<Real>::V;
  using I = typename Lanes<Real>::I;
  const BinGrid& g = bins_;
  const auto [umin, umax, vmin, vmax] = extent(u, v, nv);
  // Twice the slack: a bin's edge is computed with rounding too.
  const int c0 = g.binOf(umin - Real(2) * slack<Real>(umin)),
            c1 = g.binOf(umax + Real(2) * slack<Real>(umax));
  const int r0 = g.binOf(vmin - Real(2) * slack<Real>(vmin)),
            r1 = g.binOf(vmax + Real(2) * slack<Real>(vmax));
  const Edges edges(u, v, nv);
  const I lanes = __builtin_convertvector(Lanes<Real>::lanes(), I);
  const U32 a = U32{} + id[0], b = U32{} + id[1];
  for (int r = r0; r <= r1; ++r) {
    const int end = g.start[size_t(r * g.size + c1 + 1)];
    for (int i = g.start[size_t(r * g.size + c0)]; i < end; i += kBlock) {
      const V pu = load<V>(g.u.data() + i), pv = load<V>(g.v.data() + i);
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

// One gather point: its frame, its buffers and what it has done so far.
template <typename Real>
struct GradientSpaceGather<Real>::View {
  V3 o, t, b, n;
  V3 columnSum;  // |t_i| + |b_i| + |n_i|: a world axis' largest reach in the frame
  Real* depth;
  uint32_t* ids;
  Real* coverage;  // SampleCoverage's scratch, or null without one
  // The samples that the leaf being projected may still win (SampleCoverage
  // cell-ordered indices), or null: then the grid is asked.
  const int32_t* list = nullptr;
  int listCount = 0;
  GatherWork work;
};

namespace {

// Node boxes are projected in float from float vertex positions; their
// corners' rounding is below kBoxRounding times the box's reach from o.
// (about 8 roundings of float).
template <typename Real>
constexpr Real kBoxRounding = Real(1.0 / (1 << 20));
// A box with a corner this close to the horizon, relative to its reach, is
// opened rather than projected: its corners' u, v are too uncertain there
// (beyond 89 degrees, past every set's window).
template <typename Real>
constexpr Real kGrazing = Real(64);
// A projected box's rectangle is widened by this much of (1 + |edge|):
// its and the polygons' rounding is below 1e-6 (reach / z) (1 + |u|), so
// below 6.4e-5 (1 + |u|) short of kGrazing.
template <typename Real>
constexpr Real kRectMargin = Real(1.0 / 4096);
// And its nearest depth made nearer by this factor, beyond the rounding of
// a polygon's w.
template <typename Real>
constexpr Real kDepthMargin = Real(1.0 / 4096);
// A polygon inside the window whose rectangle touches at most this many
// cells of the coverage grid is rasterised through the grid's few samples
// rather than by lines.
constexpr int kSmallPolygonCells = 16;
// A node whose rectangle holds at most this many samples that it may still
// win carries them as a list to its children and leaves, which then test
// those samples instead of asking the grid.
constexpr int kListMax = 32;
// Rectangles of more cells than this are not listed (kListMax samples
// fill about kListMax / SampleCoverage::kPerCell cells).
constexpr int kListCells = 8;

}  // namespace

// A polygon's plane m . p = c in the frame as w(u, v) = (m . (u, v, 1)) / c
// = aU u + aV v + aC, and for a quad its diagonal P-Q: the plane through o,
// P and Q, oriented to be positive on R_A's side (triangle A).
template <typename Real>
inline typename GradientSpaceGather<Real>::Plane GradientSpaceGather<Real>::planeOf(
    size_t k, const V3* p, const View& view) const {
  const Polygon& poly = polygons_[k];
  Plane pl;
  const size_t at = 4 * k + poly.planeVertex;
  const V3 d0 = V3(vx_[at], vy_[at], vz_[at]) - view.o;
  const Real c = glm::dot(poly.normal, d0);
  pl.ok = std::abs(c) > kTinyOffset<Real>;
  const Real invC = Real(1) / c;
  pl.aU = glm::dot(poly.normal, view.t) * invC;
  pl.aV = glm::dot(poly.normal, view.b) * invC;
  pl.aC = glm::dot(poly.normal, view.n) * invC;
  pl.diag = V3(Real(0), Real(0), Real(1));
  if (poly.count == 4) {
    pl.diag = glm::cross(p[0], p[2]);
    if (glm::dot(pl.diag, p[1]) < Real(0)) pl.diag = -pl.diag;
  }
  return pl;
}

template <typename Real>
void GradientSpaceGather<Real>::toFrame(size_t first, size_t count, const View& view, Real* x,
                                        Real* y, Real* z) const {
  using V = typename Lanes<Real>::V;
  const V3 o = view.o, t = view.t, b = view.b, n = view.n;
  for (size_t i = 4 * first, end = 4 * (first + count), j = 0; i < end; i += kBlock, j += kBlock) {
    const V dx = load<V>(vx_.data() + i) - o.x, dy = load<V>(vy_.data() + i) - o.y,
            dz = load<V>(vz_.data() + i) - o.z;
    store(x + j, dx * t.x + dy * t.y + dz * t.z);
    store(y + j, dx * b.x + dy * b.y + dz * b.z);
    store(z + j, dx * n.x + dy * n.y + dz * n.z);
  }
}

template <typename Real>
inline bool GradientSpaceGather<Real>::project(size_t index, const Real* x, const Real* y,
                                               const Real* z, View& view) const {
  const Polygon& poly = polygons_[index];
  const int count = int(poly.count);
  V3 p[4];
  bool above = false;
  for (int k = 0; k < count; ++k) {
    p[k] = V3(x[k], y[k], z[k]);
    above |= p[k].z > Real(0);
  }
  if (!above) return false;  // below the horizon
  const Real wide = wide_;

  // Outcodes against the four window planes: trivial reject and accept.
  unsigned all = 15u, any = 0u;
  for (int k = 0; k < count; ++k) {
    const Real wz = wide * p[k].z;
    const unsigned code = unsigned(p[k].x > wz) | unsigned(-p[k].x > wz) << 1 |
                          unsigned(p[k].y > wz) << 2 | unsigned(-p[k].y > wz) << 3;
    all &= code;
    any |= code;
  }
  if (all) return false;

  // A small polygon inside the window: its few samples through the grid,
  // or those of the leaf's list.
  enum class Small { No, Grid, List } small = Small::No;
  typename SampleCoverage<Real>::CellRange range{};
  int32_t chosen[kListMax];
  int chosenCount = 0;
  Real su[4], sv[4], wNear = Real(0);
  std::array<Real, 4> sbox{};
  if (any == 0u && view.coverage) {
    bool positive = true;
    for (int k = 0; k < count; ++k) {
      positive &= p[k].z > Real(0);
      const Real invZ = Real(1) / p[k].z;
      su[k] = p[k].x * invZ;
      sv[k] = p[k].y * invZ;
    }
    sbox = widened(extent(su, sv, count));
    if (positive) {
      // Nothing to do unless a sample inside its rectangle is not already
      // nearer than its nearest vertex (every path caps w there).
      Real zmin = p[0].z;
      for (int k = 1; k < count; ++k) zmin = std::min(zmin, p[k].z);
      wNear = (Real(1) + kDepthMargin<Real>) / zmin;
      if (view.list) {
        // Only the leaf's samples can be won, by whichever path.
        chosenCount = coverage_->select(view.coverage, view.list, view.listCount, sbox.data(),
                                        wNear, chosen);
        if (chosenCount == 0) return true;
        if (coverage_->cells(sbox[0], sbox[1], sbox[2], sbox[3]).count() <= kSmallPolygonCells)
          small = Small::List;
      } else {
        range = coverage_->cells(sbox[0], sbox[1], sbox[2], sbox[3]);
        if (range.count() <= kSmallPolygonCells) {
          if (!coverage_->mayBeSeen(view.coverage, range, sbox[0], sbox[1], sbox[2], sbox[3],
                                    wNear))
            return true;
          small = Small::Grid;
        }
      }
    }
  }
  // (One call for every path: the same polygon's plane must round the same
  // way whichever path rasterises it.)
  const Plane pl = planeOf(index, p, view);
  if (!pl.ok) return false;
  if (small != Small::No) {
    typename SampleCoverage<Real>::SmallEdges edges;
    if (!edges.set(su, sv, count, kEdgeSlack<Real>)) return true;
    const Real side[3] = {pl.diag.x, pl.diag.y, pl.diag.z};
    view.work.samplesWritten +=
        small == Small::List
            ? coverage_->rasterizeList(view.coverage, chosen, chosenCount, edges, sbox.data(),
                                       pl.aU, pl.aV, pl.aC, wNear, side, poly.id, view.depth,
                                       view.ids)
            : coverage_->rasterizeSmall(view.coverage, range, edges, sbox.data(), pl.aU, pl.aV,
                                        pl.aC, wNear, side, poly.id, view.depth, view.ids);
    return true;
  }
  const Real aU = pl.aU, aV = pl.aV, aC = pl.aC;
  const V3 diag = pl.diag;

  V3 clipped[kMaxClippedPolygonVertices];
  const V3* poly3 = p;
  int nv = count;
  if (any) {
    nv = clipToSampleWindow(p, count, wide, clipped, any);
    if (nv < 3) return false;
    poly3 = clipped;
  }
  // No point of it is nearer than its nearest (clipped) vertex; the plane
  // within the edge slack of a polygon seen edge-on may be (and culling
  // counts on the cap: a node nearer than its nearest corner is never won).
  Real zNear = poly3[0].z;
  for (int k = 1; k < nv; ++k) zNear = std::min(zNear, poly3[k].z);
  const Real wCap = zNear > Real(0) ? (Real(1) + kDepthMargin<Real>) / zNear
                                    : std::numeric_limits<Real>::max();
  Real u[kMaxClippedPolygonVertices] = {}, v[kMaxClippedPolygonVertices] = {};
  for (int k = 0; k < nv; ++k) {
    // After the clip z > 0 up to rounding; never divide by z <= 0.
    const Real zk = poly3[k].z > std::numeric_limits<Real>::min()
                        ? poly3[k].z
                        : std::numeric_limits<Real>::min();
    const Real invZ = Real(1) / zk;
    u[k] = clampTo(poly3[k].x * invZ, wide);
    v[k] = clampTo(poly3[k].y * invZ, wide);
  }
  const std::array<Real, 4> box = extent(u, v, nv);
  uint64_t& written = view.work.samplesWritten;
  const uint64_t before = written;
  if (ordered_) {
    const std::array<Real, 4> boxVU = {box[2], box[3], box[0], box[1]};
    int j[2][2];
    const bool cross0 = families_[0].linesCrossed(u, v, nv, box, j[0][0], j[0][1]);
    const bool cross1 = families_[1].linesCrossed(v, u, nv, boxVU, j[1][0], j[1][1]);
    if (!cross0 && !cross1) return true;
    Edges uv, vu;  // both families' edges in one pass
    Edges::build(u, v, nv, cross0 ? &uv : nullptr, cross1 ? &vu : nullptr);
    if (cross0)
      rasterize(families_[0], uv, box, j[0][0], j[0][1], Affine{aU, aV, aC}, wCap,
                Affine{diag.x, diag.y, diag.z}, poly.id, view.depth, view.ids, written);
    if (cross1)
      rasterize(families_[1], vu, boxVU, j[1][0], j[1][1], Affine{aV, aU, aC}, wCap,
                Affine{diag.y, diag.x, diag.z}, poly.id, view.depth, view.ids, written);
  } else {
    rasterizeBins(u, v, nv, Affine{aU, aV, aC}, wCap, Affine{diag.x, diag.y, diag.z}, poly.id,
                  view.depth, view.ids, written);
  }
  // The grid's copies stay those of the z-buffer (small polygons read them).
  if (view.coverage && written != before) {
    const std::array<Real, 4> wide4 = widened(box);
    coverage_->refresh(view.coverage, view.depth, wide4[0], wide4[1], wide4[2], wide4[3]);
  }
  return true;
}

template <typename Real>
void GradientSpaceGather<Real>::walk(View& view, std::vector<int32_t>& lists) const {
  using V = typename Lanes<Real>::V;
  using I = typename Lanes<Real>::I;
  static_assert(WideNode::kWidth == kBlock);
  const std::vector<WideNode>& nodes = hierarchy_.nodes();
  const V3 t = view.t, b = view.b, n = view.n, o = view.o;
  const Real wide = wide_;
  const V zero = V{} * Real(0);
  // Children waiting, nearest on top: the node's index and its info, and
  // its list of samples (count < 0: none, ask the grid), which lives in
  // `lists` at [list, list + count), the lists in push order.
  struct Entry {
    uint32_t index, info;
    int32_t list, count;
  };
  constexpr int kStack = WideNode::kWidth * 128;
  Entry stack[kStack];
  lists.resize(size_t(kStack) * kListMax);
  int32_t* const arena = lists.data();
  int top = 0;
  stack[top++] = {0u, WideNode::kInner, 0, -1};
  while (top > 0) {
    const Entry e = stack[--top];
    // Every list above e's belonged to entries already walked.
    const int32_t* list = e.count >= 0 ? arena + e.list : nullptr;
    if (e.info & WideNode::kLeaf) {
      const uint32_t count = e.info & ~WideNode::kLeaf;
      Real x[4 * PolygonHierarchy::kLeafPolygons + kBlock], y[std::size(x)], z[std::size(x)];
      toFrame(e.index, count, view, x, y, z);
      view.list = list;
      view.listCount = e.count;
      for (uint32_t k = 0; k < count; ++k)
        project(e.index + k, x + 4 * k, y + 4 * k, z + 4 * k, view);
      view.list = nullptr;
      view.work.polygonsProjected += count;
      continue;
    }
    const WideNode& node = nodes[e.index];
    // All children at once, one per lane (DESIGN.md 7.1): their boxes' eight
    // corners in the frame, the nearest height, the bounding rectangle of
    // the corners' (u, v) where every corner is well above the horizon.
    const V lx = __builtin_convertvector(load<typename Lanes<float>::V>(node.lo[0]), V),
            ly = __builtin_convertvector(load<typename Lanes<float>::V>(node.lo[1]), V),
            lz = __builtin_convertvector(load<typename Lanes<float>::V>(node.lo[2]), V);
    const V sx = __builtin_convertvector(load<typename Lanes<float>::V>(node.hi[0]), V) - lx,
            sy = __builtin_convertvector(load<typename Lanes<float>::V>(node.hi[1]), V) - ly,
            sz = __builtin_convertvector(load<typename Lanes<float>::V>(node.hi[2]), V) - lz;
    const I valid = sx >= Real(0);  // empty slots have lo > hi
    const V dx = lx - o.x, dy = ly - o.y, dz = lz - o.z;
    const V cx = dx * t.x + dy * t.y + dz * t.z, cy = dx * b.x + dy * b.y + dz * b.z,
            cz = dx * n.x + dy * n.y + dz * n.z;
    // A world axis' step in the frame, per child.
    const V xx = sx * t.x, xy = sx * b.x, xz = sx * n.x;
    const V yx = sy * t.y, yy = sy * b.y, yz = sy * n.y;
    const V zx = sz * t.z, zy = sz * b.z, zz = sz * n.z;
    const V big = zero + std::numeric_limits<Real>::max();
    V zmin = big, zmax = -big, u0 = big, u1 = -big, v0 = big, v1 = -big;
    V xmin = big, xmax = -big, ymin = big, ymax = -big;
    for (int corner = 0; corner < 8; ++corner) {
      V X = cx, Y = cy, Z = cz;
      if (corner & 1) X += xx, Y += xy, Z += xz;
      if (corner & 2) X += yx, Y += yy, Z += yz;
      if (corner & 4) X += zx, Y += zy, Z += zz;
      zmin = Z < zmin ? Z : zmin;
      zmax = Z > zmax ? Z : zmax;
      xmin = X < xmin ? X : xmin;
      xmax = X > xmax ? X : xmax;
      ymin = Y < ymin ? Y : ymin;
      ymax = Y > ymax ? Y : ymax;
      const V iz = Real(1) / Z;
      const V U = X * iz, W = Y * iz;
      u0 = U < u0 ? U : u0;
      u1 = U > u1 ? U : u1;
      v0 = W < v0 ? W : v0;
      v1 = W > v1 ? W : v1;
    }
    const auto absV = [](const V& x) { return x < Real(0) ? -x : x; };
    const V reach = absV(cx) + absV(cy) + absV(cz) + sx * view.columnSum.x + sy * view.columnSum.y +
                    sz * view.columnSum.z;
    const V rounding = reach * kBoxRounding<Real>;
    const I above = valid & (zmax > -rounding);
    const I grazing = above & (zmin * kGrazing<Real> <= reach);  // at the horizon, or holding o
    // Such a box is still bounded where it lies off the frame's z axis:
    // inside the window |x|, |y| <= wide z, so its points there have
    // z >= zLow; then it is projected as the box of its corners' frame
    // ranges, x / z over [x0, x1] x [zLow, z1]. Only a box too close to o
    // for that (zLow within the rounding of the horizon) is opened.
    const auto vmin = [](const V& l, const V& r) { return l < r ? l : r; };
    const auto vmax = [](const V& l, const V& r) { return l > r ? l : r; };
    const V gapX = vmax(vmax(xmin, -xmax), zero), gapY = vmax(vmax(ymin, -ymax), zero);
    const V zLow =
        vmax(zmin, (vmax(gapX, gapY) - rounding) * ((Real(1) - kRectMargin<Real>) / wide)) -
        rounding;
    const V zHigh = zmax + rounding;
    const I open = grazing & (zLow * kGrazing<Real> <= reach);
    const I bounded = grazing & ~open;
    I unseen = bounded & (zLow > zHigh);  // no point of it inside the window
    if (laneBits(bounded) != 0u) {
      const V izLow = Real(1) / zLow, izHigh = Real(1) / zHigh;
      u0 = bounded ? vmin(xmin * izLow, xmin * izHigh) : u0;
      u1 = bounded ? vmax(xmax * izLow, xmax * izHigh) : u1;
      v0 = bounded ? vmin(ymin * izLow, ymin * izHigh) : v0;
      v1 = bounded ? vmax(ymax * izLow, ymax * izHigh) : v1;
      zmin = bounded ? zLow + rounding : zmin;  // (wNear takes the rounding off again)
    }
    u0 -= kRectMargin<Real> * (Real(1) + absV(u0));
    u1 += kRectMargin<Real> * (Real(1) + absV(u1));
    v0 -= kRectMargin<Real> * (Real(1) + absV(v0));
    v1 += kRectMargin<Real> * (Real(1) + absV(v1));
    const I inWindow = (u0 <= wide) & (u1 >= -wide) & (v0 <= wide) & (v1 >= -wide) & ~unseen;
    const V wNear = (Real(1) + kDepthMargin<Real>) / (zmin - rounding);
    // Without culling every child is visited, in the same order. The
    // children that may be seen, and their lists: the samples of the
    // parent's list inside their rectangles, or from the grid.
    unsigned visit = laneBits(cull_ ? (open | (above & inWindow)) : valid);
    int32_t childList[WideNode::kWidth][kListMax];
    int childCount[WideNode::kWidth];
    std::fill(std::begin(childCount), std::end(childCount), -1);
    if (cull_) {
      const I tested = above & inWindow & ~open;
      if (list) {
        std::fill(std::begin(childCount), std::end(childCount), 0);
        unsigned seen = 0u;  // children with a sample of the list
        for (int k = 0; k < e.count; ++k) {
          const int32_t j = list[k];
          const V U = zero + coverage_->u(j), W = zero + coverage_->v(j),
                  D = zero + view.coverage[j];
          unsigned bits = laneBits(tested & (U >= u0) & (U <= u1) & (W >= v0) & (W <= v1) &
                                   (D <= wNear));
          seen |= bits;
          for (; bits != 0u; bits &= bits - 1u) {
            const int q = __builtin_ctz(bits);
            childList[q][childCount[q]++] = j;
          }
        }
        visit &= ~(laneBits(tested) & ~seen);
        // An open child may be seen at any sample of the parent's.
        for (unsigned bits = laneBits(open); bits != 0u; bits &= bits - 1u) {
          const int q = __builtin_ctz(bits);
          std::copy(list, list + e.count, childList[q]);
          childCount[q] = e.count;
        }
      } else {
        for (unsigned test = laneBits(tested); test != 0u; test &= test - 1u) {
          const int q = __builtin_ctz(test);
          const Real a0 = std::max(u0[q], -wide), a1 = std::min(u1[q], wide),
                     b0 = std::max(v0[q], -wide), b1 = std::min(v1[q], wide);
          const auto range = coverage_->cells(a0, a1, b0, b1);
          // A rectangle of many cells is likely to hold more samples than
          // a list takes: the grid's first one decides.
          if (range.count() > kListCells) {
            if (!coverage_->mayBeSeen(view.coverage, range, a0, a1, b0, b1, wNear[q]))
              visit &= ~(1u << q);
            continue;
          }
          childCount[q] = coverage_->collect(view.coverage, range, a0, a1, b0, b1, wNear[q],
                                             childList[q], kListMax);
          if (childCount[q] == 0) visit &= ~(1u << q);
        }
      }
    }
    // Push far to near (by the distance from o to the box's centre), so the
    // nearest is on top.
    const V mx = dx + Real(0.5) * sx, my = dy + Real(0.5) * sy, mz = dz + Real(0.5) * sz;
    // Only the children visited are sorted: a stable sort of a subset keeps
    // their order in the sort of all, so the unculled walk's order is the
    // culled one's with the culled children left out.
    Real distance[WideNode::kWidth];
    store(distance, mx * mx + my * my + mz * mz);
    int order[WideNode::kWidth], count = 0;
    for (unsigned bits = visit; bits != 0u; bits &= bits - 1u) {
      const int q = __builtin_ctz(bits);
      int k = count++;
      for (; k > 0 && distance[order[k - 1]] < distance[q]; --k) order[k] = order[k - 1];
      order[k] = q;
    }
    int32_t at = e.list;  // e's list is spent: its children's go there
    for (int k = 0; k < count; ++k) {
      const int q = order[k];
      const uint32_t child = node.child[q], info = node.info[q];
      stack[top++] = {child, info, at, childCount[q]};
      if (childCount[q] > 0) {
        std::copy(childList[q], childList[q] + childCount[q], arena + at);
        at += childCount[q];
      }
      // What each child will read, asked for now: at 1M triangles the walk
      // waits on memory more than it computes.
      if (info & WideNode::kLeaf) {
        __builtin_prefetch(vx_.data() + 4 * size_t(child));
        __builtin_prefetch(vy_.data() + 4 * size_t(child));
        __builtin_prefetch(vz_.data() + 4 * size_t(child));
        __builtin_prefetch(polygons_.data() + child);
      } else {
        const char* bytes = reinterpret_cast<const char*>(nodes.data() + child);
        for (size_t line = 0; line < sizeof(WideNode); line += 64) __builtin_prefetch(bytes + line);
      }
    }
    ++view.work.nodesVisited;
  }
}

template <typename Real>
void GradientSpaceGather<Real>::gather(const GatherFrame& frame, GatherContext& ctx) const {
  const size_t n = samples().size();
  const size_t nPad = n + kBlock;  // every array is read and written kBlock at a time
  // A set without order (or with its lines regrouped) is rasterised in the
  // gather's own order, into ids kept in the scratch too, then put in the
  // set's order.
  const bool permuted = !inverse_.empty();
  const size_t idSlots = permuted ? (nPad * sizeof(uint32_t) + sizeof(Real) - 1) / sizeof(Real) : 0;
  const bool covered = !hierarchy_.nodes().empty();
  const size_t coverageSlots = covered ? coverage_->scratchSize() : 0;
  // The flat path's vertices in the frame, at the end.
  const size_t frameSlots = hierarchy_.nodes().empty() ? 3 * (4 * polygons_.size() + kBlock) : 0;
  std::vector<Real>& scratch = ctx.depthScratch<Real>();
  scratch.resize(nPad + coverageSlots + idSlots + frameSlots);
  ctx.hits.triangle.resize(nPad);
  ctx.hits.height.resize(nPad);
  View view;
  view.depth = scratch.data();  // w = 1/h; 0 = nothing seen
  view.coverage = covered ? view.depth + nPad : nullptr;
  // (Only ever accessed through memcpy.)
  view.ids = permuted ? reinterpret_cast<uint32_t*>(view.depth + nPad + coverageSlots)
                      : ctx.hits.triangle.data();
  {
    using V = typename Lanes<Real>::V;
    for (size_t i = 0; i < n; i += kBlock)
      store(view.depth + i, V{});  // up to n + kBlock - 1 < nPad
  }
  if (covered) coverage_->clear(view.coverage);
  view.o = V3(frame.origin);
  view.t = V3(frame.frame.t);
  view.b = V3(frame.frame.b);
  view.n = V3(frame.frame.n);
  view.columnSum = glm::abs(view.t) + glm::abs(view.b) + glm::abs(view.n);

  if (hierarchy_.nodes().empty()) {
    // Every polygon's vertices into the frame at once, then each projected.
    const size_t slots = 4 * polygons_.size() + kBlock;
    std::vector<Real>& local = ctx.depthScratch<Real>();
    Real* x = local.data() + (local.size() - 3 * slots);
    Real* y = x + slots;
    Real* z = y + slots;
    toFrame(0, polygons_.size(), view, x, y, z);
    for (size_t k = 0; k < polygons_.size(); ++k) project(k, x + 4 * k, y + 4 * k, z + 4 * k, view);
    view.work.polygonsProjected = polygons_.size();
  } else {
    walk(view, ctx.sampleLists());
  }
  ctx.work = view.work;
  Real* depth = view.depth;
  uint32_t* ids = view.ids;

  float* height = ctx.hits.height.data();
  if (!permuted) {
    using V = typename Lanes<Real>::V;
    for (size_t i = 0; i < n; i += kBlock) {
      const V w = load<V>(depth + i);
      const I32 seen = mask32(w > Real(0));
      const F32 h = __builtin_convertvector(Real(1) / w, F32);
      store(height + i, seen ? h : F32{} + kInfinity);
      store(ids + i, seen ? load<U32>(ids + i) : U32{} + kNoTriangle);
    }
  } else {
    // From the gather's order (the bin grid's, or regrouped lines') to the
    // set's, through the inverse order: sample i of the set is j = inverse_[i]
    // here (eight at a time with AVX2 gathers).
    uint32_t* out = ctx.hits.triangle.data();
    size_t i = 0;
#if defined(__AVX2__)
    if constexpr (sizeof(Real) == sizeof(float)) {
      for (; i < n; i += kBlock) {
        const __m256i j = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(inverse_.data() + i));
        const __m256 wv = _mm256_i32gather_ps(reinterpret_cast<const float*>(depth), j, 4);
        const __m256i idv = _mm256_i32gather_epi32(reinterpret_cast<const int*>(ids), j, 4);
        F32 w;
        U32 id;
        std::memcpy(&w, &wv, sizeof w);
        std::memcpy(&id, &idv, sizeof id);
        const I32 seen = w > 0.0f;
        store(height + i, seen ? 1.0f / w : F32{} + kInfinity);
        store(out + i, seen ? id : U32{} + kNoTriangle);
      }
    }
#endif
    for (; i < n; ++i) {
      const size_t j = size_t(inverse_[i]);
      const Real w = depth[j];
      const bool seen = w > Real(0);
      uint32_t id;
      std::memcpy(&id, ids + j, sizeof id);
      height[i] = seen ? float(Real(1) / w) : kInfinity;
      out[i] = seen ? id : kNoTriangle;
    }
  }
  ctx.hits.triangle.resize(n);
  ctx.hits.height.resize(n);
}

template class GradientSpaceGather<float>;
template class GradientSpaceGather<double>;

}  // namespace gspm
