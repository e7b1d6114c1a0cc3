#pragma once
// Unit dual quaternions for rigid transforms and dual-quaternion skinning (note §4.4; Kavan, Collins,
// Žára, O'Sullivan, "Skinning with Dual Quaternions", I3D 2007):
//   q̂ = q_r + ε q_d, q_r = the rotation (unit), q_d = ½ (t, 0)·q_r: rotate by q_r, then translate by t.
// A unit dual quaternion has |q_r| = 1 and q_r·q_d = 0; t = 2 (q_d q_r*)_v.
//
// GLM vs ours: GLM's gtx/dual_quaternion (experimental: needs GLM_ENABLE_EXPERIMENTAL) has the same
// representation (glm::dualquat(q, t) is our dualQuatFrom; the test checks it) but only a two-way lerp and
// a normalisation that leaves q_r·q_d != 0. Skinning needs the n-way sign-aligned blend with the full
// normalisation, and engine/core enables no experimental GLM extension, so this is a plain pair of
// glm::quat with the few operations skinning uses. A DQS vertex shader should use the same formulas as
// blend and transformPoint, so that the CPU twin and the GPU agree.
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <span>

namespace rtr {

struct DualQuat {
  glm::quat real{1.0f, 0.0f, 0.0f, 0.0f}; // q_r: the rotation
  glm::quat dual{0.0f, 0.0f, 0.0f, 0.0f}; // q_d = ½ t q_r
};

// Rotate by `rotation` (normalised here), then translate by t.
DualQuat dualQuatFrom(const glm::quat& rotation, const glm::vec3& t);
// The rigid part of an affine matrix: its rotation (the R of core/decompose.h's T·R·H·S) and translation.
// Scale and shear are dropped: dual quaternions represent rigid transforms only; Kavan et al. handle scale
// with a separate blended matrix. A singular matrix gives the identity rotation with its translation.
DualQuat dualQuatFromMatrix(const glm::mat4& m);

// The translation t = 2 (q_d q_r*)_v of a unit dual quaternion.
glm::vec3 dualQuatTranslation(const DualQuat& d);
// The rigid 4x4 matrix T(t)·R(q_r).
glm::mat4 dualQuatToMatrix(const DualQuat& d);

// Composition: (a·b) applies b first, like matrices: (a_r b_r) + ε (a_r b_d + a_d b_r).
DualQuat operator*(const DualQuat& a, const DualQuat& b);

// Unit normalisation of Kavan et al.: q̂/‖q̂‖ with ‖q̂‖ = |q_r| + ε (q_r·q_d)/|q_r|, i.e.
//   q_r' = q_r/|q_r|,  q_d' = q_d/|q_r| - q_r' (q_r'·q_d)/|q_r|,
// which leaves |q_r'| = 1 and q_r'·q_d' = 0. Limits: q_r = 0 (weights cancelling) returns the identity.
DualQuat normalize(const DualQuat& d);

// Dual-quaternion linear blending (DLB): Σ w_i ŝ_i q̂_i, normalised, where ŝ_i = ±1 makes each q_r,i point
// into the same half of the 4D sphere as the first one (q and -q are the same transform, and blending
// across the halves would take the long way and collapse). The spans must have equal length; extra
// entries in the longer one are ignored. Negative weights are allowed (as morph weights are); zero
// entries contribute nothing.
DualQuat blend(std::span<const DualQuat> transforms, std::span<const float> weights);

// q̂ applied to a point (rotation then translation) and to a direction (rotation only), in the forms a vertex
// shader uses (Kavan et al. eq. 4, no matrix built):
//   p' = p + 2 r_v × (r_v × p + r_w p) + 2 (r_w d_v - d_w r_v + r_v × d_v)
//   v' = v + 2 r_v × (r_v × v + r_w v)
// Both assume a unit dual quaternion (normalize first).
glm::vec3 transformPoint(const DualQuat& d, const glm::vec3& p);
glm::vec3 transformVector(const DualQuat& d, const glm::vec3& v);

} // namespace rtr
