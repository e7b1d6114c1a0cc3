// Property tests of the quaternion operations (note §4.3) over kCases random inputs (fixed seed): GLM's
// operations we use checked against the note's formulas, and ours against their defining properties.
// Tolerances are absolute on unit-sized values (float): 2e-6 for one product, 1e-5 for short chains.
#include "core/quaternion.h"
#include "core/transform.h"
#include "math_test_support.h"

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

using namespace mathtest;

namespace {

glm::vec3 vecPart(const glm::quat& q) {
  return glm::vec3(q.x, q.y, q.z);
}

glm::quat randomQuat(std::mt19937& rng, float scale) {
  return unitQuat(rng) * uniform(rng, 0.1f, scale);
}

// The rotation angle of a unit quaternion, in [0, pi] (q and -q give the same).
float rotationAngle(const glm::quat& q) {
  return 2.0f * std::atan2(glm::length(vecPart(q)), std::abs(q.w));
}

} // namespace

TEST(Quaternion, GlmProductConjugateNormInverseFollowTheNote) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const glm::quat q = randomQuat(rng, 3.0f), r = randomQuat(rng, 3.0f);
    const glm::vec3 qv = vecPart(q), rv = vecPart(r);
    // §4.3.1: q r = (q_v × r_v + r_w q_v + q_w r_v, q_w r_w - q_v·r_v).
    const glm::vec3 v = glm::cross(qv, rv) + r.w * qv + q.w * rv;
    const glm::quat want(q.w * r.w - glm::dot(qv, rv), v.x, v.y, v.z);
    EXPECT_LT(maxAbsDiff(q * r, want), 1e-5f);
    EXPECT_LT(maxAbsDiff(glm::conjugate(q * r), glm::conjugate(r) * glm::conjugate(q)), 1e-5f);
    EXPECT_NEAR(glm::length(q * r), glm::length(q) * glm::length(r), 1e-5f);
    EXPECT_NEAR(glm::length(q), std::sqrt(glm::dot(q, q)), 1e-6f); // n(q) = sqrt(q q*)
    EXPECT_NEAR((q * glm::conjugate(q)).w, glm::dot(q, q), 1e-5f);
    EXPECT_LT(maxAbsDiff(q * glm::inverse(q), glm::quat(1, 0, 0, 0)), 1e-5f);
    EXPECT_LT(maxAbsDiff(glm::inverse(q), glm::conjugate(q) / glm::dot(q, q)), 1e-5f);
  }
  // i² = j² = k² = -1, ij = k, jk = i, ki = j.
  const glm::quat I(0, 1, 0, 0), J(0, 0, 1, 0), K(0, 0, 0, 1);
  EXPECT_EQ(I * I, glm::quat(-1, 0, 0, 0));
  EXPECT_EQ(I * J, K);
  EXPECT_EQ(J * K, I);
  EXPECT_EQ(K * I, J);
  EXPECT_EQ(J * I, -K);
}

TEST(Quaternion, ExpLogPowOfUnitQuaternionsFollowTheNote) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const glm::vec3 u = unitVector(rng);
    const float phi = uniform(rng, 0.001f, kPi - 0.001f), t = uniform(rng, -2.0f, 2.0f);
    const glm::quat q(std::cos(phi), std::sin(phi) * u.x, std::sin(phi) * u.y, std::sin(phi) * u.z);
    // log q = phi u (with q_w = 0 for a unit q), exp(phi u) = q, q^t = (sin(phi t) u, cos(phi t)).
    const glm::quat l = rtr::qlog(q);
    EXPECT_NEAR(l.w, 0.0f, 1e-6f);
    EXPECT_LT(maxAbsDiff(vecPart(l), phi * u), 1e-5f) << "phi " << phi;
    EXPECT_LT(maxAbsDiff(rtr::qexp(glm::quat(0, phi * u.x, phi * u.y, phi * u.z)), q), 2e-6f);
    const glm::vec3 su = std::sin(phi * t) * u;
    EXPECT_LT(maxAbsDiff(rtr::qpow(q, t), glm::quat(std::cos(phi * t), su.x, su.y, su.z)), 1e-5f)
        << "phi " << phi;
    // q¹ = q for every q, including q_w < -cos(1/2), where glm::pow loses the sign of q_w.
    EXPECT_LT(maxAbsDiff(rtr::qpow(q, 1.0f), q), 2e-6f) << "q_w " << q.w;
    const glm::quat h = rtr::qpow(q, 0.5f);
    EXPECT_LT(maxAbsDiff(h * h, q), 1e-5f);
  }
}

