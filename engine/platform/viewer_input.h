#pragma once
// The viewer's bindings: one frame of window input (platform/window.h) onto the camera controller and the
// session. Mouse (unless ImGui holds it): left drag orbits (Shift+left pans), right or middle drag pans,
// the wheel zooms; in fly mode (F) W/A/S/D/Q/E move (Shift: 4x) and a right drag looks around. Keys
// (unless ImGui holds the keyboard): Z or Home frame the scene, C next camera, B backend view (Vulkan,
// CPU reference, difference), Space play/pause, '.' and ',' step ±1/30 s, H hides the overlay, F12
// screenshot, Escape quit. The last two are the caller's, so they come back as requests.
#include "platform/viewer_session.h"
#include "platform/window.h"

#include <glm/vec2.hpp>

namespace rtr::platform {

struct ViewerRequests {
  bool screenshot = false;
  bool quit = false;
  bool toggleUi = false;
};

ViewerRequests applyViewerInput(ViewerSession& session, const InputState& input, double seconds,
                                glm::vec2 viewport);

} // namespace rtr::platform
