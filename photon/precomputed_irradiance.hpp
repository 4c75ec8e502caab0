// Irradiance precomputed from the global photon map, for the final gather's
// Lo(y) (DESIGN.md §5).
//
// PrecomputedIrradiance is Christensen's (1999) step: the irradiance estimate
// (k nearest photons, cone filter) evaluated once at every stride-th photon;
// a lookup is then the nearest precomputed point that the estimate's filter
// accepts (normal and tangent plane). That nearest search is still a kd-tree
// query (~1 us), far too slow for a gather of 2113 samples, so RadianceLookup
// resamples the map once into an atlas: one chart per triangle, or per
// parallelogram of two triangles (a split quad), a few texels per chart and
// side on a grid over its barycentric square, read from (triangle, point,
// normal) in a few tens of nanoseconds and no search at all. Each texel holds
// the estimate at its own centre, on its own surface (TexelFill::Estimate);
// the precomputed points only say which texels have photons near them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/math.hpp"
#include "engine/scene.hpp"
#include "photon/photon_map.hpp"

namespace gspm {

class PrecomputedIrradiance {
 public:
  // The points to precompute at: photons 0, stride, 2 stride, ... of `traced`,
  // the photons in the order they were traced. Not the map's leaf order: the
  // tree's layout moves when float rounding does (a scaled copy of a scene),
  // and a choice of points that followed it would change the image's noise.
  static std::vector<Photon> everyNth(const std::vector<Photon>& traced, int stride);
  // Estimates irradiance from `global` at `sites` (parallel, deterministic).
  // estimate = false keeps the sites as they are (power: the photon's, not an
  // irradiance): enough for RadianceLookup's TexelFill::Estimate, which asks
  // the points only whether a texel has photons near it.
  void build(const PhotonMap& global, const EstimateParams& params, std::vector<Photon> sites,
             bool estimate = true);

  size_t size() const { return points_.size(); }
  size_t bytes() const { return points_.bytes(); }
  // Irradiance of the nearest precomputed point within params.maxRadius that
  // params' filter at (p, n) accepts (params.filterAt: normal, tangent plane);
  // false (and E = 0) if none.
  bool nearest(const Vec3& p, const Vec3& n, const EstimateParams& params, Color& E) const;
  // The precomputed points; `power` holds the irradiance at `position`.
  const std::vector<Photon>& points() const { return points_.photons(); }

 private:
  PhotonMap points_;
};

// How RadianceLookup fills a texel that has a precomputed point near it.
enum class TexelFill {
  // The irradiance estimate of the global map at the texel's centre, with
  // the texel's own normal and plane: every texel reads its own surface, and
  // near a contact or in a shadow's dark side it does not take the value of
  // a precomputed point farther away (those follow the photons, so they are
  // sparse exactly where the light is low). The default.
  Estimate,
  // The irradiance of the nearest precomputed point (the first atlas: one
  // k-NN per precomputed point, not per texel; kept to measure against).
  NearestPoint,
};

class RadianceLookup {
 public:
  // texelSize: world-space spacing of the atlas texels (the precomputed
  // points' spacing is a good choice). A texel side whose centre has no
  // precomputed point that `params`' filter accepts within params.maxRadius
  // holds 0; the others hold what `fill` says, from `global` with `params`.
  void build(const Scene& scene, const PhotonMap& global, const PrecomputedIrradiance& pre,
             const EstimateParams& params, float texelSize, TexelFill fill = TexelFill::Estimate);
  // The atlas' texel size for a global map of `storedPhotons` photons
  // estimated with k of them and precomputed at one photon in `stride`:
  // texels about as far apart as the precomputed points, i.e. the k-NN
  // radius from the mean photon density on diffuse surfaces, shrunk by
  // sqrt(stride); at most maxRadius. holdsPhotons (per triangle, optional):
  // only the triangles that hold photons count, so that geometry no photon
  // reaches (below a floor, inside a closed box) does not coarsen the atlas
  // of the rest; without it every diffuse triangle counts.
  static float texelSizeFor(const Scene& scene, size_t storedPhotons, int k, int stride,
                            float maxRadius, const std::vector<uint8_t>* holdsPhotons = nullptr);

  bool empty() const { return tris_.empty(); }
  size_t triangleCount() const { return tris_.size(); }
  // The other half of `triangle`'s parallelogram chart, or `triangle` itself:
  // the two halves of a split quad share one chart (the same texels, the same
  // view), so a gather's run of samples may cross the diagonal.
  uint32_t partner(uint32_t triangle) const { return partner_[triangle]; }
  // Outgoing radiance albedo/pi * E at a point of triangle `triangle` seen
  // from the side of `normal` (the face normal turned toward the viewer).
  // Zero for non-diffuse triangles: a mirror's or glass's Lo is not a
  // function of its irradiance. No search: O(1).
  Color outgoing(uint32_t triangle, const Vec3& point, const Vec3& normal) const {
    const Tri& t = tris_[triangle];
    if (t.resolution == 0) return Color(0.0f);
    return t.albedoOverPi * irradianceAt(t, point, normal);
  }
  Color irradiance(uint32_t triangle, const Vec3& point, const Vec3& normal) const {
    const Tri& t = tris_[triangle];
    if (t.resolution == 0) return Color(0.0f);
    return irradianceAt(t, point, normal);
  }

