#include "photon/photon_gather_radiance.hpp"

#include <algorithm>

#include "gather/cpu_isa.hpp"
#include "photon/chart_table.hpp"

#if GSPM_HAVE_V3
#include <immintrin.h>
#endif

namespace gspm {

namespace {

#if GSPM_HAVE_V3
// The sums eight samples at a time with AVX2 and FMA (x86-64-v3).
struct Avx2 {
  // One chart's GatherView with every coefficient already in all eight lanes,
  // so that a run of samples on it starts without shuffles.
  struct alignas(32) View {
    __m256 cx, ax, bx, gx, cy, ay, by, gy, maxCoord, res;
    __m128 albedoOverPi;
    const float* texels = nullptr;  // nullptr: Lo = 0 (not diffuse)
  };

  GSPM_TARGET_V3 static View makeView(const RadianceLookup::GatherView& g) {
    View l;
    l.cx = _mm256_set1_ps(g.cx), l.ax = _mm256_set1_ps(g.ax), l.bx = _mm256_set1_ps(g.bx);
    l.gx = _mm256_set1_ps(g.gx), l.cy = _mm256_set1_ps(g.cy), l.ay = _mm256_set1_ps(g.ay);
    l.by = _mm256_set1_ps(g.by), l.gy = _mm256_set1_ps(g.gy);
    l.maxCoord = _mm256_set1_ps(g.maxCoord);
    l.res = _mm256_set1_ps(static_cast<float>(g.res));
    l.albedoOverPi = _mm_setr_ps(g.albedoOverPi.r, g.albedoOverPi.g, g.albedoOverPi.b, 0.0f);
    l.texels = g.res != 0 ? &g.texels[0].r : nullptr;
    return l;
  }

  alignas(32) static constexpr int32_t kLaneIndex[8] = {0, 1, 2, 3, 4, 5, 6, 7};

  // Four accumulators: one would chain a dependent addition per sample, and
  // that chain, not the arithmetic, would bound the loop.
  struct Sum4 {
    __m128 s[4] = {_mm_setzero_ps(), _mm_setzero_ps(), _mm_setzero_ps(), _mm_setzero_ps()};
    __m128 total() const { return _mm_add_ps(_mm_add_ps(s[0], s[1]), _mm_add_ps(s[2], s[3])); }
  };

  // Adds w_i E_i of samples a .. a+7 to acc, lanes from `count` on weighing 0:
  // the texel coordinates of eight samples in a few vector operations, then one
  // 16-byte read per texel (R, G, B and the next texel's R, ignored: the atlas
  // keeps one texel of padding).
  GSPM_TARGET_V3 static void addEight(const View& l, const Vec2* uv, const float* w, const float* h,
                                      size_t a, size_t count, Sum4& acc) {
    const __m256 p0 = _mm256_loadu_ps(&uv[a].x), p1 = _mm256_loadu_ps(&uv[a + 4].x);
    // shuffle_ps works within 128-bit halves: u0 u1 u4 u5 | u2 u3 u6 u7, then reorder
    const __m256 u = _mm256_castpd_ps(
        _mm256_permute4x64_pd(_mm256_castps_pd(_mm256_shuffle_ps(p0, p1, 0x88)), 0xD8));
    const __m256 v = _mm256_castpd_ps(
        _mm256_permute4x64_pd(_mm256_castps_pd(_mm256_shuffle_ps(p0, p1, 0xDD)), 0xD8));
    const __m256 hh = _mm256_loadu_ps(h + a);
    const __m256 zero = _mm256_setzero_ps();
    __m256 x = _mm256_fmadd_ps(hh, _mm256_fmadd_ps(l.ax, u, _mm256_fmadd_ps(l.bx, v, l.gx)), l.cx);
    __m256 y = _mm256_fmadd_ps(hh, _mm256_fmadd_ps(l.ay, u, _mm256_fmadd_ps(l.by, v, l.gy)), l.cy);
    // max(x, 0) is 0 for a NaN x (a masked lane may hold a miss, h = inf):
    // every lane reads inside the chart's texels.
    x = _mm256_cvtepi32_ps(_mm256_cvttps_epi32(_mm256_min_ps(_mm256_max_ps(x, zero), l.maxCoord)));
    y = _mm256_cvtepi32_ps(_mm256_cvttps_epi32(_mm256_min_ps(_mm256_max_ps(y, zero), l.maxCoord)));
    // texel index y res + x, exact in float (below 2^24), times 3 floats per texel
    const __m256i t = _mm256_cvttps_epi32(_mm256_fmadd_ps(y, l.res, x));
    alignas(32) int32_t offset[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(offset),
                       _mm256_add_epi32(t, _mm256_add_epi32(t, t)));
    const __m256i live =
        _mm256_cmpgt_epi32(_mm256_set1_epi32(static_cast<int>(count)),
                           _mm256_load_si256(reinterpret_cast<const __m256i*>(kLaneIndex)));
    alignas(32) float weight[8];
    _mm256_store_ps(weight, _mm256_and_ps(_mm256_loadu_ps(w + a), _mm256_castsi256_ps(live)));
    for (int k = 0; k < 8; ++k)
      acc.s[k & 3] =
          _mm_fmadd_ps(_mm_set1_ps(weight[k]), _mm_loadu_ps(l.texels + offset[k]), acc.s[k & 3]);
  }