TEST(Quaternion, ExpOfAGeneralQuaternionKeepsTheScalarPart) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const float w = uniform(rng, -2.0f, 2.0f), a = uniform(rng, 0.0f, 3.0f);
    const glm::vec3 u = unitVector(rng) * a;
    const glm::quat q(w, u.x, u.y, u.z);
    const glm::quat e = rtr::qexp(q);
    // e^{w + v} = e^w e^v since the real part commutes: |e^q| = e^w, angle |v|.
    EXPECT_NEAR(glm::length(e), std::exp(w), 1e-5f * std::exp(w));
    EXPECT_NEAR(e.w / glm::length(e), std::cos(a), 2e-6f);
    // log undoes exp while |v| < pi (the principal branch).
    EXPECT_LT(maxAbsDiff(rtr::qlog(e), q), 2e-5f) << "w " << w << " |v| " << a;
    // Non-unit powers: n(q^t) = n(q)^t.
    const glm::quat r = randomQuat(rng, 3.0f);
    const float t = uniform(rng, -2.0f, 2.0f);
    EXPECT_NEAR(glm::length(rtr::qpow(r, t)), std::pow(glm::length(r), t),
                1e-5f * std::pow(glm::length(r), t));
  }
}

TEST(Quaternion, RotatePointIsQPQInverseForAnyMultipleOfQ) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const glm::vec3 u = unitVector(rng), p = vector(rng, 10.0f);
    const float phi = uniform(rng, -kPi, kPi);
    const glm::quat q = glm::angleAxis(2.0f * phi, u); // (sin(phi) u, cos(phi)): rotates by 2 phi
    EXPECT_LT(maxAbsDiff(glm::vec3(q.x, q.y, q.z), std::sin(phi) * u), 2e-6f);
    const glm::vec3 want(rtr::rotationAxisClosed(u, 2.0f * phi) * glm::vec4(p, 1));
    EXPECT_LT(maxAbsDiff(rtr::rotatePoint(q, p), want), 1e-4f);
    EXPECT_LT(maxAbsDiff(q * p, want), 1e-4f); // GLM's optimised rotation for unit q
    const float k = uniform(rng, 0.1f, 10.0f) * (i % 2 ? -1.0f : 1.0f);
    EXPECT_LT(maxAbsDiff(rtr::rotatePoint(q * k, p), want), 1e-4f) << "k " << k;
    // Concatenation (§4.3.2): r (q p q*) r* = (r q) p (r q)*.
    const glm::quat r = unitQuat(rng);
    EXPECT_LT(maxAbsDiff(rtr::rotatePoint(r, rtr::rotatePoint(q, p)), rtr::rotatePoint(r * q, p)), 1e-4f);
  }
}

TEST(Quaternion, MatrixRoundTripsAndBothSignsGiveOneMatrix) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < 2 * kCases; ++i) {
    glm::quat q = unitQuat(rng);
    // Half of the cases are near half turns (|q_w| < 1e-3), where the trace-based extraction breaks down.
    if (i % 2) {
      q.w *= 1e-3f;
      q = glm::normalize(q);
    }
    const glm::mat3 m = rtr::quatToMatrix(q);
    EXPECT_LT(maxAbsDiff(m, rtr::quatToMatrix(-q)), 1e-7f);
    EXPECT_LT(maxAbsDiff(m, glm::mat3_cast(q)), 2e-6f);
    EXPECT_LT(maxAbsDiff(m, rtr::quatToMatrix(q * uniform(rng, 0.1f, 10.0f))), 2e-6f); // s = 2/n(q)²
    EXPECT_LT(maxAbsDiff(glm::transpose(m) * m, glm::mat3(1.0f)), 2e-6f);
    EXPECT_NEAR(glm::determinant(m), 1.0f, 2e-6f);
    const glm::quat back = rtr::quatFromMatrix(m);
    EXPECT_LT(signlessDiff(back, q), 2e-6f) << "q_w " << q.w;
    EXPECT_NEAR(glm::length(back), 1.0f, 1e-6f);
  }
}

TEST(Quaternion, ArcAngleIsHalfTheRelativeRotationAngle) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const glm::quat q = unitQuat(rng);
    const float phi = i % 2 ? uniform(rng, 0.0f, kPi) : uniform(rng, 0.0f, 1e-3f); // small ones too
    const glm::quat r = glm::angleAxis(phi, unitVector(rng)) * q;
    EXPECT_NEAR(rtr::arcAngle(q, r), 0.5f * phi, 2e-6f);
    EXPECT_NEAR(rtr::arcAngle(q, -r), 0.5f * phi, 2e-6f);
  }
}

