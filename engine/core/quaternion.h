#pragma once
// Quaternions (note §4.3) stored as glm::quat. Note: glm::quat's constructor takes (w, x, y, z), and
// glm::quat(1, 0, 0, 0) is the note's identity (0, 1); q_v = (x, y, z), q_w = w.
//
// Taken from GLM as is (each checked against the note's formula in tests/core/quaternion_test.cpp):
//   product q·r               glm::quat operator* (Hamilton product, §4.3.1: (q_v×r_v + r_w q_v + q_w r_v,
//                             q_w r_w - q_v·r_v))
//   conjugate, norm, inverse  glm::conjugate, glm::length (n(q) = sqrt(q·q*)), glm::inverse (q*/n(q)²)
//   unit quaternion from axis/angle  glm::angleAxis(phi, u) = (sin(phi/2) u, cos(phi/2))
//   log                       glm::log: (ln n(q), atan2(|q_v|, q_w)·q_v/|q_v|), fine for non-unit q too
//   rotation of a vector      glm::quat * glm::vec3 (q p q* expanded with cross products; unit q only)
//   matrix -> quaternion      glm::quat_cast: GLM 0.9.9's is already the robust extraction (it picks the
//                             largest of 4q_w², 4q_x², 4q_y², 4q_z² from the diagonal before dividing,
//                             gtc/quaternion.inl), so quatFromMatrix only wraps and normalises it.
// Ours, because GLM 0.9.9 lacks them or does them differently (measured here with GLM 0.9.9.8):
//   qexp      glm::exp ignores q_w (it is exp of the pure part only); ours is e^{q_w}(cos|q_v|, sin|q_v| û).
//   qpow      glm::pow(q, t) recovers the angle with asin when |q_w| > cos(1/2) and so loses the sign of a
//             negative q_w: glm::pow(q, 1) != q for q_w < -0.88. Ours is exp(t·log q).
//   quatToMatrix  glm::mat3_cast assumes n(q) = 1; ours uses s = 2/n(q)², so any non-zero multiple of q
//             gives the same matrix. (The note prints s = 2/n(q), right only where n(q) denotes q·q*, as in
//             RTR's 3rd edition; with the note's own n(q) = sqrt(q·q*) it is 2/n(q)².)
//   rotatePoint   the literal q p q⁻¹ of §4.3.2, valid for non-unit q.
//   slerp     glm::slerp (0.9.9) also takes the shortest arc, and is as accurate as ours for unit inputs (a
//             10,000-pair comparison found equal angle errors); glm::mix, the name GLSL habits suggest, does
//             not take the shortest arc. Ours adds: inputs normalised (keyframes are rarely exactly unit),
//             an explicit near-parallel threshold with a normalised lerp (GLM's lerp branch is unnormalised
//             and only for cos = 1 - 1e-7), a unit result, and one short body the shaders can mirror.
//   fromTo    glm::rotation loses accuracy for nearly opposite vectors: at 1 + s·t ≈ 3e-6 it returned
//             |q| = 0.97 and moved s to 0.1 away from t (measured); ours stays accurate (see fromTo).
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace rtr {

// e^q = e^{q_w} (cos|q_v|, sin|q_v| q_v/|q_v|). For a pure q = phi·u (|u| = 1) this is the unit
// quaternion (sin(phi) u, cos(phi)) of §4.3.1.
glm::quat qexp(const glm::quat& q);
// log q = (ln n(q), atan2(|q_v|, q_w) q_v/|q_v|) (glm::log); for unit q = (sin(phi) u, cos(phi)): phi·u.
// Limits: q = 0 has no logarithm (GLM returns infinities); a real negative q returns (ln|q_w|, pi, 0, 0).
glm::quat qlog(const glm::quat& q);
// q^t = exp(t·log q); for unit q = (sin(phi) u, cos(phi)): (sin(phi t) u, cos(phi t)) (§4.3.1).
glm::quat qpow(const glm::quat& q, float t);

// q p q⁻¹ with p = (p, 0): rotates p about q's axis by twice q's angle; any non-zero multiple of q gives the
// same result (§4.3.2). Limits: q must not be zero.
glm::vec3 rotatePoint(const glm::quat& q, const glm::vec3& p);

// The §4.3.2 matrix M^q with s = 2/n(q)²; exact for non-unit q. Limits: q must not be zero.
glm::mat3 quatToMatrix(const glm::quat& q);
// The unit quaternion of a rotation matrix (orthonormal, det 1), by the largest-diagonal extraction
// (glm::quat_cast), normalised. Returns q or -q (both are the same rotation). Limits: for a matrix with
// scale or shear the result is not meaningful; decompose (core/decompose.h) first.
glm::quat quatFromMatrix(const glm::mat3& m);

// The angle phi between unit quaternions seen as points of the 4D sphere (cos phi = q·r, §4.3.2), for the
// nearer of r and -r, so in [0, pi/2]: half the angle of the rotation r q⁻¹. Computed as
// 2 atan2(|q - r|, |q + r|), accurate also when q ≈ r, where acos(q·r) is not.
float arcAngle(const glm::quat& q, const glm::quat& r);

// Spherical linear interpolation s(q, r, t) = sin((1-t)phi)/sin(phi) q + sin(t phi)/sin(phi) r (§4.3.2),
// along the shorter arc (r is replaced by -r when q·r < 0). For phi below kSlerpLerpAngle the weights are
// (1-t, t) to within phi²/6 and the result is the normalised lerp. Inputs are normalised first; the result
// has unit norm. t outside [0, 1] extrapolates along the same great circle.
glm::quat slerp(const glm::quat& q, const glm::quat& r, float t);
inline constexpr float kSlerpLerpAngle = 1e-3f; // radians on the 4D sphere

// The unit quaternion rotating direction s onto direction t by the smaller angle (§4.3.2):
//   q = ((s × t)/sqrt(2(1+e)), sqrt(2(1+e))/2), e = s·t.
// That formula divides by sqrt(1 + e), which loses accuracy as t nears -s (glm::rotation's problem). For
// e < -0.5 (over 120°) the same rotation is built from the angle atan2(|s × t|, e) and the axis s × t
// projected onto the plane ⟂ s; in the antiparallel case t = -s (s × t = 0), where every axis ⟂ s works,
// it is the half turn about axisBasis(s).s. Inputs are normalised; a zero input returns the identity.
glm::quat fromTo(const glm::vec3& s, const glm::vec3& t);
// The matrix form of §4.3.2, R(s, t) with h = 1/(1+e) and u = s × t, which needs no trigonometry; for
// e < -0.5 it is quatToMatrix(fromTo(s, t)) for the reason above.
glm::mat3 fromToMatrix(const glm::vec3& s, const glm::vec3& t);

} // namespace rtr
