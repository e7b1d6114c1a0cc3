#pragma once
// The camera's mouse and fly rules, one set for every window with a 3D camera (`rtr view` and the effect
// window of `rtr play`), on a CameraController (camera_controller.h) from one frame of window input.
//
// Mouse (the caller skips it while ImGui holds the mouse): left drag orbits, Shift+left, right or middle
// drag pans, the wheel zooms. A button that went down THIS frame has no drag yet: its delta is the motion
// onto the button, so it neither orbits nor pans until the next frame. In fly mode a right drag looks
// around (turns about the eye) and a left drag does nothing. Fly keys (fly mode only): W/S forward/back,
// A/D left/right, Q/E down/up, at the controller's fly speed per second (Shift: 4x).
// The scene's sphere (for framing, speeds, near/far) is its bounds' sphere with the radius clamped to at
// least kMinRadius, so a point-sized or empty scene still moves and zooms by finite steps.
#include "app/camera_controller.h"
#include "platform/window.h"
#include "scene/scene.h"

namespace rtr::app {

constexpr float kMinSphereRadius = 1e-3f;

// render::sceneBounds' sphere: centre of the box, half its diagonal (at least kMinSphereRadius).
SceneSphere sceneSphere(const scene::Scene& scene);

// The mouse rules above for one frame (`viewportHeight`: framebuffer pixels, for pan).
void driveCameraMouse(CameraController& camera, const platform::InputState& input, float viewportHeight);

// The fly keys above, `seconds` of motion; nothing outside fly mode.
void driveCameraFly(CameraController& camera, const platform::InputState& input, double seconds);

} // namespace rtr::app
