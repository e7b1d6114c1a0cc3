// Projection matrices for Vulkan's clip space (note §4.6, with the Vulkan conventions of DESIGN.md).
// GLM is column-major: m[c][r] is column c, row r, so "row r of the matrix times a point" reads
// m[0][r]*x + m[1][r]*y + m[2][r]*z + m[3][r]*w.
// Limits: no checks on the arguments; the callers (camera loading) reject n <= 0, n >= f, l == r, b == t,
// yfov outside (0, pi) and aspect <= 0 before building a matrix.
#include "core/projection.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace rtr {

// With g = 1/tan(yfov/2) and view point (x, y, z, 1), z in [-f, -n]:
//   x_c = (g/aspect) x
//   y_c = -g y                          (the minus sign: Vulkan's clip y points down)
//   z_c = f/(n-f) z + n f/(n-f)         (z = -n -> z_c = 0,  z = -f -> z_c = f = w_c, so depth in [0,1])
//   w_c = -z                            (looking down -Z: the distance in front of the eye)
// This is the OpenGL matrix of note §4.6.2 (as corrected in DESIGN.md) with depth remapped to [0,1]
// and the y row negated; equal to glm::perspectiveRH_ZO with m[1][1] negated.
glm::mat4 perspectiveVk(float yfov, float aspect, float n, float f) {
  const float g = 1.0f / std::tan(yfov * 0.5f);
  glm::mat4 m(0.0f);
  m[0][0] = g / aspect;
  m[1][1] = -g;
  m[2][2] = f / (n - f);
  m[2][3] = -1.0f;
  m[3][2] = n * f / (n - f);
  return m;
}

// The orthographic box [l,r] x [b,t] x [-n,-f] maps to x, y in [-1,1] and z in [0,1]:
//   x_c =  2/(r-l) x - (r+l)/(r-l)
//   y_c = -2/(t-b) y + (t+b)/(t-b)      (y row negated: view y = t lands at clip y = -1, the top row)
//   z_c = -1/(f-n) z - n/(f-n)          (z = -n -> 0, z = -f -> 1)
//   w_c = 1
// Equal to glm::orthoRH_ZO with its y row (m[1][1], m[3][1]) negated.
glm::mat4 orthographicVk(float l, float r, float b, float t, float n, float f) {
  glm::mat4 m(1.0f);
  m[0][0] = 2.0f / (r - l);
  m[3][0] = -(r + l) / (r - l);
  m[1][1] = -2.0f / (t - b);
  m[3][1] = (t + b) / (t - b);
  m[2][2] = -1.0f / (f - n);
  m[3][2] = -n / (f - n);
  return m;
}

// glm::lookAtRH builds the rigid world->view transform (rows: right, up, -forward; then -R*eye).
// Degenerate input would give NaNs there, so: eye == center looks down -Z, and an `up` parallel to the
// view direction is replaced by +Z or +X (whichever is less parallel), so a camera looking straight
// down still gets a valid basis.
glm::mat4 lookAt(const glm::vec3& eye, const glm::vec3& center, const glm::vec3& up) {
  glm::vec3 target = center;
  if (glm::length(center - eye) < 1e-12f) target = eye + glm::vec3(0.0f, 0.0f, -1.0f);
  const glm::vec3 forward = glm::normalize(target - eye);
  glm::vec3 u = up;
  if (glm::length(glm::cross(forward, u)) < 1e-6f * std::max(glm::length(u), 1e-30f))
    u = std::abs(forward.z) < 0.9f ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
  return glm::lookAtRH(eye, target, u);
}

} // namespace rtr