TEST(Quaternion, SlerpHitsEndpointsStaysUnitAndMovesAtConstantSpeed) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const glm::quat q = unitQuat(rng);
    // Relative rotation angles over the whole range, a tenth of them near parallel.
    const float angle = i % 10 == 0 ? uniform(rng, 1e-5f, 2e-3f) : uniform(rng, 0.0f, kPi);
    glm::quat r = glm::angleAxis(angle, unitVector(rng)) * q;
    if (i % 3 == 0) r = -r;                // the far sign: slerp must still take the short arc
    const float phi = rtr::arcAngle(q, r); // = angle / 2
    EXPECT_LT(maxAbsDiff(rtr::slerp(q, r, 0.0f), q), 2e-6f);
    EXPECT_LT(signlessDiff(rtr::slerp(q, r, 1.0f), r), 2e-6f);
    constexpr int kSteps = 8;
    glm::quat previous = q;
    for (int k = 1; k <= kSteps; ++k) {
      const float t = float(k) / kSteps;
      const glm::quat s = rtr::slerp(q, r, t);
      EXPECT_NEAR(glm::length(s), 1.0f, 1e-6f);
      // Constant angular speed along the shorter arc: angle(q, s(t)) = t phi, equal steps.
      EXPECT_NEAR(rtr::arcAngle(q, s), t * phi, 2e-6f) << "phi " << phi << " t " << t;
      EXPECT_NEAR(rtr::arcAngle(previous, s), phi / kSteps, 2e-6f) << "phi " << phi << " t " << t;
      EXPECT_GE(glm::dot(previous, s), 0.0f); // no jump to the other sign
      previous = s;
    }
  }
  // Equal inputs, and a small t on a tiny arc, give back (nearly) q.
  const glm::quat q = glm::angleAxis(0.7f, glm::vec3(0, 1, 0));
  EXPECT_LT(maxAbsDiff(rtr::slerp(q, q, 0.3f), q), 1e-7f);
}

TEST(Quaternion, FromToMapsSToTByTheSmallestRotation) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < 3 * kCases; ++i) {
    const glm::vec3 s = unitVector(rng) * uniform(rng, 0.1f, 10.0f);
    glm::vec3 t;
    if (i % 3 == 0) {
      t = unitVector(rng) * uniform(rng, 0.1f, 10.0f);
    } else {
      // Nearly opposite: t = -s turned by an angle between 1e-6 and 1e-2 rad (log-uniform).
      const float eps = std::pow(10.0f, uniform(rng, -6.0f, -2.0f));
      const glm::vec3 axis =
          rtr::axisBasis(s).s * std::cos(float(i)) + rtr::axisBasis(s).t * std::sin(float(i));
      t = -(glm::angleAxis(eps, axis) * s);
    }
    const glm::vec3 sn = glm::normalize(s), tn = glm::normalize(t);
    const glm::quat q = rtr::fromTo(s, t);
    EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f);
    EXPECT_LT(maxAbsDiff(rtr::rotatePoint(q, sn), tn), 2e-6f) << "s·t " << glm::dot(sn, tn);
    // The smallest rotation: its angle is the angle between s and t, its axis ⟂ both.
    const float between = std::atan2(glm::length(glm::cross(sn, tn)), glm::dot(sn, tn));
    EXPECT_NEAR(rotationAngle(q), between, 2e-6f) << "s·t " << glm::dot(sn, tn);
    EXPECT_NEAR(glm::dot(vecPart(q), sn), 0.0f, 2e-6f);
    EXPECT_NEAR(glm::dot(vecPart(q), tn), 0.0f, 2e-6f);
    // The matrix form of §4.3.2 maps s to t too and is a rotation.
    const glm::mat3 m = rtr::fromToMatrix(s, t);
    EXPECT_LT(maxAbsDiff(m * sn, tn), 2e-6f);
    EXPECT_LT(maxAbsDiff(glm::transpose(m) * m, glm::mat3(1.0f)), 2e-6f);
    // It is the same rotation as q where that is well conditioned. Near t = -s the smallest rotation's axis
    // moves by ~1e-7/|s × t| under a last-bit change of s or t (fromToMatrix normalises separately), so
    // there only the mapping above is comparable.
    if (i % 3 == 0) {
      EXPECT_LT(maxAbsDiff(m, rtr::quatToMatrix(q)), 2e-6f);
    }
  }
}

TEST(Quaternion, FromToHandlesEqualOppositeAndZeroVectors) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const glm::vec3 s = unitVector(rng);
    EXPECT_LT(maxAbsDiff(rtr::fromTo(s, 2.0f * s), glm::quat(1, 0, 0, 0)), 1e-6f);
    // Antiparallel: a half turn about an axis ⟂ s.
    const glm::quat q = rtr::fromTo(s, -s);
    EXPECT_NEAR(q.w, 0.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(vecPart(q), s), 0.0f, 1e-6f);
    EXPECT_LT(maxAbsDiff(rtr::rotatePoint(q, s), -s), 2e-6f);
    EXPECT_LT(maxAbsDiff(rtr::fromToMatrix(s, -s) * s, -s), 2e-6f);
  }
  EXPECT_EQ(rtr::fromTo(glm::vec3(0), glm::vec3(1, 0, 0)), glm::quat(1, 0, 0, 0));
  EXPECT_EQ(rtr::fromToMatrix(glm::vec3(1, 0, 0), glm::vec3(0)), glm::mat3(1.0f));
}
