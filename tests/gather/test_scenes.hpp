// The Cornell box of the gather tests and benchmarks: scenes/cornell-box.json
// itself, loaded (its ceiling is four quads around the light, whose normal
// points down), and the same box without its blocks, where every interior
// point sees the whole light (analytic irradiance). A shared fixture keeps
// one loaded box and its BVH for a whole suite.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <string>

#include "engine/embree_scene.hpp"
#include "engine/math.hpp"
#include "engine/scene.hpp"
#include "engine/scene_loader.hpp"
#include "photon/render_settings_table.hpp"

namespace gspm::test {

inline Scene cornellBox() {
  return loadScene(GSPM_SOURCE_DIR "/scenes/cornell-box.json", renderSettingDescriptions());
}

// The box without the shapes named short-block-* and tall-block-*.
inline Scene emptyCornellBox() {
  const Scene full = cornellBox();
  Scene s;
  s.sourcePath = full.sourcePath + " without its blocks";
  s.materials = full.materials;
  s.shapeNames = full.shapeNames;
  s.camera = full.camera;
  s.settings = full.settings;
  for (uint32_t t = 0; t < full.triangleCount(); ++t) {
    const std::string& shape = full.shapeNames[full.triangleShape[t]];
    if (shape.starts_with("short-block") || shape.starts_with("tall-block")) continue;
    s.addTriangle(full.frame.toWorld(full.vertex(t, 0)), full.frame.toWorld(full.vertex(t, 1)),
                  full.frame.toWorld(full.vertex(t, 2)), full.triangleMaterial[t],
                  full.triangleShape[t]);
  }
  s.finalize();
  return s;
}

// The box's light, the quad of the shape named "light" (corners in the
// scene's coordinates, as gather points are), and its radiance.
struct CornellLight {
  std::array<Vec3, 4> corner;
  Color radiance;
};
inline CornellLight cornellLight(const Scene& s) {
  for (uint32_t t = 0; t + 1 < s.triangleCount(); ++t)
    if (s.shapeNames[s.triangleShape[t]] == "light")  // triangles (a, b, c), (a, c, d)
      return {{s.vertex(t, 0), s.vertex(t, 1), s.vertex(t, 2), s.vertex(t + 1, 2)},
              s.materialOf(t).radiance};
  ADD_FAILURE() << s.sourcePath << " has no shape named light";
  return {};
}

// A suite's one Cornell box and its BVH (one thread), built before the
// suite's first test; Base: ::testing::Test or ::testing::TestWithParam<T>.
template <typename Base = ::testing::Test>
class CornellBoxSuite : public Base {
 protected:
  struct Loaded {
    Scene scene = cornellBox();
    EmbreeScene embree{scene, 1};
  };
  static void SetUpTestSuite() {
    enableFlushToZero();
    loaded_ = std::make_unique<Loaded>();
  }
  static void TearDownTestSuite() { loaded_.reset(); }
  static const Scene& scene() { return loaded_->scene; }
  static const EmbreeScene& embree() { return loaded_->embree; }

 private:
  inline static std::unique_ptr<Loaded> loaded_;
};

}  // namespace gspm::test
