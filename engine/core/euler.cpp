// Euler transform and extraction (note §4.2.1–4.2.2, corrected in DESIGN.md). GLM: m[column][row], so the
// note's f_rc is f[c][r].
#include "core/euler.h"

#include "core/transform.h"

#include <cmath>

namespace rtr {

glm::mat4 eulerToMatrix(const EulerAngles& e) {
  return rotationZ(e.roll) * rotationX(e.pitch) * rotationY(e.head);
}

EulerExtraction matrixToEuler(const glm::mat3& f) {
  // f01 and f11 (the note's r = atan2(-f01, f11)) are not read: r comes from the equivalent column form.
  const float f00 = f[0][0], f02 = f[2][0];
  const float f10 = f[0][1], f12 = f[2][1];
  const float f20 = f[0][2], f21 = f[1][2], f22 = f[2][2];

  EulerExtraction out;
  const float cosP =
      std::sqrt(f20 * f20 + f22 * f22);     // = |cos p|; the row (f20, f22) = cos p (-sin h, cos h)
  out.angles.pitch = std::atan2(f21, cosP); // = asin(f21), accurate near ±pi/2
  out.gimbalLock = cosP < kGimbalLockCos;
  const float h = out.gimbalLock ? 0.0f : std::atan2(-f20, f22);
  out.angles.head = h;
  const float ch = std::cos(h), sh = std::sin(h);
  out.angles.roll = std::atan2(f10 * ch + f12 * sh, f00 * ch + f02 * sh);
  return out;
}

} // namespace rtr
