// Quaternion operations GLM lacks or does in another way (note §4.3); see quaternion.h for the split.
#include "core/quaternion.h"

#include "core/transform.h"

#include <cmath>
#include <glm/ext/quaternion_exponential.hpp>
#include <glm/geometric.hpp>

namespace rtr {

namespace {

glm::vec3 vecPart(const glm::quat& q) {
  return glm::vec3(q.x, q.y, q.z);
}

// Below this |q_v| the axis direction is noise; sin(a)/a and friends are replaced by their limits.
constexpr float kTinyVector = 1e-20f;

} // namespace

glm::quat qexp(const glm::quat& q) {
  const glm::vec3 v = vecPart(q);
  const float a = glm::length(v);
  const float ew = std::exp(q.w);
  // sin(a)/a -> 1 as a -> 0, so a tiny vector part passes through scaled by e^{q_w}.
  const float sinc = a > kTinyVector ? std::sin(a) / a : 1.0f;
  const glm::vec3 xyz = ew * sinc * v;
  return glm::quat(ew * std::cos(a), xyz.x, xyz.y, xyz.z);
}

glm::quat qlog(const glm::quat& q) {
  return glm::log(q);
}

// exp(t log q) written out: with log q = (ln n, phi û), q^t = n^t (cos(t phi), sin(t phi) û). phi comes from
// atan2 (never from asin), so a negative q_w keeps its meaning (phi > pi/2).
glm::quat qpow(const glm::quat& q, float t) {
  const glm::vec3 v = vecPart(q);
  const float vl = glm::length(v);
  const float n = std::sqrt(glm::dot(q, q));
  const float phi = std::atan2(vl, q.w);
  const float nt = std::pow(n, t);
  if (vl <= kTinyVector) {
    // A real q: q^t is real for q_w > 0; for q_w < 0 the axis is arbitrary (pick x, as glm::log does).
    if (q.w >= 0.0f) return glm::quat(nt, 0.0f, 0.0f, 0.0f);
    return glm::quat(nt * std::cos(t * phi), nt * std::sin(t * phi), 0.0f, 0.0f);
  }
  const glm::vec3 xyz = (nt * std::sin(t * phi) / vl) * v;
  return glm::quat(nt * std::cos(t * phi), xyz.x, xyz.y, xyz.z);
}

glm::vec3 rotatePoint(const glm::quat& q, const glm::vec3& p) {
  const glm::quat r = q * glm::quat(0.0f, p.x, p.y, p.z) * glm::inverse(q);
  return vecPart(r);
}

glm::mat3 quatToMatrix(const glm::quat& q) {
  const float s = 2.0f / glm::dot(q, q);
  const float x = q.x, y = q.y, z = q.z, w = q.w;
  glm::mat3 m;
  m[0][0] = 1.0f - s * (y * y + z * z); // row 0 (GLM: m[column][row])
  m[1][0] = s * (x * y - w * z);
  m[2][0] = s * (x * z + w * y);
  m[0][1] = s * (x * y + w * z); // row 1
  m[1][1] = 1.0f - s * (x * x + z * z);
  m[2][1] = s * (y * z - w * x);
  m[0][2] = s * (x * z - w * y); // row 2
  m[1][2] = s * (y * z + w * x);
  m[2][2] = 1.0f - s * (x * x + y * y);
  return m;
}

glm::quat quatFromMatrix(const glm::mat3& m) {
  return glm::normalize(glm::quat_cast(m));
}

float arcAngle(const glm::quat& q, const glm::quat& r) {
  const glm::quat rr = glm::dot(q, r) < 0.0f ? -r : r;
  const glm::quat d = q - rr, s = q + rr;
  return 2.0f * std::atan2(std::sqrt(glm::dot(d, d)), std::sqrt(glm::dot(s, s)));
}

glm::quat slerp(const glm::quat& q0, const glm::quat& r0, float t) {
  const glm::quat q = glm::normalize(q0);
  glm::quat r = glm::normalize(r0);
  if (glm::dot(q, r) < 0.0f) r = -r; // the shorter of the two arcs (q and -q are the same rotation)
  const float phi = arcAngle(q, r);
  if (phi < kSlerpLerpAngle) return glm::normalize(q * (1.0f - t) + r * t);
  const float sinPhi = std::sin(phi);
  const float a = std::sin((1.0f - t) * phi) / sinPhi, b = std::sin(t * phi) / sinPhi;
  return glm::normalize(q * a + r * b);
}

namespace {

bool normalizeOrFail(glm::vec3& v) {
  const float l = glm::length(v);
  if (!(l > 1e-30f) || !std::isfinite(l)) return false;
  v /= l;
  return true;
}

} // namespace

glm::quat fromTo(const glm::vec3& s0, const glm::vec3& t0) {
  glm::vec3 s = s0, t = t0;
  if (!normalizeOrFail(s) || !normalizeOrFail(t)) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  const float e = glm::dot(s, t);
  glm::vec3 u = glm::cross(s, t);
  if (e >= -0.5f) {
    // The note's formula: 2(1+e) >= 1 here, so nothing cancels.
    const float k = std::sqrt(2.0f * (1.0f + e));
    u /= k;
    return glm::normalize(glm::quat(0.5f * k, u.x, u.y, u.z));
  }
  // Nearly opposite: |u| = sin(angle) is small and carries a relative error ~1e-7/|u|, which matters only
  // where it tilts the axis out of the plane ⟂ s (then s lands off t by about that error). So: the angle from
  // atan2 (accurate near pi), the axis projected back onto the plane ⟂ s. When u vanishes (t = -s, the
  // antiparallel case) any axis ⟂ s gives the half turn; take axisBasis(s).s.
  const float angle = std::atan2(glm::length(u), e);
  glm::vec3 axis = u - glm::dot(u, s) * s;
  if (!normalizeOrFail(axis)) axis = axisBasis(s).s;
  return glm::angleAxis(angle, axis);
}

glm::mat3 fromToMatrix(const glm::vec3& s0, const glm::vec3& t0) {
  glm::vec3 s = s0, t = t0;
  if (!normalizeOrFail(s) || !normalizeOrFail(t)) return glm::mat3(1.0f);
  const float e = glm::dot(s, t);
  if (e < -0.5f) return quatToMatrix(fromTo(s, t));
  const glm::vec3 u = glm::cross(s, t);
  const float h = 1.0f / (1.0f + e);
  glm::mat3 m;
  m[0][0] = e + h * u.x * u.x; // row 0 (GLM: m[column][row])
  m[1][0] = h * u.x * u.y - u.z;
  m[2][0] = h * u.x * u.z + u.y;
  m[0][1] = h * u.x * u.y + u.z; // row 1
  m[1][1] = e + h * u.y * u.y;
  m[2][1] = h * u.y * u.z - u.x;
  m[0][2] = h * u.x * u.z - u.y; // row 2
  m[1][2] = h * u.y * u.z + u.x;
  m[2][2] = e + h * u.z * u.z;
  return m;
}

} // namespace rtr