  // One triangle's atlas as seen from a gather origin o with frame (t, b, n).
  // A hit at height h along the local direction (u, v, 1) has texel
  // coordinates x = cx + h (ax u + bx v + gx), y likewise: no 3D point and
  // no side test per sample, only per triangle and gather point.
  struct GatherView {
    float cx = 0, ax = 0, bx = 0, gx = 0, cy = 0, ay = 0, by = 0, gy = 0;
    float maxCoord = 0;             // res - 1
    int res = 0;                    // 0: not diffuse, Lo = 0
    const Color* texels = nullptr;  // the side that faces o
    Color albedoOverPi{0.0f};
  };
  GatherView viewFrom(uint32_t triangle, const Vec3& origin, const Frame& frame) const;
  // Lo toward o of a hit at (u, v) and height h, from the nearest texel: the
  // gather averages thousands of these, so a bilinear read (4 loads, twice
  // the cost) bought nothing measurable (mean relative difference against
  // the path-traced Cornell box 0.04354 nearest, 0.04346 bilinear).
  static Color outgoing(const GatherView& g, float u, float v, float h) {
    return g.albedoOverPi * irradiance(g, u, v, h);
  }
  // The irradiance texel alone (Lo = albedoOverPi * this). max(0, x) maps a
  // NaN coordinate to texel 0 rather than out of the atlas.
  static const Color& irradiance(const GatherView& g, float u, float v, float h) {
    const float x = std::min(std::max(0.0f, g.cx + h * (g.ax * u + g.bx * v + g.gx)), g.maxCoord);
    const float y = std::min(std::max(0.0f, g.cy + h * (g.ay * u + g.by * v + g.gy)), g.maxCoord);
    const int xi = static_cast<int>(x), yi = static_cast<int>(y);
    return g.texels[yi * g.res + xi];
  }

  size_t texelCount() const { return texels_.empty() ? 0 : texels_.size() - 1; }
  size_t bytes() const {
    return texels_.capacity() * sizeof(Color) + tris_.capacity() * sizeof(Tri) +
           partner_.capacity() * sizeof(uint32_t);
  }
  float texelSize() const { return texelSize_; }

 private:
  struct Tri {
    Vec3 origin{0.0f};  // the chart's corner (vertex 0 of a lone triangle)
    Vec3 dual1{0.0f};   // b1 = dot(p - origin, dual1)
    Vec3 dual2{0.0f};   // b2 = dot(p - origin, dual2)
    Vec3 normal{0.0f};  // unit face normal (front side)
    Color albedoOverPi{0.0f};
    uint32_t offset = 0;      // first texel of the front side; the back follows
    uint32_t resolution = 0;  // texels per barycentric axis; 0: not diffuse
  };

  // The texel of point p on the side of n: the nearest-texel read of the
  // gather (irradiance(GatherView, ...)), from the point instead of the
  // sample's direction and height.
  Color irradianceAt(const Tri& t, const Vec3& p, const Vec3& n) const {
    const Vec3 d = p - t.origin;
    const float fr = static_cast<float>(t.resolution);
    const float maxCoord = std::nextafter(fr, 0.0f);  // int(maxCoord) = res - 1
    const float x = std::min(std::max(0.0f, glm::dot(d, t.dual1) * fr), maxCoord);
    const float y = std::min(std::max(0.0f, glm::dot(d, t.dual2) * fr), maxCoord);
    const uint32_t side = glm::dot(n, t.normal) >= 0.0f ? 0u : t.resolution * t.resolution;
    const Color* texel = texels_.data() + t.offset + side;
    return texel[static_cast<uint32_t>(y) * t.resolution + static_cast<uint32_t>(x)];
  }

  std::vector<Tri> tris_;  // per triangle; both halves of a parallelogram hold its chart
  std::vector<uint32_t> partner_;
  std::vector<Color> texels_;  // irradiance, plus one texel of padding at the end
  float texelSize_ = 0.0f;
};

// Error of RadianceLookup against the direct k-NN estimate of the same map, at
// `samples` random points on diffuse triangles (area-weighted; on the side the
// lookup sees more light; points where everything is zero are skipped).
// The k-NN estimate is itself noisy (~1/sqrt(k)), so both are also compared
// with a low-noise estimate from referenceK (default 8k) photons: if the lookup
// is about as close to it as the k-NN estimate is, the lookup loses nothing.
struct LookupError {
  int points = 0;
  double meanRelative = 0.0;       // lookup vs k-NN: sum |L_lookup - L_knn| / sum L_knn (luminance)
  double rmsRelative = 0.0;        // lookup vs k-NN: sqrt(sum (L_lookup - L_knn)^2 / sum L_knn^2)
  double lookupVsReference = 0.0;  // mean relative, lookup vs the referenceK estimate
  double knnVsReference = 0.0;     // mean relative, k-NN vs the referenceK estimate
  double knnSeconds = 0.0, lookupSeconds = 0.0;  // per query, one thread
};
LookupError measureLookupError(const Scene& scene, const PhotonMap& global,
                               const RadianceLookup& lookup, const EstimateParams& params,
                               int samples, uint64_t seed, int referenceK = 0);

}  // namespace gspm
