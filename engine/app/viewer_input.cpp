#include "app/viewer_input.h"

#include "app/camera_input.h"

#include <GLFW/glfw3.h>

namespace rtr::app {

ViewerRequests applyViewerInput(ViewerSession& session, const platform::InputState& input, double seconds,
                                glm::vec2 viewport) {
  ViewerRequests r;
  CameraController& cam = session.camera();
  if (!input.uiWantsMouse) driveCameraMouse(cam, input, viewport.y);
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
    default:
      break;
    }
  driveCameraFly(cam, input, seconds);
  return r;
}

} // namespace rtr::app
