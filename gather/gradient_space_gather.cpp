#include "gather/gradient_space_gather.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>

#include "engine/error.hpp"
#include "gather/sample_window_clip.hpp"

namespace gspm {

namespace {

// Guard on the plane offset c, only against division by zero (DESIGN.md 2.2):
// a triangle whose plane passes within eps of o is still projected.
template <typename Real>
constexpr Real kTinyOffset = Real(1e-30);

// Samples within rounding of a polygon's edge count as inside (Embree's
// edge tests are inclusive too): without it a sample exactly on a silhouette
// edge, such as the apex under the ceiling's edge at a floor point touching a
// wall, is seen or not by chance. Relative to the coordinate, absolute near 0.
template <typename Real>
constexpr Real kEdgeSlack = Real(16) * std::numeric_limits<Real>::epsilon();

// Lines processed together by rasterize (one AVX register of floats).
constexpr int kBlock = 8;

// kBlock lanes of Real and of a same-width integer (GCC/Clang vector extensions).
template <typename Real>
struct LineBlock;
template <>
struct LineBlock<float> {
  using Int = int32_t;
  typedef float V __attribute__((vector_size(kBlock * sizeof(float))));
  typedef int32_t I __attribute__((vector_size(kBlock * sizeof(int32_t))));
  static V load(const float* p) {
    V v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  static V lanes() { return V{0, 1, 2, 3, 4, 5, 6, 7}; }
};
template <>
struct LineBlock<double> {
  using Int = int64_t;
  typedef double V __attribute__((vector_size(kBlock * sizeof(double))));
  typedef int64_t I __attribute__((vector_size(kBlock * sizeof(int64_t))));
  static V load(const double* p) {
    V v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  static V lanes() { return V{0, 1, 2, 3, 4, 5, 6, 7}; }
};

template <typename Real>
Real clampTo(Real x, Real bound) {  // also maps NaN to -bound
  return x > -bound ? (x < bound ? x : bound) : -bound;
}

}  // namespace

template <typename Real>
int GradientSpaceGather<Real>::Family::lineAtOrAbove(Real p) const {
  // binFirst[b] is the first line whose own bin is >= b, with bins computed
  // by this same expression, so the lines before it lie below p (up to
  // rounding at a bin's edge, which the callers' slack absorbs).
  const int bin = std::clamp(int((p / (warp + std::abs(p)) + Real(1)) * halfBins), 0, int(binFirst.size()) - 1);
  int j = binFirst[size_t(bin)];
  while (j < lines && position[size_t(j)] < p) ++j;
  return j;
}

template <typename Real>
GradientSpaceGather<Real>::GradientSpaceGather(const Scene& scene, std::shared_ptr<const SampleSet> samplesIn)
    : Gather(std::move(samplesIn)) {
  const SampleSet& set = samples();
  GSPM_CHECK(set.lineOrdered());  // unordered sets: bin-grid sampling, not yet here
  wide_ = widenedWindow(Real(set.window()));

  along_.resize(set.size());
  for (int axis = 0; axis < 2; ++axis) {
    const LineFamily& src = set.lines(LineAxis(axis));
    Family& fam = families_[axis];
    fam.lines = int(src.lines.size());
    fam.warp = Real(src.warpScale);
    for (const SampleLine& line : src.lines) {
      fam.position.push_back(Real(line.position));
      // One-sample lines count as evenly spaced with any step.
      const Real step = line.count == 1 ? Real(1) : Real(line.step);
      fam.first.push_back(Real(line.first));
      fam.invStep.push_back(step > Real(0) ? Real(1) / step : Real(0));
      fam.last.push_back(Real(line.count - 1));
      fam.start.push_back(typename LineBlock<Real>::Int(line.firstIndex));
      for (uint32_t k = 0; k < line.count; ++k) {
        const Vec2 uv = set.positions()[line.firstIndex + k];
        along_[line.firstIndex + k] = Real(axis == 0 ? uv.y : uv.x);
      }
    }
    const int bins = std::max(16, 4 * fam.lines);
    fam.halfBins = Real(bins) / Real(2);
    fam.binFirst.assign(size_t(bins), fam.lines);
    for (int j = fam.lines - 1; j >= 0; --j) {
      const Real p = fam.position[size_t(j)];
      const int bin = std::clamp(int((p / (fam.warp + std::abs(p)) + Real(1)) * fam.halfBins), 0, bins - 1);
      for (int b = bin; b >= 0 && fam.binFirst[size_t(b)] > j; --b) fam.binFirst[size_t(b)] = j;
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
        if (std::abs(along_[line.firstIndex + k]) > std::abs(Real(line.position))) fam.alongWithinPosition = false;
  }

  triangles_.reserve(scene.triangleCount());
  for (uint32_t i = 0; i < scene.triangleCount(); ++i) {
    const Vec3 a = scene.vertex(i, 0), b = scene.vertex(i, 1), c = scene.vertex(i, 2);
    // Zero-area and non-finite triangles can be hit by neither gather.
    if (!(scene.triangleArea[i] > 0.0f) || !isFinite(a) || !isFinite(b) || !isFinite(c)) continue;
    // The plane's normal as Embree forms it, so that a plane through o gives
    // c = 0 exactly in both gathers (o on a wall's plane: the wall is edge-on).
    const glm::dvec3 da(a), db(b), dc(c);
    const Vec3 normal(glm::cross(db - da, dc - da));
    if (!(glm::length(normal) > 0.0f) || !isFinite(normal)) continue;
    triangles_.push_back(Triangle{V3(a), V3(b), V3(c), V3(normal), i});
  }
}

template <typename Real>
std::string_view GradientSpaceGather<Real>::name() const {
  return sizeof(Real) == sizeof(float) ? "projection" : "projection-double";
}

// Samples the projected convex polygon (a_k, b_k) on the lines of one family:
// a is the coordinate across the lines (u for vertical lines), b along them.
// Depth along the polygon: w = aCoef a + bCoef b + cCoef.
template <typename Real>
void GradientSpaceGather<Real>::rasterize(const Family& fam, const Real* a, const Real* b, int nv,
                                          Real aCoef, Real bCoef, Real cCoef, uint32_t id, Real* depth,
                                          uint32_t* ids) const {
  const Real* pos = fam.position.data();
  const int lines = fam.lines;
  Real amin = a[0], amax = a[0], bmin = b[0], bmax = b[0];
  for (int k = 1; k < nv; ++k) {
    amin = std::min(amin, a[k]);
    amax = std::max(amax, a[k]);
    bmin = std::min(bmin, b[k]);
    bmax = std::max(bmax, b[k]);
  }
  // Lines within the polygon's a-range (and a hair beyond it).
  const Real lowA = amin - kEdgeSlack<Real> * (Real(1) + std::abs(amin));
  const Real highA = amax + kEdgeSlack<Real> * (Real(1) + std::abs(amax));
  const int j0 = fam.lineAtOrAbove(lowA);
  int j1 = fam.lineAtOrAbove(highA);
  j1 += j1 < lines && pos[j1] <= highA;
  if (j0 >= j1) return;
  // Of those, the dome's lines hold samples only where |b| <= |a|: skip the
  // lines nearer to a = 0 than the polygon is to b = 0.
  int ranges[2][2] = {{j0, j1}, {j1, j1}};
  if (fam.alongWithinPosition) {
    const Real gap = (bmin > Real(0) ? bmin : bmax < Real(0) ? -bmax : Real(0)) * (Real(1) - kEdgeSlack<Real>);
    if (gap > Real(0)) {
      const int neg = fam.lineAtOrAbove(-gap);  // lines before it: position < -gap
      int negEnd = neg + (neg < lines && pos[neg] <= -gap);
      const int posBegin = fam.lineAtOrAbove(gap);
      ranges[0][1] = std::min(j1, negEnd);
      ranges[1][0] = std::max(j0, posBegin);
      ranges[1][1] = j1;
    }
  }

  // The polygon's edges as b = alpha + beta a over their a-span (a hair
  // wider), clamped to their b-extent; an edge along a line (da = 0) gives
  // its whole extent.
  Real eAlphaLo[kMaxClippedVertices], eAlphaHi[kMaxClippedVertices], eBeta[kMaxClippedVertices];
  Real eMin[kMaxClippedVertices], eMax[kMaxClippedVertices], eFrom[kMaxClippedVertices], eTo[kMaxClippedVertices];
  for (int k = 0; k < nv; ++k) {
    const int k1 = k + 1 == nv ? 0 : k + 1;
    const Real a0 = a[k], b0 = b[k], a1 = a[k1], b1 = b[k1];
    const Real ea = std::min(a0, a1), eb = std::max(a0, a1);
    eFrom[k] = ea - kEdgeSlack<Real> * (Real(1) + std::abs(ea));
    eTo[k] = eb + kEdgeSlack<Real> * (Real(1) + std::abs(eb));
    eMin[k] = std::min(b0, b1);
    eMax[k] = std::max(b0, b1);
    const Real da = a1 - a0;
    if (da == Real(0)) {
      eBeta[k] = Real(0);
      eAlphaLo[k] = eMin[k];
      eAlphaHi[k] = eMax[k];
    } else {
      eBeta[k] = (b1 - b0) / da;
      eAlphaLo[k] = eAlphaHi[k] = b0 - eBeta[k] * a0;
    }
  }

  // Lines in blocks of kBlock: each line's interval [lo, hi] from the edges
  // whose span holds it (two, for a convex polygon), then its contiguous
  // index range, both computed across the block's lines at once (GCC/Clang
  // vector extensions: one AVX register or two SSE ones for float). Only the
  // depth tests run per sample.
  using V = typename LineBlock<Real>::V;
  using I = typename LineBlock<Real>::I;
  using Int = typename LineBlock<Real>::Int;
  const Real* along = along_.data();
  const V lanes = LineBlock<Real>::lanes();
  for (const auto& range : ranges) {
    for (int jb = range[0]; jb < range[1]; jb += kBlock) {
      const V p = LineBlock<Real>::load(pos + jb);  // padded: reading past the last line is safe
      V lo = p * Real(0) + std::numeric_limits<Real>::max();
      V hi = p * Real(0) - std::numeric_limits<Real>::max();
      for (int k = 0; k < nv; ++k) {
        const V cmin = p * Real(0) + eMin[k], cmax = p * Real(0) + eMax[k];
        V vl = eAlphaLo[k] + eBeta[k] * p, vh = eAlphaHi[k] + eBeta[k] * p;
        vl = vl < cmin ? cmin : vl;
        vl = vl > cmax ? cmax : vl;
        vh = vh < cmin ? cmin : vh;
        vh = vh > cmax ? cmax : vh;
        const I in = (p >= eFrom[k]) & (p <= eTo[k]);
        lo = in & (vl < lo) ? vl : lo;
        hi = in & (vh > hi) ? vh : hi;
      }
      const V absLo = lo < Real(0) ? -lo : lo, absHi = hi < Real(0) ? -hi : hi;
      const V l = lo - kEdgeSlack<Real> * (Real(1) + absLo);
      const V h = hi + kEdgeSlack<Real> * (Real(1) + absHi);
      const V first = LineBlock<Real>::load(fam.first.data() + jb);
      const V inv = LineBlock<Real>::load(fam.invStep.data() + jb);
      const V last = LineBlock<Real>::load(fam.last.data() + jb);
      V x0 = (l - first) * inv, x1 = (h - first) * inv;
      const I ok = (lanes < Real(range[1] - jb)) & (lo <= hi) & (x1 >= Real(0)) & (x0 <= last);
      x0 = x0 > Real(0) ? x0 : p * Real(0);
      x1 = x1 < last ? x1 : last;
      x1 = x1 > Real(0) ? x1 : p * Real(0);
      // ceil and floor of non-negative values by truncation.
      const I t0 = __builtin_convertvector(x0, I);
      const I i0 = t0 - (__builtin_convertvector(t0, V) < x0);  // true is -1
      const I i1 = __builtin_convertvector(x1, I);
      I start;
      std::memcpy(&start, fam.start.data() + jb, sizeof start);
      const I s0 = ok ? start + i0 : start - start + 1;
      const I s1 = ok ? start + i1 : start - start;
      const int n = std::min(range[1] - jb, kBlock);
      for (int q = 0; q < n; ++q) {
        Int i = s0[q], iEnd = s1[q];
        const int j = jb + q;
        if (!(fam.invStep[size_t(j)] > Real(0))) {  // uneven line: binary search of its sorted coordinates
          if (!(lo[q] <= hi[q])) continue;
          const Real* begin = along + fam.start[size_t(j)];
          const Real* end = begin + Int(fam.last[size_t(j)]) + 1;
          i = fam.start[size_t(j)] + Int(std::lower_bound(begin, end, l[q]) - begin);
          iEnd = fam.start[size_t(j)] + Int(std::upper_bound(begin, end, h[q]) - begin) - 1;
        }
        const Real base = aCoef * p[q] + cCoef;
        for (; i <= iEnd; ++i) {
          const Real w = base + bCoef * along[i];
          const bool nearer = w > depth[i];
          depth[i] = nearer ? w : depth[i];
          ids[i] = nearer ? id : ids[i];
        }
      }
    }
  }
}

template <typename Real>
void GradientSpaceGather<Real>::gather(const GatherFrame& frame, GatherContext& ctx) const {
  const size_t n = samples().size();
  std::vector<Real>& scratch = ctx.depthScratch<Real>();
  scratch.resize(n);
  ctx.hits.triangle.resize(n);
  ctx.hits.height.resize(n);
  Real* depth = scratch.data();  // w = 1/h; 0 = nothing seen
  uint32_t* ids = ctx.hits.triangle.data();
  std::fill(depth, depth + n, Real(0));

  const V3 o(frame.origin), t(frame.frame.t), bt(frame.frame.b), nn(frame.frame.n);
  const Real wide = wide_;

  for (const Triangle& tri : triangles_) {
    const V3 d0 = tri.v0 - o, d1 = tri.v1 - o, d2 = tri.v2 - o;
    V3 p[3];
    p[0].z = glm::dot(d0, nn);
    p[1].z = glm::dot(d1, nn);
    p[2].z = glm::dot(d2, nn);
    if (p[0].z <= Real(0) && p[1].z <= Real(0) && p[2].z <= Real(0)) continue;  // below the horizon
    p[0].x = glm::dot(d0, t), p[0].y = glm::dot(d0, bt);
    p[1].x = glm::dot(d1, t), p[1].y = glm::dot(d1, bt);
    p[2].x = glm::dot(d2, t), p[2].y = glm::dot(d2, bt);

    // Outcodes against the four window planes: trivial reject and accept.
    unsigned all = 15u, any = 0u;
    for (int k = 0; k < 3; ++k) {
      const Real wz = wide * p[k].z;
      const unsigned code = unsigned(p[k].x > wz) | unsigned(-p[k].x > wz) << 1 |
                            unsigned(p[k].y > wz) << 2 | unsigned(-p[k].y > wz) << 3;
      all &= code;
      any |= code;
    }
    if (all) continue;

    // Plane m . p = c in the frame; w(u, v) = (m . (u, v, 1)) / c.
    const Real c = glm::dot(tri.normal, d0);
    if (!(std::abs(c) > kTinyOffset<Real>)) continue;
    const Real invC = Real(1) / c;
    const Real aU = glm::dot(tri.normal, t) * invC;
    const Real aV = glm::dot(tri.normal, bt) * invC;
    const Real aC = glm::dot(tri.normal, nn) * invC;

    V3 clipped[kMaxClippedVertices];
    const V3* poly = p;
    int nv = 3;
    if (any) {
      nv = clipToSampleWindow(p, 3, wide, clipped, any);
      if (nv < 3) continue;
      poly = clipped;
    }
    Real u[kMaxClippedVertices], v[kMaxClippedVertices];
    for (int k = 0; k < nv; ++k) {
      // After the clip z > 0 up to rounding; never divide by z <= 0.
      const Real z = poly[k].z > std::numeric_limits<Real>::min() ? poly[k].z : std::numeric_limits<Real>::min();
      const Real invZ = Real(1) / z;
      u[k] = clampTo(poly[k].x * invZ, wide);
      v[k] = clampTo(poly[k].y * invZ, wide);
    }
    rasterize(families_[0], u, v, nv, aU, aV, aC, tri.id, depth, ids);
    rasterize(families_[1], v, u, nv, aV, aU, aC, tri.id, depth, ids);
  }

  float* height = ctx.hits.height.data();
  for (size_t i = 0; i < n; ++i) {
    const Real w = depth[i];
    const bool seen = w > Real(0);
    height[i] = seen ? float(Real(1) / w) : kInfinity;
    ids[i] = seen ? ids[i] : kNoTriangle;
  }
}

template class GradientSpaceGather<float>;
template class GradientSpaceGather<double>;

}  // namespace gspm
