#include "engine/camera.hpp"

#include <cmath>

#include "engine/error.hpp"

namespace gspm {

Camera::Camera(const Scene& scene) : Camera(scene, scene.camera->width, scene.camera->height) {}

Camera::Camera(const Scene& scene, int width, int height) : width_(width), height_(height) {
  GSPM_CHECK(scene.camera.has_value());
  const CameraDesc& desc = *scene.camera;
  position_ = scene.frame.toLocal(desc.position);
  // The direction in double, from world coordinates: the frame only moves and
  // scales by powers of two, so it leaves directions alone.
  forward_ = Vec3(glm::normalize(desc.lookAt - desc.position));
  // Right-handed: looking down +z with up +y puts +x on the left (the Cornell
  // box's red wall at x = 552.8 appears on the left, as in the photographs).
  right_ = glm::normalize(glm::cross(forward_, desc.up));
  up_ = glm::cross(right_, forward_);
  tanHalfFov_ = std::tan(0.5f * desc.fovYDegrees * kPi / 180.0f);
  aspect_ = static_cast<float>(width) / static_cast<float>(height);
}

Ray Camera::generateRay(float x, float y) const {
  const float sx = (2.0f * x / static_cast<float>(width_) - 1.0f) * tanHalfFov_ * aspect_;
  const float sy = (1.0f - 2.0f * y / static_cast<float>(height_)) * tanHalfFov_;
  Ray r;
  r.origin = position_;
  r.dir = glm::normalize(forward_ + sx * right_ + sy * up_);
  return r;
}

}  // namespace gspm
