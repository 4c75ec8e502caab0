#include "photon/precomputed_irradiance.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <numeric>
#include <optional>

#include "engine/rng.hpp"
#include "engine/triangle_sampler.hpp"

namespace gspm {

std::vector<Photon> PrecomputedIrradiance::everyNth(const std::vector<Photon>& traced, int stride) {
  const size_t step = static_cast<size_t>(std::max(1, stride));
  std::vector<Photon> sites;
  sites.reserve((traced.size() + step - 1) / step);
  for (size_t i = 0; i < traced.size(); i += step) sites.push_back(traced[i]);
  return sites;
}

void PrecomputedIrradiance::build(const PhotonMap& global, const EstimateParams& params,
                                  std::vector<Photon> sites, bool estimate) {
  if (estimate)
    tbb::parallel_for(
        tbb::blocked_range<size_t>(0, sites.size(), 256), [&](const tbb::blocked_range<size_t>& r) {
          for (size_t i = r.begin(); i != r.end(); ++i)
            sites[i].power = global.irradiance(sites[i].position, sites[i].normal(), params);
        });
  points_.build(std::move(sites));
}

bool PrecomputedIrradiance::nearest(const Vec3& p, const Vec3& n, const EstimateParams& params,
                                    Color& E) const {
  PhotonFilter filter = params.filterAt(p, n);
  filter.pathMask = PhotonFilter::kAllPaths;  // the points carry their photon's tag, not a path's
  PhotonNeighbor nb;
  if (points_.nearest(p, 1, params.maxRadius, filter, &nb) == 0) {
    E = Color(0.0f);
    return false;
  }
  E = points_.photons()[nb.index].power;
  return true;
}

RadianceLookup::GatherView RadianceLookup::viewFrom(uint32_t triangle, const Vec3& origin,
                                                    const Frame& frame) const {
  const Tri& t = tris_[triangle];
  GatherView g;
  if (t.resolution == 0) return g;
  const float fr = static_cast<float>(t.resolution);
  const Vec3 d = origin - t.origin;
  // Texel coordinate x = b1 res with b1 = dot(y - v0, dual1), read at the
  // texel floor(x) (texel k covers [k, k + 1)); irradianceAt's bilinear read
  // has x = b1 res - 1/2, the texels' centres at k + 1/2 of this x.
  g.cx = fr * glm::dot(d, t.dual1);
  g.ax = fr * glm::dot(frame.t, t.dual1);
  g.bx = fr * glm::dot(frame.b, t.dual1);
  g.gx = fr * glm::dot(frame.n, t.dual1);
  g.cy = fr * glm::dot(d, t.dual2);
  g.ay = fr * glm::dot(frame.t, t.dual2);
  g.by = fr * glm::dot(frame.b, t.dual2);
  g.gy = fr * glm::dot(frame.n, t.dual2);
  g.res = static_cast<int>(t.resolution);
  g.maxCoord = std::nextafter(fr, 0.0f);  // int(maxCoord) = res - 1
  const uint32_t side = glm::dot(d, t.normal) >= 0.0f ? 0u : t.resolution * t.resolution;
  g.texels = texels_.data() + t.offset + side;
  g.albedoOverPi = t.albedoOverPi;
  return g;
}

namespace {

// A chart of the atlas: origin + s e1 + t e2 over s, t in [0, 1], the whole
// square (a parallelogram, two triangles) or the half s + t <= 1 (one).
struct Chart {
  Vec3 origin{0.0f}, e1{0.0f}, e2{0.0f};
  bool parallelogram = false;
};

// Triangle t and its quad partner u (Scene::quadPartner, u > t: same shape
// and material) as one parallelogram chart, if the two corners x, y off
// the shared diagonal d0 d1 have x + y = d0 + d1 (the chart is affine).
// The chart then has origin d0 and edges x - d0, y - d0.
std::optional<Chart> parallelogram(const Scene& scene, uint32_t t) {
  const uint32_t u = scene.quadPartner[t];
  if (u <= t) return std::nullopt;
  for (int i = 0; i < 3; ++i)      // x = corner i of t, not shared
    for (int j = 0; j < 3; ++j) {  // y = corner j of u, not shared
      const Vec3 x = scene.vertex(t, i), y = scene.vertex(u, j);
      const Vec3 d0 = scene.vertex(t, (i + 1) % 3), d1 = scene.vertex(t, (i + 2) % 3);
      const Vec3 o0 = scene.vertex(u, (j + 1) % 3), o1 = scene.vertex(u, (j + 2) % 3);
      const bool shared = (o0 == d0 && o1 == d1) || (o0 == d1 && o1 == d0);
      if (!shared) continue;
      const float size = glm::length(d1 - d0);
      if (!(size > 0.0f) || glm::length(x + y - d0 - d1) > 1e-5f * size) return std::nullopt;
      return Chart{d0, x - d0, y - d0, true};
    }
  return std::nullopt;
}

}  // namespace

float RadianceLookup::texelSizeFor(const Scene& scene, size_t storedPhotons, int k, int stride,
                                   float maxRadius, const std::vector<uint8_t>* holdsPhotons) {
  double area = 0.0;
  for (uint32_t t = 0; t < scene.triangleCount(); ++t)
    if (scene.materialOf(t).isDiffuse() &&
        (!holdsPhotons || holdsPhotons->size() != scene.triangleCount() || (*holdsPhotons)[t]))
      area += double(scene.triangleArea[t]);
  const double knnRadius = std::sqrt(double(k) * area / (double(kPi) * double(storedPhotons)));
  return static_cast<float>(
      std::min<double>(maxRadius, 2.0 * knnRadius / std::sqrt(double(stride))));
}

void RadianceLookup::build(const Scene& scene, const PhotonMap& global,
                           const PrecomputedIrradiance& pre, const EstimateParams& params,
                           float texelSize, TexelFill fill) {
  constexpr uint32_t kMaxResolution = 64;
  constexpr size_t kMaxTexels = size_t(1) << 25;  // 32M texels (384 MB): a hard cap
  texelSize_ = texelSize > 0.0f ? texelSize : 1.0f;
  const uint32_t count = static_cast<uint32_t>(scene.triangleCount());
  tris_.assign(count, Tri{});
  partner_.resize(count);
  std::iota(partner_.begin(), partner_.end(), 0u);
  // The second half of a parallelogram: its first half holds the chart.
  auto secondHalf = [&](uint32_t t) { return partner_[t] < t; };
  std::vector<Chart> charts(count);
  size_t total = 0;
  for (uint32_t t = 0; t < count; ++t) {
    if (secondHalf(t)) continue;
    const Material& m = scene.materialOf(t);
    if (!m.isDiffuse()) continue;
    Chart chart;
    if (auto pair = parallelogram(scene, t)) {
      chart = *pair;
      partner_[t] = scene.quadPartner[t];
      partner_[scene.quadPartner[t]] = t;
    } else {
      chart = {scene.vertex(t, 0), scene.vertex(t, 1) - scene.vertex(t, 0),
               scene.vertex(t, 2) - scene.vertex(t, 0), false};
    }
    Tri& tri = tris_[t];
    const Vec3 e1 = chart.e1, e2 = chart.e2;
    const double e11 = glm::dot(e1, e1), e12 = glm::dot(e1, e2), e22 = glm::dot(e2, e2);
    const double det = e11 * e22 - e12 * e12;
    tri.origin = chart.origin;
    tri.normal = scene.faceNormal[t];
    tri.albedoOverPi = scene.meanAlbedo(t) * kInvPi;  // a texture prefiltered per triangle
    if (det > 0.0 && std::isfinite(det)) {
      tri.dual1 = Vec3((e22 * glm::dvec3(e1) - e12 * glm::dvec3(e2)) / det);
      tri.dual2 = Vec3((e11 * glm::dvec3(e2) - e12 * glm::dvec3(e1)) / det);
    }
    // Texels no farther apart than texelSize along the chart's longest extent.
    const double longest = chart.parallelogram
                               ? std::max(e11, e22)
                               : std::max({e11, e22, double(glm::dot(e2 - e1, e2 - e1))});
    const float want = std::ceil(static_cast<float>(std::sqrt(longest)) / texelSize_);
    tri.resolution = static_cast<uint32_t>(std::clamp(want, 1.0f, float(kMaxResolution)));
    tri.offset = static_cast<uint32_t>(total);
    total += 2u * tri.resolution * tri.resolution;
    charts[t] = chart;
  }
  if (total > kMaxTexels) {
    // Too fine for the memory cap: fall back to a single texel per side.
    total = 0;
    for (uint32_t t = 0; t < count; ++t) {
      Tri& tri = tris_[t];
      if (tri.resolution == 0 || secondHalf(t)) continue;
      tri.resolution = 1;
      tri.offset = static_cast<uint32_t>(total);
      total += 2;
    }
  }
  // One texel of padding: the gather reads texels 16 bytes at a time.
  texels_.assign(total + 1, Color(0.0f));

  // With TexelFill::Estimate a k-NN estimate runs only at the texels whose
  // index is even or last along both axes (a quarter of a large chart's);
  // each other texel takes the mean of its two or four estimated neighbours,
  // i.e. the linear interpolation half-way. The estimate is smooth at the
  // scale of its radius, about two texels at the mean photon density
  // (texelSizeFor) and more where the light is low, so this loses little;
  // a chart's first and last texels, along a contact or a corner, keep their
  // own estimates. A full estimate per texel cost 7x the old precompute on
  // the example interior (630k texels).
  auto estimated = [&](uint32_t i, uint32_t res) {
    return fill != TexelFill::Estimate || i % 2 == 0 || i + 1 == res;
  };
  // One work item per texel row of a chart side: with an estimate per texel
  // a chart of 64 x 64 texels is too much for one task.
  struct Row {
    uint32_t tri, side, j;
  };
  std::vector<Row> rows, between;
  for (uint32_t t = 0; t < count; ++t) {
    const Tri& tri = tris_[t];
    if (tri.resolution == 0 || secondHalf(t)) continue;
    for (uint32_t side = 0; side < 2; ++side)
      for (uint32_t j = 0; j < tri.resolution; ++j) {
        rows.push_back({t, side, j});
        if (fill == TexelFill::Estimate && tri.resolution > 2) between.push_back({t, side, j});
      }
  }
  tbb::parallel_for(tbb::blocked_range<size_t>(0, rows.size(), 8),
                    [&](const tbb::blocked_range<size_t>& range) {
                      for (size_t r = range.begin(); r != range.end(); ++r) {
                        const auto [t, side, j] = rows[r];
                        const Tri& tri = tris_[t];
                        const Chart& chart = charts[t];
                        const uint32_t res = tri.resolution;
                        if (!estimated(j, res)) continue;
                        const float inv = 1.0f / static_cast<float>(res);
                        const Vec3 n = side == 0 ? tri.normal : -tri.normal;
                        Color* out = texels_.data() + tri.offset + side * res * res + j * res;
                        for (uint32_t i = 0; i < res; ++i) {
                          if (!estimated(i, res)) continue;
                          float b1 = (static_cast<float>(i) + 0.5f) * inv,
                                b2 = (static_cast<float>(j) + 0.5f) * inv;
                          // A triangle's texels past the hypotenuse are read near it:
                          // give them the value at the nearest edge point, pulled a
                          // hair inside.
                          const float s = b1 + b2;
                          const float limit = 1.0f - 0.25f * inv;
                          if (!chart.parallelogram && s > limit) {
                            b1 *= limit / s;
                            b2 *= limit / s;
                          }
                          const Vec3 p = chart.origin + b1 * chart.e1 + b2 * chart.e2;
                          Color E;
                          if (pre.nearest(p, n, params, E) && fill == TexelFill::Estimate)
                            E = global.irradiance(p, n, params);
                          out[i] = E;
                        }
                      }
                    });
  // The texels between: every neighbour they read was estimated above.
  tbb::parallel_for(tbb::blocked_range<size_t>(0, between.size(), 16),
                    [&](const tbb::blocked_range<size_t>& range) {
                      for (size_t r = range.begin(); r != range.end(); ++r) {
                        const auto [t, side, j] = between[r];
                        const uint32_t res = tris_[t].resolution;
                        Color* texels = texels_.data() + tris_[t].offset + side * res * res;
                        auto at = [&](uint32_t i, uint32_t jj) -> Color& {
                          return texels[jj * res + i];
                        };
                        const bool rowEstimated = estimated(j, res);
                        for (uint32_t i = 0; i < res; ++i) {
                          const bool columnEstimated = estimated(i, res);
                          if (rowEstimated && columnEstimated) continue;
                          if (rowEstimated)
                            at(i, j) = 0.5f * (at(i - 1, j) + at(i + 1, j));
                          else if (columnEstimated)
                            at(i, j) = 0.5f * (at(i, j - 1) + at(i, j + 1));
                          else
                            at(i, j) = 0.25f * (at(i - 1, j - 1) + at(i + 1, j - 1) +
                                                at(i - 1, j + 1) + at(i + 1, j + 1));
                        }
                      }
                    });
  // The second half of each parallelogram reads its first half's chart.
  for (uint32_t t = 0; t < count; ++t)
    if (secondHalf(t)) tris_[t] = tris_[partner_[t]];
}

LookupError measureLookupError(const Scene& scene, const PhotonMap& global,
                               const RadianceLookup& lookup, const EstimateParams& params,
                               int samples, uint64_t seed, int referenceK) {
  LookupError err;
  const auto diffuse = TriangleSampler<double>::byArea(
      scene, [&](uint32_t t) { return scene.materialOf(t).isDiffuse(); });
  if (diffuse.empty() || samples <= 0) return err;
  struct Query {
    uint32_t tri;
    Vec3 p, n;
  };
  std::vector<Query> queries;
  Rng rng(seed, RngDomain::Test, 0);
  for (int i = 0; i < samples; ++i) {
    const uint32_t t = diffuse.triangle(diffuse.pick(rng.uniformDouble()));
    const float u1 = rng.uniform(), u2 = rng.uniform();
    const Barycentrics b = uniformTriangleBarycentrics(u1, u2);
    const Vec3 p = scene.pointOn(t, b.b1, b.b2);
    const Vec3 n = scene.faceNormal[t];
    const bool back =
        luminance(lookup.irradiance(t, p, -n)) > luminance(lookup.irradiance(t, p, n));
    queries.push_back({t, p, back ? -n : n});
  }
  std::vector<Color> knn(queries.size()), fast(queries.size()), ref(queries.size());
  const auto t0 = std::chrono::steady_clock::now();
  for (size_t i = 0; i < queries.size(); ++i)
    knn[i] = global.radiance(queries[i].p, queries[i].n, scene.meanAlbedo(queries[i].tri), params);
  const auto t1 = std::chrono::steady_clock::now();
  for (size_t i = 0; i < queries.size(); ++i)
    fast[i] = lookup.outgoing(queries[i].tri, queries[i].p, queries[i].n);
  const auto t2 = std::chrono::steady_clock::now();
  EstimateParams refParams = params;
  refParams.k = referenceK > 0 ? referenceK : 8 * params.k;
  for (size_t i = 0; i < queries.size(); ++i)
    ref[i] =
        global.radiance(queries[i].p, queries[i].n, scene.meanAlbedo(queries[i].tri), refParams);
  double sumAbs = 0.0, sumRef = 0.0, sumSq = 0.0, sumRefSq = 0.0;
  double lookupRefAbs = 0.0, knnRefAbs = 0.0, refSum = 0.0;
  for (size_t i = 0; i < queries.size(); ++i) {
    const double a = double(luminance(fast[i])), b = double(luminance(knn[i])),
                 c = double(luminance(ref[i]));
    if (a == 0.0 && b == 0.0 && c == 0.0) continue;
    ++err.points;
    sumAbs += std::abs(a - b);
    sumRef += b;
    sumSq += (a - b) * (a - b);
    sumRefSq += b * b;
    lookupRefAbs += std::abs(a - c);
    knnRefAbs += std::abs(b - c);
    refSum += c;
  }
  err.meanRelative = sumRef > 0.0 ? sumAbs / sumRef : 0.0;
  err.rmsRelative = sumRefSq > 0.0 ? std::sqrt(sumSq / sumRefSq) : 0.0;
  err.lookupVsReference = refSum > 0.0 ? lookupRefAbs / refSum : 0.0;
  err.knnVsReference = refSum > 0.0 ? knnRefAbs / refSum : 0.0;
  err.knnSeconds = std::chrono::duration<double>(t1 - t0).count() / double(queries.size());
  err.lookupSeconds = std::chrono::duration<double>(t2 - t1).count() / double(queries.size());
  return err;
}

}  // namespace gspm
