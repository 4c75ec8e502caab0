// The final gather by gradient-space projection (DESIGN.md 2, 3.1, 7): every
// triangle is transformed into the gather frame, culled if it lies entirely
// below o's horizon, clipped in 3D to the frustum of the sample window,
// projected to the gradient plane and rasterised line by line into a
// per-sample z-buffer of w = 1/h (affine in u, v) and triangle id.
// Templated on the scalar type so a double run can check the float one.
#pragma once

#include <memory>
#include <type_traits>
#include <vector>

#include "engine/scene.hpp"
#include "gather/gather.hpp"

namespace gspm {

template <typename Real>
class GradientSpaceGather final : public Gather {
 public:
  // Keeps its own copy of the scene's triangles; needs a line-ordered set.
  GradientSpaceGather(const Scene& scene, std::shared_ptr<const SampleSet> samples);

  std::string_view name() const override;
  void gather(const GatherFrame& frame, GatherContext& ctx) const override;

 private:
  using V3 = glm::vec<3, Real>;
  struct Triangle {
    V3 v0, v1, v2;
    V3 normal;  // cross(v1 - v0, v2 - v0), not normalised (w = 1/h does not depend on its length)
    uint32_t id;
  };
  // One line family as flat tables, plus an O(1) position -> line lookup
  // through a bin table over s = p / (warp + |p|).
  struct Family {
    // Per line, padded to whole blocks: position, along-coordinate of its
    // first sample, 1/step (0: uneven), count - 1, first sample index.
    std::vector<Real> position, first, invStep, last;
    std::vector<std::conditional_t<sizeof(Real) == 4, int32_t, int64_t>> start;
    std::vector<int32_t> binFirst;  // first line with s >= the bin's start
    Real warp = 1, halfBins = 1;
    int lines = 0;
    bool alongWithinPosition = false;  // every sample has |along| <= |position| (the dome)
    int lineAtOrAbove(Real p) const;  // first line with position >= p
  };

  void rasterize(const Family& fam, const Real* a, const Real* b, int nv, Real aCoef, Real bCoef,
                 Real cCoef, uint32_t id, Real* depth, uint32_t* ids) const;

  std::vector<Triangle> triangles_;
  Family families_[2];
  std::vector<Real> along_;     // per sample: its coordinate along its line (v or u)
  Real wide_ = 0;               // W' = W (1 + 1e-5)
};

extern template class GradientSpaceGather<float>;
extern template class GradientSpaceGather<double>;

}  // namespace gspm
