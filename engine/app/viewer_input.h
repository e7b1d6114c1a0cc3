#pragma once
// The viewer's bindings: one frame of window input (platform/window.h) onto the camera controller and the
// session. Mouse (unless ImGui holds it) and fly keys: camera_input.h's rules, F toggles fly mode. Keys
// (unless ImGui holds the keyboard): Z or Home frame the scene, C next camera, B backend view (Vulkan,
// CPU reference, difference), Space play/pause, '.' and ',' step ±1/30 s, H hides the overlay (the
// caller's, so it comes back as a request). F12 and Escape are the frame loop's (frame_loop.h).
#include "app/viewer_session.h"
#include "platform/window.h"

#include <glm/vec2.hpp>

namespace rtr::app {

struct ViewerRequests {
  bool toggleUi = false;
};

ViewerRequests applyViewerInput(ViewerSession& session, const platform::InputState& input, double seconds,
                                glm::vec2 viewport);

} // namespace rtr::app
