// Basic transforms (note §4.1, §4.2.4). GLM is column-major: m[c][r] is column c, row r, so the note's
// entry in row r, column c is set as m[c][r].
#include "core/transform.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_access.hpp>
#include <glm/matrix.hpp>

namespace rtr {

glm::mat4 translation(const glm::vec3& t) {
  glm::mat4 m(1.0f);
  m[3] = glm::vec4(t, 1.0f);
  return m;
}

// Each matrix below is the note's §4.1.2 matrix, entry by entry.
glm::mat4 rotationX(float phi) {
  const float c = std::cos(phi), s = std::sin(phi);
  glm::mat4 m(1.0f);
  m[1][1] = c; // row 1: (0, c, -s)
  m[2][1] = -s;
  m[1][2] = s; // row 2: (0, s, c)
  m[2][2] = c;
  return m;
}

glm::mat4 rotationY(float phi) {
  const float c = std::cos(phi), s = std::sin(phi);
  glm::mat4 m(1.0f);
  m[0][0] = c; // row 0: (c, 0, s)
  m[2][0] = s;
  m[0][2] = -s; // row 2: (-s, 0, c)
  m[2][2] = c;
  return m;
}

glm::mat4 rotationZ(float phi) {
  const float c = std::cos(phi), s = std::sin(phi);
  glm::mat4 m(1.0f);
  m[0][0] = c; // row 0: (c, -s, 0)
  m[1][0] = -s;
  m[0][1] = s; // row 1: (s, c, 0)
  m[1][1] = c;
  return m;
}

// Zeroing the smallest component keeps s̄ far from zero: its length is at least sqrt(2/3)·|r| of the two
// largest components, so the normalisation is well conditioned for every axis. Ties (|r_x| == |r_y|, ...)
// go to the first matching case; any of the tied choices is perpendicular to r.
AxisBasis axisBasis(const glm::vec3& axis) {
  const glm::vec3 r = glm::normalize(axis);
  const glm::vec3 a = glm::abs(r);
  glm::vec3 sBar;
  if (a.x <= a.y && a.x <= a.z)
    sBar = glm::vec3(0.0f, -r.z, r.y);
  else if (a.y <= a.x && a.y <= a.z)
    sBar = glm::vec3(-r.z, 0.0f, r.x);
  else
    sBar = glm::vec3(-r.y, r.x, 0.0f);
  const glm::vec3 s = glm::normalize(sBar);
  return {r, s, glm::cross(r, s)};
}

glm::mat4 rotationAxisBasis(const glm::vec3& axis, float phi) {
  const AxisBasis b = axisBasis(axis);
  // M has rows r, s, t: M maps r to x, s to y, t to z. Its columns are therefore the components.
  glm::mat4 m(1.0f);
  m = glm::row(m, 0, glm::vec4(b.r, 0.0f));
  m = glm::row(m, 1, glm::vec4(b.s, 0.0f));
  m = glm::row(m, 2, glm::vec4(b.t, 0.0f));
  return glm::transpose(m) * rotationX(phi) * m;
}

glm::mat4 rotationAxisClosed(const glm::vec3& axis, float phi) {
  const glm::vec3 r = glm::normalize(axis);
  const float c = std::cos(phi), s = std::sin(phi), k = 1.0f - c;
  glm::mat4 m(1.0f);
  m[0][0] = c + k * r.x * r.x; // row 0
  m[1][0] = k * r.x * r.y - r.z * s;
  m[2][0] = k * r.x * r.z + r.y * s;
  m[0][1] = k * r.x * r.y + r.z * s; // row 1
  m[1][1] = c + k * r.y * r.y;
  m[2][1] = k * r.y * r.z - r.x * s;
  m[0][2] = k * r.x * r.z - r.y * s; // row 2
  m[1][2] = k * r.y * r.z + r.x * s;
  m[2][2] = c + k * r.z * r.z;
  return m;
}

glm::mat4 scaling(const glm::vec3& s) {
  glm::mat4 m(1.0f);
  m[0][0] = s.x;
  m[1][1] = s.y;
  m[2][2] = s.z;
  return m;
}

glm::mat4 scalingUniform(float s) {
  return scaling(glm::vec3(s));
}

glm::mat4 scalingUniformW(float s) {
  glm::mat4 m(1.0f);
  m[3][3] = 1.0f / s;
  return m;
}

glm::mat4 scalingAlong(const glm::vec3& fx, const glm::vec3& fy, const glm::vec3& fz, const glm::vec3& s) {
  glm::mat4 f(1.0f);
  f = glm::row(f, 0, glm::vec4(fx, 0.0f));
  f = glm::row(f, 1, glm::vec4(fy, 0.0f));
  f = glm::row(f, 2, glm::vec4(fz, 0.0f));
  return glm::transpose(f) * scaling(s) * f;
}

glm::mat4 shear(Axis i, Axis j, float s) {
  glm::mat4 m(1.0f);
  if (i != j) m[int(j)][int(i)] = s; // row i, column j: x_i' = x_i + s·x_j
  return m;
}

glm::mat4 shearXY(float s, float t) {
  glm::mat4 m(1.0f);
  m[2][0] = s; // row 0, column 2
  m[2][1] = t; // row 1, column 2
  return m;
}

glm::mat4 trs(const glm::vec3& t, const glm::quat& q, const glm::vec3& s) {
  return translation(t) * glm::mat4_cast(q) * scaling(s);
}

bool isReflection(const glm::mat4& m) {
  return glm::determinant(glm::mat3(m)) < 0.0f;
}

glm::mat4 rigidInverse(const glm::mat4& x) {
  const glm::mat3 rt = glm::transpose(glm::mat3(x));
  glm::mat4 inv(rt);
  inv[3] = glm::vec4(-(rt * glm::vec3(x[3])), 1.0f);
  return inv;
}

bool isRigid(const glm::mat4& m, float tol) {
  const glm::mat3 r(m);
  const glm::mat3 g = glm::transpose(r) * r;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k)
      if (std::abs(g[c][k] - (c == k ? 1.0f : 0.0f)) > tol) return false;
  const bool affine = m[0][3] == 0.0f && m[1][3] == 0.0f && m[2][3] == 0.0f && m[3][3] == 1.0f;
  return affine && glm::determinant(r) > 0.0f;
}

glm::mat3 adjointTranspose(const glm::mat3& m) {
  return glm::mat3(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
}

NormalMatrix normalMatrix(const glm::mat4& model, float tol) {
  const glm::mat3 a(model);
  const glm::mat3 g = glm::transpose(a) * a; // Gram matrix: k²·I exactly when a = k·(orthonormal)
  const float k2 = (g[0][0] + g[1][1] + g[2][2]) / 3.0f;
  float offIdentity = 0.0f; // largest |g - k²I| entry
  float offOne = 0.0f;      // largest |g - I| entry
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      const float id = c == r ? 1.0f : 0.0f;
      offIdentity = std::max(offIdentity, std::abs(g[c][r] - k2 * id));
      offOne = std::max(offOne, std::abs(g[c][r] - id));
    }
  if (offOne <= tol) return {a, NormalCase::Orthonormal};
  if (k2 > 0.0f && offIdentity <= tol * k2) return {a, NormalCase::UniformScale};
  const float det = glm::determinant(a);
  return {adjointTranspose(a) * (det < 0.0f ? -1.0f : 1.0f), NormalCase::General};
}

} // namespace rtr
