#include "app/camera_input.h"

#include "render/camera_setup.h"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <glm/geometric.hpp>

namespace rtr::app {
namespace {

bool shiftHeld(const platform::InputState& in) {
  return in.keyDown(GLFW_KEY_LEFT_SHIFT) || in.keyDown(GLFW_KEY_RIGHT_SHIFT);
}

} // namespace

SceneSphere sceneSphere(const scene::Scene& scene) {
  glm::vec3 lo, hi;
  render::sceneBounds(scene, lo, hi);
  return {0.5f * (lo + hi), std::max(0.5f * glm::length(hi - lo), kMinSphereRadius)};
}

void driveCameraMouse(CameraController& cam, const platform::InputState& in, float viewportHeight) {
  const glm::vec2 d(in.mouseDelta);
  // A button that went down this frame has no drag yet (its delta is the move onto the button).
  const bool left = in.buttons[0] && !in.pressed[0], right = in.buttons[1] && !in.pressed[1];
  const bool middle = in.buttons[2] && !in.pressed[2];
  if (d.x != 0.0f || d.y != 0.0f) {
    if (cam.flyMode() && right)
      cam.look(d);
    else if ((left && shiftHeld(in)) || right || middle)
      cam.pan(d, viewportHeight);
    else if (left && !cam.flyMode())
      cam.orbit(d);
  }
  if (in.scroll != 0.0) cam.zoom(in.scroll);
}

void driveCameraFly(CameraController& cam, const platform::InputState& in, double seconds) {
  if (!cam.flyMode()) return;
  glm::vec3 move(0.0f); // camera space: right, up, back
  if (in.keyDown(GLFW_KEY_W)) move.z -= 1.0f;
  if (in.keyDown(GLFW_KEY_S)) move.z += 1.0f;
  if (in.keyDown(GLFW_KEY_D)) move.x += 1.0f;
  if (in.keyDown(GLFW_KEY_A)) move.x -= 1.0f;
  if (in.keyDown(GLFW_KEY_E)) move.y += 1.0f;
  if (in.keyDown(GLFW_KEY_Q)) move.y -= 1.0f;
  if (move == glm::vec3(0.0f)) return;
  cam.fly(move * float(cam.flySpeed() * seconds * (shiftHeld(in) ? 4.0 : 1.0)));
}

} // namespace rtr::app
