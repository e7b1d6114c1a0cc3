#include "app/camera_controller.h"

#include "core/projection.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace rtr::app {
namespace {

// Heading -> unit view direction; yaw 0, pitch 0 looks down world -Z.
glm::vec3 direction(float yaw, float pitch) {
  return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), -std::cos(pitch) * std::cos(yaw)};
}

} // namespace

glm::vec3 CameraController::forward() const {
  return direction(yaw_, pitch_);
}

glm::vec3 CameraController::eye() const {
  return target_ - forward() * distance_;
}

void CameraController::reset(const scene::Camera& camera, const SceneSphere& sphere) {
  camera_ = camera;
  sphere_ = sphere;
  sphere_.radius = std::max(sphere.radius, 1e-3f);
  const glm::vec3 eye(camera.cameraToWorld[3]);
  glm::vec3 f = -glm::vec3(camera.cameraToWorld[2]);
  f = glm::length(f) > 0.0f ? glm::normalize(f) : glm::vec3(0, 0, -1);
  yaw_ = std::atan2(f.x, -f.z);
  pitch_ = std::clamp(std::asin(std::clamp(f.y, -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
  // The heading is clamped, so measure along the direction actually used from now on.
  const glm::vec3 used = forward();
  distance_ = std::max(glm::dot(sphere_.center - eye, used), 0.1f * sphere_.radius);
  target_ = eye + used * distance_;
  fly_ = false;
  moved_ = false;
}

void CameraController::orbit(glm::vec2 pixels) {
  yaw_ += pixels.x * kOrbitPerPixel; // the target stays; the eye moves on the sphere of radius distance_
  pitch_ = std::clamp(pitch_ - pixels.y * kOrbitPerPixel, -kMaxPitch, kMaxPitch);
  rebuild();
}

void CameraController::pan(glm::vec2 pixels, float viewportHeight) {
  if (viewportHeight <= 0.0f) return;
  float extent; // world units spanned vertically by the view at the target's depth
  if (camera_.projection == scene::ProjectionType::Orthographic)
    extent = camera_.top - camera_.bottom;
  else
    extent = 2.0f * distance_ * std::tan(0.5f * camera_.yfov);
  const float perPixel = extent / viewportHeight;
  const glm::vec3 f = forward();
  const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
  const glm::vec3 up = glm::cross(right, f);
  // Window y grows downward: dragging down moves the scene down, so the camera goes up.
  target_ += (-pixels.x * right + pixels.y * up) * perPixel;
  rebuild();
}

void CameraController::zoom(double steps) {
  if (steps == 0.0) return;
  const float factor = float(std::pow(double(kZoomStep), steps));
  if (camera_.projection == scene::ProjectionType::Orthographic) {
    const float cx = 0.5f * (camera_.left + camera_.right), cy = 0.5f * (camera_.bottom + camera_.top);
    const float hw = 0.5f * (camera_.right - camera_.left) * factor;
    const float hh = 0.5f * (camera_.top - camera_.bottom) * factor;
    if (hh < minDistance()) return; // as the perspective dolly: never collapse the view
    camera_.left = cx - hw, camera_.right = cx + hw, camera_.bottom = cy - hh, camera_.top = cy + hh;
  } else {
    distance_ = std::max(distance_ * factor, minDistance());
  }
  rebuild();
}

void CameraController::fly(glm::vec3 cameraSpace) {
  const glm::vec3 f = forward();
  const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
  const glm::vec3 up = glm::cross(right, f);
  target_ += cameraSpace.x * right + cameraSpace.y * up - cameraSpace.z * f; // camera +Z is backward
  rebuild();
}

void CameraController::look(glm::vec2 pixels) {
  const glm::vec3 e = eye();
  yaw_ += pixels.x * kOrbitPerPixel;
  pitch_ = std::clamp(pitch_ - pixels.y * kOrbitPerPixel, -kMaxPitch, kMaxPitch);
  target_ = e + forward() * distance_; // turn about the eye: the eye stays, the target swings
  rebuild();
}

void CameraController::frame(const scene::Camera& framing, const SceneSphere& sphere) {
  const bool fly = fly_;
  reset(framing, sphere);
  fly_ = fly;
  moved_ = true; // the view is no longer the one the viewer started with; camera_ is `framing` exactly
}

void CameraController::rebuild() {
  const glm::vec3 e = eye();
  camera_.cameraToWorld = glm::inverse(lookAt(e, target_, glm::vec3(0, 1, 0)));
  // Near/far from the bounding sphere, so a dolly or a fly-through never clips the scene away.
  const float d = glm::length(sphere_.center - e), reach = 1.5f * sphere_.radius;
  camera_.zfar = d + reach;
  // ...and never beyond half-way to the target, which stays visible however close the dolly gets.
  camera_.znear = std::min(std::max(d - reach, camera_.zfar * 1e-3f), 0.5f * distance_);
  moved_ = true;
}

} // namespace rtr::app
