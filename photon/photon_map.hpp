// A photon map: the photons of one pass in a nanoflann kd-tree (an adaptor
// that points into the photon array), k-nearest queries inside a maximum
// radius that reject photons by surface normal, by distance from the query's
// tangent plane and by path tag, and the cone-filtered irradiance /
// outgoing-radiance estimates (Jensen 2001).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/math.hpp"
#include "photon/photon.hpp"

namespace gspm {

// Which photons a query accepts: those of surfaces compatible with the query
// point (the normal and plane tests), of the wanted paths.
struct PhotonFilter {
  // Reject photons whose stored normal n_p has dot(n_p, normal) < normalCosine.
  bool useNormal = false;
  Vec3 normal{0.0f, 0.0f, 1.0f};
  float normalCosine = 0.9f;
  // Reject photons x_p off the tangent plane through `point` with normal
  // `normal`: kept if |dot(x_p - point, normal)| <= planeSine |x_p - point| +
  // planeSlack, i.e. seen from the query point at most asin(planeSine) above
  // or below its plane (planeSlack absorbs float rounding of positions that
  // lie on the plane). So the distance from the plane is bounded by
  // planeSine times the search radius, whatever radius the k-NN search ends
  // with. What the normal test alone lets through: a parallel surface a
  // step away (a box's top against the floor in front of it, a thin slab's
  // two sides, a stair), a surface meeting this one at a shallow angle.
  bool usePlane = false;
  Vec3 point{0.0f};
  float planeSine = 0.2236068f;  // planeSineFor(0.9)
  float planeSlack = 0.0f;

  // The plane test that never rejects what the normal test keeps on a smooth
  // surface: on a sphere, a point whose normal is theta away from the query's
  // lies theta / 2 below its tangent plane, so sin(acos(normalCosine) / 2).
  static float planeSineFor(float normalCosine) {
    return std::sqrt(std::max(0.0f, 0.5f * (1.0f - normalCosine)));
  }
  // Bit (1 << PhotonPath) set: accepted.
  uint32_t pathMask = 0x7u;

  static constexpr uint32_t bit(PhotonPath p) { return 1u << static_cast<uint32_t>(p); }
  static constexpr uint32_t kAllPaths = 0x7u;
  static constexpr uint32_t kIndirectOnly = 1u << static_cast<uint32_t>(PhotonPath::Indirect);
};

struct PhotonNeighbor {
  uint32_t index = 0;  // into PhotonMap::photons()
  float dist2 = 0.0f;  // squared distance to the query point
};

// What an irradiance estimate reads: the k nearest photons within maxRadius
// that the filter of these parameters accepts (every estimate uses the normal
// test; planeTest adds the tangent-plane test, with
// PhotonFilter::planeSineFor(normalCosine) and a slack of
// kPlaneSlackFraction * maxRadius).
struct EstimateParams {
  int k = 64;
  float maxRadius = 1.0f;
  float normalCosine = 0.9f;
  bool planeTest = true;
  float coneK = 1.1f;
  uint32_t pathMask = PhotonFilter::kAllPaths;

  static constexpr float kPlaneSlackFraction = 1e-3f;
  // The filter of an estimate at point p with normal n.
  PhotonFilter filterAt(const Vec3& p, const Vec3& n) const {
    PhotonFilter f;
    f.useNormal = true;
    f.normal = n;
    f.normalCosine = normalCosine;
    f.usePlane = planeTest;
    f.point = p;
    f.planeSine = PhotonFilter::planeSineFor(normalCosine);
    f.planeSlack = kPlaneSlackFraction * maxRadius;
    f.pathMask = pathMask;
    return f;
  }
};

class PhotonMap {
 public:
  PhotonMap();
  explicit PhotonMap(std::vector<Photon> photons);
  ~PhotonMap();
  PhotonMap(PhotonMap&&) noexcept;
  PhotonMap& operator=(PhotonMap&&) noexcept;

  // Replaces the photons and builds the kd-tree over their positions.
  // leafOrder: afterwards keep the photons in the tree's leaf order, so that a
  // leaf's photons are contiguous (photons() is then a deterministic
  // permutation of the input). Costs ~0.1 s per 1M photons once and makes
  // every k-NN query ~1.5x faster; off keeps the input order.
  void build(std::vector<Photon> photons, bool leafOrder = true);

  size_t size() const;
  bool empty() const { return size() == 0; }
  const std::vector<Photon>& photons() const;
  // Photon array plus kd-tree memory.
  size_t bytes() const;

  // Up to k nearest photons accepted by `filter` with distance < maxRadius,
  // written to out[0..count) in no particular order; returns count.
  // out must hold k entries. Thread-safe.
  int nearest(const Vec3& p, int k, float maxRadius, const PhotonFilter& filter,
              PhotonNeighbor* out) const;
  // Every photon with distance < radius (no filter), unsorted.
  void withinRadius(const Vec3& p, float radius, std::vector<PhotonNeighbor>& out) const;

  // Irradiance at p on a surface with unit normal n (the side light arrives
  // on), from the k nearest photons inside the max radius with a cone filter.
  // With fewer than k photons found the disc of radius maxRadius is the area.
  Color irradiance(const Vec3& p, const Vec3& n, const EstimateParams& params) const;
  // Outgoing radiance of a diffuse surface of reflectance `albedo`: albedo/pi * E.
  Color radiance(const Vec3& p, const Vec3& n, const Color& albedo,
                 const EstimateParams& params) const {
    return albedo * kInvPi * irradiance(p, n, params);
  }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gspm
