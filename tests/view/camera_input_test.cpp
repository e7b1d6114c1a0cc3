// The camera's mouse and fly rules (app/camera_input.h), shared by rtr view and the effect window of
// rtr play, driven headless with hand-made frames of input: each rule is checked by what it must or must
// not do to the controller (a press frame's delta is no drag, fly mode turns about the eye, the scene
// sphere's radius is clamped).
#include "app/camera_input.h"
#include "core/projection.h"
#include "scene/meshes.h"

#include <GLFW/glfw3.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

namespace rtr::app {
namespace {

constexpr float kEps = 1e-4f;

CameraController started() { // at (0, 1, 6) looking at the origin, unit sphere there
  scene::Camera cam;
  cam.cameraToWorld = glm::inverse(lookAt(glm::vec3(0, 1, 6), glm::vec3(0), glm::vec3(0, 1, 0)));
  CameraController c;
  c.reset(cam, SceneSphere{glm::vec3(0), 1.0f});
  return c;
}

// One frame: `button` (0 left, 1 right, 2 middle) held, `pressedNow` if it went down this frame.
platform::InputState drag(int button, bool pressedNow, glm::vec2 delta) {
  platform::InputState in;
  in.buttons[button] = true;
  in.pressed[button] = pressedNow;
  in.mouseDelta = glm::dvec2(delta);
  return in;
}

float dist(glm::vec3 a, glm::vec3 b) {
  return glm::length(a - b);
}

TEST(CameraInput, APressFramesDeltaIsNoDrag) {
  for (int button : {0, 1, 2}) {
    CameraController c = started();
    const glm::vec3 eye0 = c.eye(), target0 = c.target();
    driveCameraMouse(c, drag(button, true, glm::vec2(40, 25)), 720.0f);
    EXPECT_FALSE(c.moved()) << "button " << button << ": the move onto the button is not a drag";
    EXPECT_LT(dist(c.eye(), eye0), kEps);
    // The next frame with the button still held is a drag.
    driveCameraMouse(c, drag(button, false, glm::vec2(40, 25)), 720.0f);
    EXPECT_TRUE(c.moved()) << "button " << button;
    EXPECT_GT(dist(c.eye(), eye0), 0.05f) << "button " << button;
    if (button == 0)
      EXPECT_LT(dist(c.target(), target0), kEps) << "left drag orbits: the target stays";
    else
      EXPECT_GT(dist(c.target(), target0), 0.01f) << "right/middle drag pans: the target moves";
  }
}

TEST(CameraInput, ShiftLeftDragPans) {
  CameraController c = started();
  platform::InputState in = drag(0, false, glm::vec2(30, 0));
  in.keysHeld = {GLFW_KEY_LEFT_SHIFT};
  const glm::vec3 eye0 = c.eye(), target0 = c.target();
  driveCameraMouse(c, in, 720.0f);
  // A pan moves eye and target by the same vector.
  const glm::vec3 moved = c.target() - target0;
  EXPECT_GT(glm::length(moved), 0.01f);
  EXPECT_LT(dist(c.eye() - eye0, moved), kEps);
}

TEST(CameraInput, FlyModeRightDragLooksAboutTheEyeAndLeftDragDoesNothing) {
  CameraController c = started();
  c.setFlyMode(true);
  const glm::vec3 eye0 = c.eye(), target0 = c.target();
  driveCameraMouse(c, drag(0, false, glm::vec2(50, 20)), 720.0f);
  EXPECT_FALSE(c.moved()) << "a left drag in fly mode must not orbit";
  driveCameraMouse(c, drag(1, false, glm::vec2(50, 20)), 720.0f);
  EXPECT_TRUE(c.moved());
  EXPECT_LT(dist(c.eye(), eye0), 1e-3f) << "mouse look turns about the eye";
  EXPECT_GT(dist(c.target(), target0), 0.1f);
  // Outside fly mode the same right drag pans (eye and target move together).
  CameraController p = started();
  driveCameraMouse(p, drag(1, false, glm::vec2(50, 20)), 720.0f);
  EXPECT_LT(dist(p.eye() - eye0, p.target() - target0), kEps);
}

TEST(CameraInput, WheelZoomsTowardTheTarget) {
  CameraController c = started();
  platform::InputState in;
  in.scroll = 2.0;
  const float d0 = c.distance();
  driveCameraMouse(c, in, 720.0f);
  EXPECT_NEAR(c.distance(), d0 * CameraController::kZoomStep * CameraController::kZoomStep, 1e-4f * d0);
}

TEST(CameraInput, FlyKeysMoveOnlyInFlyModeAtTheFlySpeed) {
  platform::InputState in;
  in.keysHeld = {GLFW_KEY_W};
  CameraController c = started();
  driveCameraFly(c, in, 0.5);
  EXPECT_FALSE(c.moved()) << "W outside fly mode";
  c.setFlyMode(true);
  const glm::vec3 eye0 = c.eye(), f = c.forward();
  driveCameraFly(c, in, 0.5);
  EXPECT_LT(dist(c.eye(), eye0 + f * (0.5f * c.flySpeed())), 1e-3f);
  in.keysHeld.push_back(GLFW_KEY_RIGHT_SHIFT); // 4x
  const glm::vec3 eye1 = c.eye();
  driveCameraFly(c, in, 0.5);
  EXPECT_NEAR(dist(c.eye(), eye1), 2.0f * c.flySpeed(), 1e-3f);
}

TEST(CameraInput, SceneSphereRadiusIsClampedForAPointSizedScene) {
  scene::Scene s;
  s.meshes.push_back(scene::makeCube(2.0f));
  s.objects.push_back({"cube", 0, -1, {glm::translate(glm::mat4(1.0f), glm::vec3(3, 0, -1))}});
  const SceneSphere cube = sceneSphere(s);
  EXPECT_LT(dist(cube.center, glm::vec3(3, 0, -1)), kEps);
  EXPECT_NEAR(cube.radius, std::sqrt(3.0f), kEps); // half the diagonal of a 2-unit cube: not clamped
  s.objects[0].transforms = {glm::scale(glm::mat4(1.0f), glm::vec3(0.0f))}; // every corner at the origin
  const SceneSphere point = sceneSphere(s);
  EXPECT_EQ(point.radius, kMinSphereRadius);
  // The clamp keeps the controller's steps finite and moving on such a scene.
  CameraController c = started();
  c.frame(c.camera(), point);
  c.setFlyMode(true);
  platform::InputState in;
  in.keysHeld = {GLFW_KEY_W};
  const glm::vec3 eye0 = c.eye();
  driveCameraFly(c, in, 1.0);
  EXPECT_GT(dist(c.eye(), eye0), 0.5f * kMinSphereRadius);
  EXPECT_TRUE(std::isfinite(c.camera().znear) && c.camera().znear > 0.0f);
}

} // namespace
} // namespace rtr::app
