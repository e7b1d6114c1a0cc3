// Projection matrices (note §4.6) for Vulkan's clip space (the conventions of DESIGN.md), and the
// OpenGL/DirectX ones for comparison (see projection.h).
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

namespace {

// The perspective scale factors shared by the fov-based builders: x = (g/aspect)·x_view, y = g·y_view.
struct FovScale {
  float x, y;
};
FovScale fovScale(float yfov, float aspect) {
  const float g = 1.0f / std::tan(yfov * 0.5f);
  return {g / aspect, g};
}

} // namespace

// The frustum form of perspectiveVk (equal to it for l = -r, b = -t): x, y as in the note's §4.6.2 matrix
// (the off-centre terms (r+l)/(r-l), (t+b)/(t-b) multiply z), the y row negated, depth as perspectiveVk.
glm::mat4 frustumVk(float l, float r, float b, float t, float n, float f) {
  glm::mat4 m(0.0f);
  m[0][0] = 2.0f * n / (r - l);
  m[2][0] = (r + l) / (r - l);
  m[1][1] = -2.0f * n / (t - b);
  m[2][1] = -(t + b) / (t - b);
  m[2][2] = f / (n - f);
  m[3][2] = n * f / (n - f);
  m[2][3] = -1.0f;
  return m;
}

// Reversed Z is 1 - z_ndc, i.e. the clip z row becomes w_c - z_c:
//   z_c = n/(f-n) z + n f/(f-n):  z = -n -> z_c = n = w_c (1),  z = -f -> 0.
glm::mat4 perspectiveReversedVk(float yfov, float aspect, float n, float f) {
  const FovScale g = fovScale(yfov, aspect);
  glm::mat4 m(0.0f);
  m[0][0] = g.x;
  m[1][1] = -g.y;
  m[2][2] = n / (f - n);
  m[3][2] = n * f / (f - n);
  m[2][3] = -1.0f;
  return m;
}

// perspectiveVk as f -> inf: f/(n-f) -> -1, n f/(n-f) -> -n, so z_c = -z - n, w_c = -z: z_ndc = 1 - n/d.
glm::mat4 perspectiveInfiniteVk(float yfov, float aspect, float n) {
  const FovScale g = fovScale(yfov, aspect);
  glm::mat4 m(0.0f);
  m[0][0] = g.x;
  m[1][1] = -g.y;
  m[2][2] = -1.0f;
  m[3][2] = -n;
  m[2][3] = -1.0f;
  return m;
}

// perspectiveReversedVk as f -> inf: z_c = n, w_c = -z: z_ndc = n/d.
glm::mat4 perspectiveInfiniteReversedVk(float yfov, float aspect, float n) {
  const FovScale g = fovScale(yfov, aspect);
  glm::mat4 m(0.0f);
  m[0][0] = g.x;
  m[1][1] = -g.y;
  m[3][2] = n;
  m[2][3] = -1.0f;
  return m;
}

// OpenGL: GLM's right-handed [-1, 1] functions are exactly the corrected §4.6.2 matrices (tested).
glm::mat4 perspectiveGL(float yfov, float aspect, float n, float f) {
  return glm::perspectiveRH_NO(yfov, aspect, n, f);
}
glm::mat4 frustumGL(float l, float r, float b, float t, float n, float f) {
  return glm::frustumRH_NO(l, r, b, t, n, f);
}
glm::mat4 orthographicGL(float l, float r, float b, float t, float n, float f) {
  return glm::orthoRH_NO(l, r, b, t, n, f);
}
glm::mat4 perspectiveInfiniteGL(float yfov, float aspect, float n) {
  return glm::infinitePerspectiveRH(yfov, aspect, n);
}

// DirectX: left-handed, so w_c = +z and the depth row is increasing in z.
glm::mat4 perspectiveDX(float yfov, float aspect, float n, float f) {
  return glm::perspectiveLH_ZO(yfov, aspect, n, f);
}
// Not glm::frustumLH_ZO: GLM 0.9.9.8 (Debian 12) gives its off-centre terms the right-handed sign
// (g-truc/glm#982, fixed after that release), so an off-centre frustum misses the canonical volume (the
// corner test caught it). This is D3DXMatrixPerspectiveOffCenterLH, transposed for column vectors:
//   x_c = 2n/(r-l) x - (r+l)/(r-l) z,   y_c = 2n/(t-b) y - (t+b)/(t-b) z,
//   z_c = f/(f-n) z - f n/(f-n),        w_c = z.
glm::mat4 frustumDX(float l, float r, float b, float t, float n, float f) {
  glm::mat4 m(0.0f);
  m[0][0] = 2.0f * n / (r - l);
  m[2][0] = -(r + l) / (r - l);
  m[1][1] = 2.0f * n / (t - b);
  m[2][1] = -(t + b) / (t - b);
  m[2][2] = f / (f - n);
  m[3][2] = -f * n / (f - n);
  m[2][3] = 1.0f;
  return m;
}
glm::mat4 orthographicDX(float l, float r, float b, float t, float n, float f) {
  return glm::orthoLH_ZO(l, r, b, t, n, f);
}

// z_c = -n/(f-n) z + f n/(f-n), w_c = z:  z = n -> 1, z = f -> 0.
glm::mat4 perspectiveReversedDX(float yfov, float aspect, float n, float f) {
  const FovScale g = fovScale(yfov, aspect);
  glm::mat4 m(0.0f);
  m[0][0] = g.x;
  m[1][1] = g.y;
  m[2][2] = -n / (f - n);
  m[3][2] = f * n / (f - n);
  m[2][3] = 1.0f;
  return m;
}

// perspectiveDX as f -> inf: z_c = z - n, w_c = z: z_ndc = 1 - n/z.
glm::mat4 perspectiveInfiniteDX(float yfov, float aspect, float n) {
  const FovScale g = fovScale(yfov, aspect);
  glm::mat4 m(0.0f);
  m[0][0] = g.x;
  m[1][1] = g.y;
  m[2][2] = 1.0f;
  m[3][2] = -n;
  m[2][3] = 1.0f;
  return m;
}

// z_c = n, w_c = z: z_ndc = n/z.
glm::mat4 perspectiveInfiniteReversedDX(float yfov, float aspect, float n) {
  const FovScale g = fovScale(yfov, aspect);
  glm::mat4 m(0.0f);
  m[0][0] = g.x;
  m[1][1] = g.y;
  m[3][2] = n;
  m[2][3] = 1.0f;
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