  // sum of w_i Lo_i over the run of samples from `a` on that hit triangle `tri`
  // or its chart partner; sets `end` past the run. The run's end is found eight
  // samples at a time while summing, so a run costs one unpredictable branch.
  GSPM_TARGET_V3 static __m128 runRadiance(const View& l, uint32_t tri, uint32_t partner,
                                           const uint32_t* hit, const Vec2* uv, const float* w,
                                           const float* h, size_t a, size_t n, size_t& end) {
    const __m256i mine = _mm256_set1_epi32(static_cast<int>(tri)),
                  other = _mm256_set1_epi32(static_cast<int>(partner));
    Sum4 run;
    size_t i = a;
    while (i + 8 <= n) {
      const __m256i ids = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(hit + i));
      const int same = _mm256_movemask_ps(_mm256_castsi256_ps(
          _mm256_or_si256(_mm256_cmpeq_epi32(ids, mine), _mm256_cmpeq_epi32(ids, other))));
      const size_t count = static_cast<size_t>(__builtin_ctz(~same));  // leading lanes on the chart
      if (l.texels) addEight(l, uv, w, h, i, count, run);
      i += count;
      if (count < 8) {
        end = i;
        return _mm_mul_ps(l.albedoOverPi, run.total());
      }
    }
    // The set's last samples: eight would read past the arrays.
    Vec2 tu[8] = {};
    float tw[8] = {}, th[8] = {};
    size_t count = 0;
    for (; i + count < n && (hit[i + count] == tri || hit[i + count] == partner); ++count) {
      tu[count] = uv[i + count];
      tw[count] = w[i + count];
      th[count] = h[i + count];
    }
    if (l.texels && count) addEight(l, tu, tw, th, 0, count, run);
    end = i + count;
    return _mm_mul_ps(l.albedoOverPi, run.total());
  }

  // The first sample from `a` on that is not a miss, eight at a time: the
  // misses (a third of the samples at 2113 in the Cornell box, in runs) then
  // cost one unpredictable branch a run instead of one each.
  GSPM_TARGET_V3 static size_t pastMisses(const uint32_t* hit, size_t a, size_t n) {
    const __m256i none = _mm256_set1_epi32(static_cast<int>(kNoTriangle));
    for (; a + 8 <= n; a += 8) {
      const __m256i ids = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(hit + a));
      const int miss = _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(ids, none)));
      if (miss != 0xFF) return a + static_cast<size_t>(__builtin_ctz(~static_cast<unsigned>(miss)));
    }
    while (a < n && hit[a] == kNoTriangle) ++a;
    return a;
  }

  GSPM_TARGET_V3 static Color toColor(__m128 c) {
    alignas(16) float lanes[4];
    _mm_store_ps(lanes, c);
    return Color(lanes[0], lanes[1], lanes[2]);
  }
  using Sum = __m128;
  GSPM_TARGET_V3 static Sum zero() { return _mm_setzero_ps(); }
};
#endif

