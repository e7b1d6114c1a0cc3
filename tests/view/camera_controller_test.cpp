// The viewer's camera controller, headless: each motion is checked against the geometric property it
// promises (orbit keeps the distance, pan moves eye and target equally, zoom never passes the target,
// fly moves along the view direction, framing contains the scene's bounds).
#include "core/projection.h"
#include "app/camera_controller.h"
#include "render/camera_setup.h"
#include "scene/meshes.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

namespace rtr::app {
namespace {

constexpr float kEps = 1e-4f;

// A camera at (0, 1, 6) looking at the origin, and a unit sphere there.
scene::Camera startCamera() {
  scene::Camera c;
  c.cameraToWorld = glm::inverse(lookAt(glm::vec3(0, 1, 6), glm::vec3(0), glm::vec3(0, 1, 0)));
  return c;
}
const SceneSphere kSphere{glm::vec3(0), 1.0f};

CameraController started() {
  CameraController c;
  c.reset(startCamera(), kSphere);
  return c;
}

float dist(glm::vec3 a, glm::vec3 b) {
  return glm::length(a - b);
}

TEST(CameraController, UntouchedCameraIsTheOneGivenBitForBit) {
  const scene::Camera in = startCamera();
  CameraController c = started();
  EXPECT_FALSE(c.moved());
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(c.camera().cameraToWorld[i][j], in.cameraToWorld[i][j]);
  EXPECT_EQ(c.camera().znear, in.znear);
  EXPECT_EQ(c.camera().zfar, in.zfar);
  // The target is the point on the view axis nearest the sphere's centre: the origin here.
  EXPECT_LT(dist(c.target(), glm::vec3(0)), kEps);
  EXPECT_NEAR(c.distance(), std::sqrt(37.0f), kEps);
  EXPECT_LT(dist(c.eye(), glm::vec3(0, 1, 6)), kEps);
}

TEST(CameraController, OrbitKeepsTheDistanceToTheTarget) {
  CameraController c = started();
  const float d0 = c.distance();
  const glm::vec3 eye0 = c.eye();
  for (glm::vec2 drag : {glm::vec2(40, 0), glm::vec2(0, 25), glm::vec2(-300, 80), glm::vec2(7, -90)}) {
    c.orbit(drag);
    const glm::vec3 eye(c.camera().cameraToWorld[3]); // the rendered camera, not just the state
    EXPECT_NEAR(dist(eye, c.target()), d0, 1e-4f * d0);
    EXPECT_LT(dist(c.target(), glm::vec3(0)), kEps) << "orbit must not move the target";
  }
  EXPECT_TRUE(c.moved());
  EXPECT_GT(dist(c.eye(), eye0), 0.5f) << "the eye should have travelled";
}

TEST(CameraController, OrbitRightCarriesTheEyeLeftAndDownRaisesIt) {
  CameraController c = started();
  c.orbit(glm::vec2(50, 0));
  EXPECT_LT(c.eye().x, -0.1f); // the start camera looks down -Z, so its right is +X
  CameraController d = started();
  d.orbit(glm::vec2(0, 50));
  EXPECT_GT(d.eye().y, 1.1f);
}

TEST(CameraController, PitchStopsShortOfThePole) {
  CameraController c = started();
  c.orbit(glm::vec2(0, 100000)); // far past straight down
  const glm::vec3 f = c.forward();
  EXPECT_GT(f.y, -1.0f);
  EXPECT_NEAR(std::asin(-f.y), CameraController::kMaxPitch, 1e-3f);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_TRUE(std::isfinite(c.camera().cameraToWorld[i][j]));
}

TEST(CameraController, PanMovesTargetAndEyeByTheSameVector) {
  CameraController c = started();
  const glm::vec3 eye0 = c.eye(), target0 = c.target();
  const float height = 500.0f;
  c.pan(glm::vec2(30, -20), height);
  const glm::vec3 de = glm::vec3(c.camera().cameraToWorld[3]) - eye0, dt = c.target() - target0;
  EXPECT_LT(dist(de, dt), kEps);
  // The point at the target's depth follows the cursor: 36 px of drag = 36/500 of the view's height there.
  const float extent = 2.0f * c.distance() * std::tan(0.5f * c.camera().yfov);
  EXPECT_NEAR(glm::length(dt), std::hypot(30.0f, 20.0f) / height * extent, 1e-4f);
  // Dragging right moves the camera left (-X), dragging up (negative y) moves it down.
  EXPECT_LT(dt.x, 0.0f);
  EXPECT_LT(dt.y, 0.0f);
  EXPECT_NEAR(glm::dot(dt, c.forward()), 0.0f, kEps) << "pan stays in the view plane";
}

TEST(CameraController, ZoomDolliesTowardTheTargetAndNeverPassesIt) {
  CameraController c = started();
  const float d0 = c.distance();
  c.zoom(1);
  EXPECT_NEAR(c.distance(), d0 * CameraController::kZoomStep, 1e-5f);
  EXPECT_LT(dist(c.target(), glm::vec3(0)), kEps);
  c.zoom(-1);
  EXPECT_NEAR(c.distance(), d0, 1e-4f);
  for (int i = 0; i < 200; ++i) c.zoom(5);
  EXPECT_GE(c.distance(), c.minDistance());
  EXPECT_GT(c.minDistance(), 0.0f);
  const glm::vec3 eye(c.camera().cameraToWorld[3]);
  EXPECT_GT(glm::dot(c.target() - eye, c.forward()), 0.0f) << "the eye must stay in front of the target";
  // Near/far still hold the target after the dolly.
  EXPECT_LT(c.camera().znear, c.distance());
  EXPECT_GT(c.camera().zfar, c.distance());
}

TEST(CameraController, OrthographicZoomScalesTheVolume) {
  scene::Camera cam = startCamera();
  cam.projection = scene::ProjectionType::Orthographic;
  cam.left = -2, cam.right = 2, cam.bottom = -1, cam.top = 1;
  CameraController c;
  c.reset(cam, kSphere);
  const glm::vec3 eye0 = c.eye();
  c.zoom(2);
  const float f = CameraController::kZoomStep * CameraController::kZoomStep;
  EXPECT_NEAR(c.camera().top - c.camera().bottom, 2.0f * f, 1e-5f);
  EXPECT_NEAR(c.camera().right - c.camera().left, 4.0f * f, 1e-5f);
  EXPECT_LT(dist(c.eye(), eye0), kEps) << "an orthographic zoom does not move the eye";
}

TEST(CameraController, FlyMovesAlongTheViewDirection) {
  CameraController c = started();
  c.setFlyMode(true);
  const glm::vec3 eye0 = c.eye(), f = c.forward();
  c.fly(glm::vec3(0, 0, -2)); // camera -Z: forward
  const glm::vec3 eye1(c.camera().cameraToWorld[3]);
  EXPECT_LT(dist(eye1, eye0 + 2.0f * f), kEps);
  EXPECT_LT(dist(c.forward(), f), kEps) << "moving does not turn";
  c.fly(glm::vec3(1, 0, 0)); // right: perpendicular to the view and to world up
  const glm::vec3 step = c.eye() - eye1;
  EXPECT_NEAR(glm::length(step), 1.0f, kEps);
  EXPECT_NEAR(glm::dot(step, f), 0.0f, kEps);
  EXPECT_NEAR(step.y, 0.0f, kEps);
  EXPECT_TRUE(c.flyMode());
}

TEST(CameraController, LookTurnsAboutTheEye) {
  CameraController c = started();
  const glm::vec3 eye0 = c.eye(), f0 = c.forward();
  c.look(glm::vec2(60, -30));
  EXPECT_LT(dist(glm::vec3(c.camera().cameraToWorld[3]), eye0), kEps);
  EXPECT_LT(glm::dot(c.forward(), f0), 0.95f) << "the view should have turned";
}

// Every corner of the scene's bounds lies inside the framed view's clip volume.
TEST(CameraController, FramingContainsTheBounds) {
  scene::Scene s;
  s.meshes.push_back(scene::makeCube(2.0f));
  s.meshes.push_back(scene::makeUvSphere(0.5f));
  s.objects.push_back({"cube", 0, -1, {glm::translate(glm::mat4(1.0f), glm::vec3(3, 0, -1))}});
  s.objects.push_back({"ball", 1, -1, {glm::translate(glm::mat4(1.0f), glm::vec3(-2, 4, 2))}});
  glm::vec3 lo, hi;
  render::sceneBounds(s, lo, hi);
  const SceneSphere sphere{0.5f * (lo + hi), 0.5f * glm::length(hi - lo)};
  for (float aspect : {16.0f / 9.0f, 0.5f}) {
    CameraController c = started();
    c.orbit(glm::vec2(123, 45)); // start elsewhere
    c.frame(render::framingCamera(s, aspect), sphere);
    EXPECT_LT(dist(c.target(), sphere.center), 1e-3f);
    const scene::Camera& cam = c.camera();
    const glm::mat4 clip =
        perspectiveVk(cam.yfov, aspect, cam.znear, cam.zfar) * glm::inverse(cam.cameraToWorld);
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 p((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z);
      const glm::vec4 q = clip * glm::vec4(p, 1.0f);
      ASSERT_GT(q.w, 0.0f);
      EXPECT_LE(std::abs(q.x / q.w), 1.0f) << "corner " << k << " aspect " << aspect;
      EXPECT_LE(std::abs(q.y / q.w), 1.0f) << "corner " << k << " aspect " << aspect;
      EXPECT_GE(q.z / q.w, 0.0f) << "corner " << k;
      EXPECT_LE(q.z / q.w, 1.0f) << "corner " << k;
    }
  }
}

} // namespace
} // namespace rtr::app
