#pragma once
// The viewer's interactive camera: orbit around a target, pan, zoom (dolly toward the target), fly, and
// frame-the-scene. Pure math on a scene::Camera (no window, no input device): viewer_input.h maps mouse
// and keys onto these operations, so every motion here is unit-tested headless.
//
// State: a target point, the distance from the eye to it, and a heading (yaw about world +Y, pitch about
// the camera's right axis). Until the first move the controller hands back the camera it was reset to bit
// for bit (so an untouched view equals `rtr render` of the same camera); the first move rebuilds the
// camera from that state with world +Y up, so a rolled file camera loses its roll then.
// Limits: pitch is kept inside ±89° (no flipping over the poles); an orthographic camera zooms by scaling
// its view volume (its eye does not move); near/far follow the scene's bounding sphere once moved.
#include "scene/scene.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace rtr::app {

struct SceneSphere { // what the controller knows of the scene: its bounding sphere (for framing, speeds)
  glm::vec3 center{0.0f};
  float radius = 1.0f;
};

class CameraController {
public:
  static constexpr float kMaxPitch = 1.5533430f;  // 89° in radians
  static constexpr float kZoomStep = 0.85f;       // distance factor per wheel step toward the target
  static constexpr float kOrbitPerPixel = 0.008f; // radians per pixel of drag (orbit and mouse look)

  // Takes `camera` as it is; the target is the point on its view axis nearest the sphere's centre (at
  // least a tenth of the radius in front of the eye).
  void reset(const scene::Camera& camera, const SceneSphere& sphere);

  // Left drag: yaw += dx, pitch -= dy (dragging right carries the eye to the left round the target, as
  // turning the scene right; dragging down raises the eye). The distance to the target is unchanged.
  void orbit(glm::vec2 pixels);
  // Right/middle drag: target and eye move together in the view plane so the point at the target's depth
  // follows the cursor (`viewportHeight` pixels span the view's vertical extent there).
  void pan(glm::vec2 pixels, float viewportHeight);
  // Wheel: positive steps dolly toward the target (distance *= kZoomStep^steps), never reaching it
  // (the distance stays >= minDistance()). Orthographic: the view volume scales instead.
  void zoom(double steps);
  // Fly mode: move the eye by `cameraSpace` world units along the camera's (right, up, back) axes; the
  // target moves with it.
  void fly(glm::vec3 cameraSpace);
  // Fly mode mouse look: turns the view about the eye (signs as orbit).
  void look(glm::vec2 pixels);
  // Frame-the-scene (Z/Home): render::framingCamera of the sphere's scene at `aspect`, target its centre.
  void frame(const scene::Camera& framing, const SceneSphere& sphere);

  bool flyMode() const { return fly_; }
  void setFlyMode(bool on) { fly_ = on; }
  bool moved() const { return moved_; } // false until an operation changed the view

  const scene::Camera& camera() const { return camera_; }
  glm::vec3 eye() const;
  glm::vec3 target() const { return target_; }
  float distance() const { return distance_; }
  glm::vec3 forward() const; // unit view direction (camera -Z in world space)
  float minDistance() const { return sphere_.radius * 1e-3f; }
  float flySpeed() const { return sphere_.radius; } // world units per second before modifiers

private:
  void rebuild(); // camera_ from the state, after a move

  scene::Camera camera_;
  SceneSphere sphere_;
  glm::vec3 target_{0.0f};
  float distance_ = 1.0f;
  float yaw_ = 0.0f, pitch_ = 0.0f;
  bool fly_ = false, moved_ = false;
};

} // namespace rtr::app
