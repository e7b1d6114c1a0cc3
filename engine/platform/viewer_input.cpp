#include "platform/viewer_input.h"

#include <GLFW/glfw3.h>

namespace rtr::platform {
namespace {

void driveMouse(CameraController& cam, const InputState& in, float viewportHeight) {
  const glm::vec2 d(in.mouseDelta);
  const bool shift = in.keyDown(GLFW_KEY_LEFT_SHIFT) || in.keyDown(GLFW_KEY_RIGHT_SHIFT);
  const bool moving = d.x != 0.0f || d.y != 0.0f;
  // A button that went down this frame has no drag yet (its delta is the move onto the button).
  const bool left = in.buttons[0] && !in.pressed[0], right = in.buttons[1] && !in.pressed[1];
  const bool middle = in.buttons[2] && !in.pressed[2];
  if (moving) {
    if (cam.flyMode() && right)
      cam.look(d);
    else if ((left && shift) || right || middle)
      cam.pan(d, viewportHeight);
    else if (left && !cam.flyMode())
      cam.orbit(d);
  }
  if (in.scroll != 0.0) cam.zoom(in.scroll);
}

void driveFly(CameraController& cam, const InputState& in, double seconds) {
  glm::vec3 move(0.0f); // camera space: right, up, back
  if (in.keyDown(GLFW_KEY_W)) move.z -= 1.0f;
  if (in.keyDown(GLFW_KEY_S)) move.z += 1.0f;
  if (in.keyDown(GLFW_KEY_D)) move.x += 1.0f;
  if (in.keyDown(GLFW_KEY_A)) move.x -= 1.0f;
  if (in.keyDown(GLFW_KEY_E)) move.y += 1.0f;
  if (in.keyDown(GLFW_KEY_Q)) move.y -= 1.0f;
  if (move == glm::vec3(0.0f)) return;
  const bool shift = in.keyDown(GLFW_KEY_LEFT_SHIFT) || in.keyDown(GLFW_KEY_RIGHT_SHIFT);
  cam.fly(move * float(cam.flySpeed() * seconds * (shift ? 4.0 : 1.0)));
}

} // namespace

ViewerRequests applyViewerInput(ViewerSession& session, const InputState& input, double seconds,
                                glm::vec2 viewport) {
  ViewerRequests r;
  CameraController& cam = session.camera();
  if (!input.uiWantsMouse) driveMouse(cam, input, viewport.y);
  if (input.uiWantsKeyboard) return r;
  for (int key : input.keysPressed) switch (key) {
    case GLFW_KEY_F:
      cam.setFlyMode(!cam.flyMode());
      break;
    case GLFW_KEY_Z:
    case GLFW_KEY_HOME:
      session.frameScene();
      break;
    case GLFW_KEY_C:
      session.cycleCamera();
      break;
    case GLFW_KEY_B:
      session.cycleBackendView();
      break;
    case GLFW_KEY_SPACE:
      session.clock().togglePlaying();
      break;
    case GLFW_KEY_PERIOD:
      session.clock().step(+1);
      break;
    case GLFW_KEY_COMMA:
      session.clock().step(-1);
      break;
    case GLFW_KEY_H:
      r.toggleUi = true;
      break;
    case GLFW_KEY_F12:
      r.screenshot = true;
      break;
    case GLFW_KEY_ESCAPE:
      r.quit = true;
      break;
    default:
      break;
    }
  if (cam.flyMode()) driveFly(cam, input, seconds);
  return r;
}

} // namespace rtr::platform
