#include "photon/photon_map.hpp"

#include <algorithm>
#include <nanoflann.hpp>
#include <utility>

namespace gspm {

namespace {

// nanoflann's dataset adaptor over a compact copy of the photon positions
// (12 bytes a point instead of 32: the build and the distance tests touch
// less memory).
struct PhotonCloud {
  const std::vector<Vec3>* positions = nullptr;
  size_t kdtree_get_point_count() const { return positions->size(); }
  float kdtree_get_pt(uint32_t i, size_t dim) const { return (*positions)[i][int(dim)]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<float, PhotonCloud, float, uint32_t>, PhotonCloud, 3, uint32_t>;

// Cheap normal test on the packed normal: the octahedral decode without the
// normalisation, compared through squares.
inline bool normalAgrees(uint32_t packed, const Vec3& n, float cosMin) {
  constexpr int bits = Photon::kNormalBits;
  constexpr uint32_t mask = (1u << bits) - 1u;
  const float ex = octahedral::dequantise(packed & mask, bits);
  const float ey = octahedral::dequantise((packed >> bits) & mask, bits);
  float vx = ex, vy = ey;
  const float vz = 1.0f - std::abs(ex) - std::abs(ey);
  const float t = std::max(-vz, 0.0f);
  vx += vx >= 0.0f ? -t : t;
  vy += vy >= 0.0f ? -t : t;
  const float d = vx * n.x + vy * n.y + vz * n.z;
  if (cosMin <= 0.0f) return d >= cosMin * std::sqrt(vx * vx + vy * vy + vz * vz);
  return d > 0.0f && d * d >= cosMin * cosMin * (vx * vx + vy * vy + vz * vz);
}

// k nearest accepted photons within a radius: a bounded max-heap (no sorting;
// nanoflann's KNNResultSet keeps its list sorted by insertion, which costs at
// k = 50..100). Rejecting inside addPoint keeps the k accepted ones.
class FilteredKnnResult {
 public:
  FilteredKnnResult(PhotonNeighbor* out, int k, float maxDist2, const Photon* photons,
                    const PhotonFilter& filter)
      : out_(out),
        k_(k),
        worst2_(maxDist2),
        photons_(photons),
        filter_(filter),
        sine2_(filter.planeSine * filter.planeSine) {}

  size_t size() const { return static_cast<size_t>(count_); }
  bool full() const { return count_ == k_; }
  float worstDist() const { return worst2_; }

  bool addPoint(float d2, uint32_t index) {
    if (d2 >= worst2_) return true;  // the bound tightened inside the leaf
    const Photon& p = photons_[index];
    if (filter_.pathMask != PhotonFilter::kAllPaths &&
        !(filter_.pathMask & (1u << ((p.packedNormal >> 24) & 3u))))
      return true;
    if (filter_.useNormal && !normalAgrees(p.packedNormal, filter_.normal, filter_.normalCosine))
      return true;
    if (filter_.usePlane) {
      // |h| <= sine |d| + slack, in squares: (|h| - slack)^2 <= sine^2 d^2.
      const float h =
          std::abs(glm::dot(p.position - filter_.point, filter_.normal)) - filter_.planeSlack;
      if (h > 0.0f && h * h > sine2_ * d2) return true;
    }
    if (count_ < k_) {
      int i = count_++;
      while (i > 0) {  // sift up
        const int parent = (i - 1) >> 1;
        if (out_[parent].dist2 >= d2) break;
        out_[i] = out_[parent];
        i = parent;
      }
      out_[i] = PhotonNeighbor{index, d2};
      if (count_ == k_) worst2_ = out_[0].dist2;
    } else {
      int i = 0;  // replace the root, sift down
      for (;;) {
        const int l = 2 * i + 1;
        if (l >= k_) break;
        const int r = l + 1;
        const int c = (r < k_ && out_[r].dist2 > out_[l].dist2) ? r : l;
        if (out_[c].dist2 <= d2) break;
        out_[i] = out_[c];
        i = c;
      }
      out_[i] = PhotonNeighbor{index, d2};
      worst2_ = out_[0].dist2;
    }
    return true;
  }

 private:
  PhotonNeighbor* out_;
  int k_;
  int count_ = 0;
  float worst2_;
  const Photon* photons_;
  const PhotonFilter& filter_;
  float sine2_;
};

}  // namespace

struct PhotonMap::Impl {
  std::vector<Photon> photons;
  std::vector<Vec3> positions;
  PhotonCloud cloud;
  std::unique_ptr<Tree> tree;
};

PhotonMap::PhotonMap() : impl_(std::make_unique<Impl>()) {
  impl_->cloud.positions = &impl_->positions;
}
PhotonMap::PhotonMap(std::vector<Photon> photons) : PhotonMap() {
  build(std::move(photons));
}
PhotonMap::~PhotonMap() = default;
PhotonMap::PhotonMap(PhotonMap&&) noexcept = default;
PhotonMap& PhotonMap::operator=(PhotonMap&&) noexcept = default;

void PhotonMap::build(std::vector<Photon> photons, bool leafOrder) {
  Impl& m = *impl_;
  m.tree.reset();
  m.photons = std::move(photons);
  m.positions.resize(m.photons.size());
  for (size_t i = 0; i < m.photons.size(); ++i) m.positions[i] = m.photons[i].position;
  if (m.photons.empty()) return;
  m.tree = std::make_unique<Tree>(3, m.cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  if (!leafOrder) return;
  // Put the photons in the tree's leaf order, so that a leaf's photons are
  // contiguous in memory; the tree then indexes them through the identity.
  // (A deterministic permutation: the map stays independent of threads.)
  // In place, cycle by cycle: no second array (fresh pages cost more than
  // the copying here).
  auto& order = m.tree->vAcc;
  const uint32_t n = static_cast<uint32_t>(order.size());
  for (uint32_t i = 0; i < n; ++i) {
    if (order[i] == i) continue;
    const Photon first = m.photons[i];
    uint32_t j = i;
    for (;;) {
      const uint32_t from = order[j];
      order[j] = j;
      if (from == i) {
        m.photons[j] = first;
        break;
      }
      m.photons[j] = m.photons[from];
      j = from;
    }
  }
  for (uint32_t i = 0; i < n; ++i) m.positions[i] = m.photons[i].position;
}

size_t PhotonMap::size() const {
  return impl_->photons.size();
}
const std::vector<Photon>& PhotonMap::photons() const {
  return impl_->photons;
}

size_t PhotonMap::bytes() const {
  size_t b =
      impl_->photons.capacity() * sizeof(Photon) + impl_->positions.capacity() * sizeof(Vec3);
  if (impl_->tree)
    b += impl_->tree->usedMemory(*impl_->tree) + impl_->tree->vAcc.capacity() * sizeof(uint32_t);
  return b;
}

int PhotonMap::nearest(const Vec3& p, int k, float maxRadius, const PhotonFilter& filter,
                       PhotonNeighbor* out) const {
  if (!impl_->tree || k <= 0 || !(maxRadius > 0.0f)) return 0;
  FilteredKnnResult result(out, k, maxRadius * maxRadius, impl_->photons.data(), filter);
  const float q[3] = {p.x, p.y, p.z};
  impl_->tree->findNeighbors(result, q, nanoflann::SearchParams(32, 0.0f, false));
  return static_cast<int>(result.size());
}

void PhotonMap::withinRadius(const Vec3& p, float radius, std::vector<PhotonNeighbor>& out) const {
  out.clear();
  if (!impl_->tree || !(radius > 0.0f)) return;
  std::vector<std::pair<uint32_t, float>> found;
  const float q[3] = {p.x, p.y, p.z};
  impl_->tree->radiusSearch(q, radius * radius, found, nanoflann::SearchParams(32, 0.0f, false));
  out.reserve(found.size());
  for (const auto& [i, d2] : found) out.push_back(PhotonNeighbor{i, d2});
}

Color PhotonMap::irradiance(const Vec3& p, const Vec3& n, const EstimateParams& params) const {
  if (!impl_->tree || params.k <= 0) return Color(0.0f);
  thread_local std::vector<PhotonNeighbor> scratch;
  if (scratch.size() < static_cast<size_t>(params.k)) scratch.resize(static_cast<size_t>(params.k));
  const PhotonFilter filter = params.filterAt(p, n);
  const int count = nearest(p, params.k, params.maxRadius, filter, scratch.data());
  if (count == 0) return Color(0.0f);
  // Radius of the estimate: the k-th photon's distance, or the whole search
  // disc when fewer than k were found inside it.
  float r2 = params.maxRadius * params.maxRadius;
  if (count == params.k) r2 = scratch[0].dist2;  // heap root: the farthest
  if (!(r2 > 0.0f)) return Color(0.0f);
  const float r = std::sqrt(r2);
  const float invKr = 1.0f / (params.coneK * r);
  Color sum(0.0f);
  for (int i = 0; i < count; ++i) {
    const PhotonNeighbor& nb = scratch[static_cast<size_t>(i)];
    const float w = 1.0f - std::sqrt(nb.dist2) * invKr;
    sum += w * impl_->photons[nb.index].power;
  }
  const float norm = (1.0f - 2.0f / (3.0f * params.coneK)) * kPi * r2;
  return sum / norm;
}

}  // namespace gspm
