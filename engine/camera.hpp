// Pinhole camera: continuous pixel coordinates to primary rays.
#pragma once

#include "engine/math.hpp"
#include "engine/scene.hpp"

namespace gspm {

class Camera {
 public:
  // The scene's camera (which must exist) in the scene's frame, at the
  // camera's own resolution or at width x height.
  explicit Camera(const Scene& scene);
  Camera(const Scene& scene, int width, int height);

  // (x, y) in pixels, origin at the top-left corner, y down.
  Ray generateRay(float x, float y) const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  Vec3 position_, forward_, right_, up_;
  float tanHalfFov_ = 1.0f;
  float aspect_ = 1.0f;
  int width_, height_;
};

}  // namespace gspm
