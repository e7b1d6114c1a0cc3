// Affine decomposition M = T·R·H·S by Gram–Schmidt QR of the upper 3x3 (see decompose.h).
#include "core/decompose.h"

#include "core/quaternion.h"
#include "core/transform.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace rtr {

namespace {

constexpr float kDependent = 1e-6f; // a column this close (relative) to the earlier columns' span: singular

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

} // namespace

Result<Decomposition> decompose(const glm::mat4& m) {
  if (!finite(m)) return makeError("decompose: the matrix has a non-finite entry");
  if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f)
    return makeError(
        "decompose: the bottom row is not (0, 0, 0, 1); a projective matrix has no T·R·H·S form");
  const glm::vec3 a0(m[0]), a1(m[1]), a2(m[2]);

  // Modified Gram–Schmidt: each column loses its components along the earlier q's, one at a time.
  const float u00 = glm::length(a0);
  if (!(u00 > 0.0f)) return makeError("decompose: the matrix is singular (the x axis has zero length)");
  const glm::vec3 q0 = a0 / u00;
  const float u01 = glm::dot(q0, a1);
  const glm::vec3 v1 = a1 - u01 * q0;
  const float u11 = glm::length(v1);
  if (!(u11 > kDependent * glm::length(a1)) || !(u11 > 0.0f))
    return makeError("decompose: the matrix is singular (the y axis is parallel to the x axis)");
  const glm::vec3 q1 = v1 / u11;
  const float u02 = glm::dot(q0, a2);
  glm::vec3 v2 = a2 - u02 * q0;
  const float u12 = glm::dot(q1, v2);
  v2 -= u12 * q1;
  float u22 = glm::length(v2);
  if (!(u22 > kDependent * glm::length(a2)) || !(u22 > 0.0f))
    return makeError("decompose: the matrix is singular (the z axis lies in the x-y plane)");
  glm::vec3 q2 = v2 / u22;
  // A mirror: Q = (q0, q1, q2) has det -1. Flip q2 and the z row of the triangular factor (only u22 is in
  // it), so R is a rotation and scale.z carries the reflection.
  if (glm::dot(glm::cross(q0, q1), q2) < 0.0f) {
    q2 = -q2;
    u22 = -u22;
  }

  Decomposition d;
  d.translation = glm::vec3(m[3]);
  d.rotation = quatFromMatrix(glm::mat3(q0, q1, q2));
  d.scale = glm::vec3(u00, u11, u22);
  d.shear = glm::vec3(u01 / u11, u02 / u22, u12 / u22); // U·S⁻¹ above the diagonal
  return d;
}

glm::mat4 shearMatrix(const glm::vec3& shear) {
  glm::mat4 h(1.0f);
  h[1][0] = shear.x; // row 0, column 1
  h[2][0] = shear.y; // row 0, column 2
  h[2][1] = shear.z; // row 1, column 2
  return h;
}

glm::mat4 recompose(const Decomposition& d) {
  return translation(d.translation) * glm::mat4_cast(d.rotation) * shearMatrix(d.shear) * scaling(d.scale);
}

} // namespace rtr