// The same sums one sample at a time, on any CPU.
struct Portable {
  using View = RadianceLookup::GatherView;
  static View makeView(const RadianceLookup::GatherView& g) { return g; }
  static Color runRadiance(const View& g, uint32_t tri, uint32_t partner, const uint32_t* hit,
                           const Vec2* uv, const float* w, const float* h, size_t a, size_t n,
                           size_t& end) {
    Color run(0.0f);
    for (end = a; end < n && (hit[end] == tri || hit[end] == partner); ++end)
      if (g.res != 0) run += w[end] * RadianceLookup::irradiance(g, uv[end].x, uv[end].y, h[end]);
    return g.albedoOverPi * run;
  }
  static size_t pastMisses(const uint32_t* hit, size_t a, size_t n) {
    while (a < n && hit[a] == kNoTriangle) ++a;
    return a;
  }
  static Color toColor(const Color& c) { return c; }
  using Sum = Color;
  static Sum zero() { return Color(0.0f); }
};

// The views of the charts met in the current gather point, by chart (the
// chart's first triangle): the thread's scratch, kept in its GatherContext.
template <typename K>
struct LookupScratch final : RadianceScratch {
  ChartTable<typename K::View> views;
  size_t bytes() const override { return views.bytes(); }
};

// Consecutive samples mostly hit the same chart (the sets are ordered along
// lines; ~9 samples a run at 2113 in the Cornell box): each run is summed
// with its chart's view and its albedo applied once. K: avx2 or portable.
template <typename K>
[[gnu::always_inline]] inline Color sumRuns(const RadianceLookup& lookup, const GatherFrame& frame,
                                            const SampleSet& samples, GatherContext& ctx) {
  ChartTable<typename K::View>& views = ctx.radianceScratch<LookupScratch<K>>().views;
  views.clear();
  const GatherHits& hits = ctx.hits;
  const Vec2* uv = samples.positions().data();
  const float* weight = samples.weights().data();
  const uint32_t* hitTriangle = hits.triangle.data();
  const float* height = hits.height.data();
  const size_t n = samples.size();
  // Consecutive samples mostly hit the same chart (the sets are ordered along
  // lines; ~9 samples a run at 2113 in the Cornell box): each run is summed
  // with its chart's view and its albedo applied once.
  typename K::Sum sum = K::zero();
  for (size_t a = 0; a < n;) {
    const uint32_t tri = hitTriangle[a];
    if (tri == kNoTriangle) {
      a = K::pastMisses(hitTriangle, a, n);
      continue;
    }
    // One view per chart: both halves of a parallelogram are found under the first.
    const uint32_t partner = lookup.partner(tri), chart = std::min(tri, partner);
    const typename K::View* view = views.find(chart);
    if (!view)
      view = &(views.add(chart) = K::makeView(lookup.viewFrom(chart, frame.origin, frame.frame)));
    size_t end = a;
    sum += K::runRadiance(*view, tri, partner, hitTriangle, uv, weight, height, a, n, end);
    a = end;
  }
  return K::toColor(sum);
}

#if GSPM_HAVE_V3
GSPM_TARGET_V3 Color irradianceV3(const RadianceLookup& lookup, const GatherFrame& frame,
                                  const SampleSet& samples, GatherContext& ctx) {
  return sumRuns<Avx2>(lookup, frame, samples, ctx);
}
#endif
Color irradiancePortable(const RadianceLookup& lookup, const GatherFrame& frame,
                         const SampleSet& samples, GatherContext& ctx) {
  return sumRuns<Portable>(lookup, frame, samples, ctx);
}

}  // namespace

Color PhotonMapRadiance::irradiance(const GatherFrame& frame, const SampleSet& samples,
                                    GatherContext& ctx, Rng&) const {
  // (lookup_ passed as a local reference: the loop then reads partner() with
  // one load less than through this, reloaded after every out-of-line call.)
#if GSPM_HAVE_V3
  if (isa_ == Isa::X86_64_V3) return irradianceV3(lookup_, frame, samples, ctx);
#endif
  return irradiancePortable(lookup_, frame, samples, ctx);
}

}  // namespace gspm
