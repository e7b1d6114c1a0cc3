#include "spheres_scene.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace rtr::rawbench {

SphereMesh buildSphereMesh() {
  constexpr int S = kSphereSlices, T = kSphereStacks;
  constexpr double kPi = 3.14159265358979323846;
  SphereMesh mesh;
  mesh.vertices.reserve(kSphereVertexCount);
  for (int i = 0; i <= T; ++i) {
    for (int j = 0; j <= S; ++j) {
      double phi = kPi * i / T, theta = 2.0 * kPi * j / S;
      glm::vec3 n(float(std::sin(phi) * std::cos(theta)), float(std::cos(phi)),
                  float(-std::sin(phi) * std::sin(theta)));
      mesh.vertices.push_back({kSphereRadius * n, n});
    }
  }
  auto v = [](int i, int j) { return uint16_t(i * (S + 1) + j); };
  mesh.indices.reserve(kSphereIndexCount);
  for (int i = 0; i < T; ++i) {
    for (int j = 0; j < S; ++j) {
      uint16_t a = v(i, j), b = v(i + 1, j), c = v(i + 1, j + 1), d = v(i, j + 1);
      if (i != 0) mesh.indices.insert(mesh.indices.end(), {a, b, d});
      if (i != T - 1) mesh.indices.insert(mesh.indices.end(), {d, b, c});
    }
  }
  return mesh;
}

std::vector<glm::vec3> gridOffsets(int n) {
  std::vector<glm::vec3> offsets;
  offsets.reserve(size_t(n) * n);
  float half = float(n - 1) / 2.0f;
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) offsets.emplace_back(float(ix) - half, float(iy) - half, 0.0f);
  return offsets;
}

float cameraDistance(int n) {
  double halfFov = 22.5 * 3.14159265358979323846 / 180.0;
  return float((n - 1) / 2.0 / std::tan(halfFov) + kSphereRadius / std::sin(halfFov));
}

SpheresCamera spheresCamera(int n, int width, int height) {
  glm::mat4 p = glm::perspectiveRH_ZO(glm::radians(45.0f), float(width) / float(height), 0.1f, 1000.0f);
  p[1][1] = -p[1][1];
  glm::vec3 eye(0.0f, 0.0f, cameraDistance(n));
  glm::mat4 v = glm::lookAtRH(eye, glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  return {p * v, glm::vec4(eye, 1.0f)};
}

} // namespace rtr::rawbench
