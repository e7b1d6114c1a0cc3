#pragma once
// Decomposition of an affine matrix into translation, rotation, shear and scale (note §4.2.3):
//   M = T(t) · R(q) · H(shear) · S(scale)
// read right to left: scale along the object axes, then shear, then rotate, then translate.
// H is unit upper triangular,
//   H = | 1  xy  xz |
//       | 0  1   yz |    (x += xy·y + xz·z, y += yz·z; = H_yz(yz)·H_xy(xy)·H_xz(xz) in §4.1.4's notation)
//       | 0  0   1  |
// so a glTF-style T·R·S matrix comes back with zero shear. It is the QR factorisation of the upper 3x3 by
// Gram–Schmidt on its columns (x first): R = Q, H·S = the triangular factor with its diagonal split off as S.
// A mirror (det < 0) is returned as a negative scale.z with a proper rotation (det R = +1).
//
// GLM vs ours: glm::decompose (gtx/matrix_decompose, experimental) runs the same Gram–Schmidt
// (Graphics Gems II "unmatrix") but also splits off a perspective part, stores the shear reversed
// (skew.z = xy, skew.x = yz), states no recomposition order, and turns a mirror into three negative scales;
// ours states and tests the order, keeps a single negative scale, and reports failures as Result.
#include "core/result.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace rtr {

struct Decomposition {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 shear{0.0f}; // (xy, xz, yz): H's entries above the diagonal
  glm::vec3 scale{1.0f}; // x, y > 0; z < 0 for a mirror
};

// Errors (one line, "decompose: ..."): the bottom row is not (0, 0, 0, 1) (a projection, not affine), an
// entry is not finite, or the upper 3x3 is singular to float precision (a column within 1e-6 relative of
// the span of the ones before it: a zero scale, or a shear that flattens the volume).
Result<Decomposition> decompose(const glm::mat4& m);

// The unit upper-triangular H of a shear (xy, xz, yz).
glm::mat4 shearMatrix(const glm::vec3& shear);

// T(t)·R(q)·H·S(s): the inverse of decompose.
glm::mat4 recompose(const Decomposition& d);

} // namespace rtr
