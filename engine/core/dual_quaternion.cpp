// Dual quaternions for rigid transforms and skinning (note §4.4, Kavan et al. 2007); see the header.
#include "core/dual_quaternion.h"

#include "core/decompose.h"
#include "core/quaternion.h"

#include <algorithm>
#include <glm/geometric.hpp>

namespace rtr {

DualQuat dualQuatFrom(const glm::quat& rotation, const glm::vec3& t) {
  const glm::quat r = glm::normalize(rotation);
  return {r, glm::quat(0.0f, t.x, t.y, t.z) * r * 0.5f};
}

DualQuat dualQuatFromMatrix(const glm::mat4& m) {
  const glm::vec3 t(m[3]);
  const Result<Decomposition> d = decompose(m);
  return dualQuatFrom(d.ok() ? d->rotation : glm::quat(1.0f, 0.0f, 0.0f, 0.0f), t);
}

glm::vec3 dualQuatTranslation(const DualQuat& d) {
  const glm::quat t = d.dual * glm::conjugate(d.real) * 2.0f;
  return glm::vec3(t.x, t.y, t.z);
}

glm::mat4 dualQuatToMatrix(const DualQuat& d) {
  glm::mat4 m(quatToMatrix(d.real));
  m[3] = glm::vec4(dualQuatTranslation(d), 1.0f);
  return m;
}

DualQuat operator*(const DualQuat& a, const DualQuat& b) {
  return {a.real * b.real, a.real * b.dual + a.dual * b.real};
}

DualQuat normalize(const DualQuat& d) {
  const float len = glm::length(d.real);
  if (!(len > 0.0f)) return DualQuat{};
  const glm::quat r = d.real / len;
  const glm::quat dual = d.dual / len;
  return {r, dual - r * glm::dot(r, dual)};
}

DualQuat blend(std::span<const DualQuat> transforms, std::span<const float> weights) {
  const size_t n = std::min(transforms.size(), weights.size());
  if (n == 0) return DualQuat{};
  const glm::quat pivot = transforms[0].real;
  DualQuat sum{glm::quat(0.0f, 0.0f, 0.0f, 0.0f), glm::quat(0.0f, 0.0f, 0.0f, 0.0f)};
  for (size_t i = 0; i < n; ++i) {
    const float w = glm::dot(pivot, transforms[i].real) < 0.0f ? -weights[i] : weights[i];
    sum.real += transforms[i].real * w;
    sum.dual += transforms[i].dual * w;
  }
  return normalize(sum);
}

glm::vec3 transformPoint(const DualQuat& d, const glm::vec3& p) {
  const glm::vec3 rv(d.real.x, d.real.y, d.real.z), dv(d.dual.x, d.dual.y, d.dual.z);
  const float rw = d.real.w, dw = d.dual.w;
  return p + 2.0f * glm::cross(rv, glm::cross(rv, p) + rw * p) +
         2.0f * (rw * dv - dw * rv + glm::cross(rv, dv));
}

glm::vec3 transformVector(const DualQuat& d, const glm::vec3& v) {
  const glm::vec3 rv(d.real.x, d.real.y, d.real.z);
  return v + 2.0f * glm::cross(rv, glm::cross(rv, v) + d.real.w * v);
}

} // namespace rtr
