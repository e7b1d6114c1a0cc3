#pragma once
// The Euler transform of note §4.2.1–4.2.2 in the corrected form of DESIGN.md:
//   E(h, p, r) = Rz(r)·Rx(p)·Ry(h)   (head about y, then pitch about x, then roll about z)
// with extraction h = atan2(-f20, f22), p = asin(f21), r = atan2(-f01, f11), and at gimbal lock (cos p = 0)
// h = 0, r = atan2(f10, f00).
//
// GLM vs ours: GLM's gtx/euler_angles (experimental: needs GLM_ENABLE_EXPERIMENTAL) has eulerAngleZXY
// (this product; the test checks it) and extractEulerAngleZXY, which is robust in the same way as ours (it
// solves r first and fits h to the rest) but has no gimbal-lock convention: at the lock it returns whatever
// split of r ± h the rounding gives. Ours follows the note's formulas and its h = 0 convention.
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

namespace rtr {

struct EulerAngles {
  float head = 0.0f;  // h, about y (applied first)
  float pitch = 0.0f; // p, about x, in [-pi/2, pi/2] when extracted
  float roll = 0.0f;  // r, about z (applied last)
};

// E(h, p, r) = Rz(r)·Rx(p)·Ry(h) (core/transform.h's rotations).
glm::mat4 eulerToMatrix(const EulerAngles& e);

struct EulerExtraction {
  EulerAngles angles;
  bool gimbalLock = false; // cos p ~ 0: only r + h (p = pi/2) or r - h (p = -pi/2) is defined; h was set to 0
};

// Angles with eulerToMatrix(angles) == f for a rotation matrix f (orthonormal, det 1). Limits: the upper 3x3
// of a matrix with scale or shear gives meaningless angles; decompose (core/decompose.h) first.
//
// Numerics (float): p is the note's asin(f21), computed as atan2(f21, sqrt(f20² + f22²)) — the same angle,
// but asin's infinite slope at ±1 would turn 1e-7 of rounding into 3e-4 rad. r = atan2(-f01, f11) divides out
// cos p, so near the lock both entries are O(cos p) and their rounding dominates; r is therefore read from
// the column F·Ry(h)⁻¹·(1,0,0)ᵀ = (cos r, sin r, 0)ᵀ, i.e. r = atan2(f10 cos h + f12 sin h, f00 cos h +
// f02 sin h). That is the note's r wherever cos p != 0, and at h = 0 it is exactly the lock formula
// atan2(f10, f00); it also absorbs any error in h (r + h stays right), so the rebuilt matrix matches f to
// rounding for every p. Gimbal lock is declared when sqrt(f20² + f22²) = |cos p| < kGimbalLockCos.
EulerExtraction matrixToEuler(const glm::mat3& f);
inline constexpr float kGimbalLockCos = 1e-6f;

} // namespace rtr
