#include "render/camera_setup.h"

#include "core/projection.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>
#include <limits>

namespace rtr::render {

void sceneBounds(const scene::Scene& scene, glm::vec3& lo, glm::vec3& hi) {
  lo = glm::vec3(std::numeric_limits<float>::max());
  hi = glm::vec3(-std::numeric_limits<float>::max());
  for (const auto& object : scene.objects) {
    if (object.mesh < 0 || object.mesh >= int(scene.meshes.size())) continue;
    const auto& mesh = scene.meshes[object.mesh];
    for (const auto& m : object.transforms)
      for (int corner = 0; corner < 8; ++corner) {
        glm::vec3 p((corner & 1) ? mesh.boundsMax.x : mesh.boundsMin.x,
                    (corner & 2) ? mesh.boundsMax.y : mesh.boundsMin.y,
                    (corner & 4) ? mesh.boundsMax.z : mesh.boundsMin.z);
        glm::vec3 w = glm::vec3(m * glm::vec4(p, 1.0f));
        lo = glm::min(lo, w);
        hi = glm::max(hi, w);
      }
  }
  if (lo.x > hi.x) lo = glm::vec3(-0.5f), hi = glm::vec3(0.5f);
}

scene::Camera framingCamera(const scene::Scene& scene, float aspect) {
  glm::vec3 lo, hi;
  sceneBounds(scene, lo, hi);
  const glm::vec3 center = 0.5f * (lo + hi);
  const float radius = std::max(0.5f * glm::length(hi - lo), 1e-3f);
  scene::Camera cam;
  cam.name = "framing";
  cam.yfov = glm::radians(45.0f);
  // The sphere must fit the narrower of the two fields of view.
  const float halfFov = 0.5f * std::min(cam.yfov, 2.0f * std::atan(std::tan(0.5f * cam.yfov) * aspect));
  const float distance = radius / std::sin(halfFov) * 1.05f;
  const glm::vec3 dir = glm::normalize(glm::vec3(0.35f, 0.45f, 1.0f));
  const glm::vec3 eye = center + dir * distance;
  cam.znear = std::max(distance - radius * 1.5f, distance * 0.01f);
  cam.zfar = distance + radius * 1.5f;
  cam.cameraToWorld = glm::inverse(lookAt(eye, center, glm::vec3(0, 1, 0)));
  return cam;
}

Result<CameraSetup> setupCamera(const scene::Scene& scene, std::optional<int> index, float aspect) {
  scene::Camera cam;
  if (index) {
    if (*index < 0 || *index >= int(scene.cameras.size()))
      return makeError("--camera " + std::to_string(*index) + ": the scene has " +
                       std::to_string(scene.cameras.size()) + " camera(s)" +
                       (scene.cameras.empty() ? "" : ", 0.." + std::to_string(scene.cameras.size() - 1)));
    cam = scene.cameras[*index];
  } else if (!scene.cameras.empty()) {
    cam = scene.cameras.front();
  } else {
    cam = framingCamera(scene, aspect);
  }
  CameraSetup s;
  s.view = glm::inverse(cam.cameraToWorld);
  s.orthographic = cam.projection == scene::ProjectionType::Orthographic;
  if (s.orthographic) {
    // As for perspective, the vertical extent is the camera's and the width follows the target's aspect,
    // around the volume's horizontal centre, so orthographic pictures are not stretched either.
    const float cx = 0.5f * (cam.left + cam.right), halfWidth = 0.5f * (cam.top - cam.bottom) * aspect;
    s.proj = orthographicVk(cx - halfWidth, cx + halfWidth, cam.bottom, cam.top, cam.znear, cam.zfar);
    // The eye is at infinity: v is the camera's +Z (toward the viewer) in world space.
    s.eye = glm::vec4(glm::normalize(glm::vec3(cam.cameraToWorld[2])), 0.0f);
  } else {
    s.proj = perspectiveVk(cam.yfov, aspect, cam.znear, cam.zfar);
    s.eye = glm::vec4(glm::vec3(cam.cameraToWorld[3]), 1.0f);
  }
  return s;
}

} // namespace rtr::render
