#include "scene/spheres_scene.h"

#include "scene/meshes.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace rtr::scene {

namespace {
constexpr float kRadius = 0.4f;
constexpr float kHalfFov = 0.39269908f; // 22.5° in radians
} // namespace

float spheresCameraDistance(int n) {
  return (float(n - 1) / 2.0f) / std::tan(kHalfFov) + kRadius / std::sin(kHalfFov);
}

Scene makeSpheresScene(int n) {
  Scene s;
  s.meshes.push_back(makeUvSphere(kRadius, 32, 16));
  s.meshes.back().name = "bench sphere";
  Material m;
  m.name = "bench";
  m.baseColor = {0.8f, 0.3f, 0.2f, 1.0f};
  m.specular = glm::vec3(0.04f);
  m.shininess = 32.0f;
  s.materials.push_back(m);
  Object grid;
  grid.name = "grid";
  grid.mesh = 0;
  grid.material = 0;
  grid.transforms.clear();
  const float half = float(n - 1) / 2.0f;
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix)
      grid.transforms.push_back(
          glm::translate(glm::mat4(1.0f), glm::vec3(float(ix) - half, float(iy) - half, 0.0f)));
  s.objects.push_back(grid);
  Camera cam;
  cam.name = "bench";
  cam.yfov = 2.0f * kHalfFov;
  cam.znear = 0.1f;
  cam.zfar = 1000.0f;
  cam.cameraToWorld = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, spheresCameraDistance(n)));
  s.cameras.push_back(cam);
  DirectionalLight light;
  light.name = "bench";
  light.toLight = glm::normalize(glm::vec3(1.0f));
  light.irradiance = glm::vec3(1.0f);
  s.lights.push_back(light);
  s.ambient = glm::vec3(0.03f);
  s.clearColor = glm::vec4(0.05f, 0.05f, 0.05f, 1.0f);
  return s;
}

} // namespace rtr::scene
