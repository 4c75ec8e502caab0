// A photon map: the photons of one pass in a nanoflann kd-tree (an adaptor
// that points into the photon array), k-nearest queries inside a maximum
// radius that reject photons by surface normal and by path tag, and the
// cone-filtered irradiance / outgoing-radiance estimates (Jensen 2001).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/math.hpp"
#include "photon/photon.hpp"

namespace gspm {

// Which photons a query accepts.
struct PhotonFilter {
  // Reject photons whose stored normal n_p has dot(n_p, normal) < normalCosine.
  bool useNormal = false;
  Vec3 normal{0.0f, 0.0f, 1.0f};
  float normalCosine = 0.9f;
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

struct EstimateParams {
  int k = 64;
  float maxRadius = 1.0f;
  float normalCosine = 0.9f;
  float coneK = 1.1f;
  uint32_t pathMask = PhotonFilter::kAllPaths;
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
