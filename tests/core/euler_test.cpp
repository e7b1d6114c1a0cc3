// Property tests of the Euler transform E(h, p, r) = Rz(r)·Rx(p)·Ry(h) and its extraction (note §4.2.1–2,
// corrected in DESIGN.md), kCases random angle triples each (fixed seed). Tolerances: 2e-6 on matrix
// entries (unit sized), angles to 1e-5 rad away from the lock.
#define GLM_ENABLE_EXPERIMENTAL // only for glm::eulerAngleZXY, the cross-check of the product order
#include "core/euler.h"
#include "core/transform.h"
#include "math_test_support.h"

#include <glm/gtx/euler_angles.hpp>
#include <gtest/gtest.h>

using namespace mathtest;

namespace {

rtr::EulerAngles randomAngles(std::mt19937& rng, float maxPitch) {
  return {uniform(rng, -kPi, kPi), uniform(rng, -maxPitch, maxPitch), uniform(rng, -kPi, kPi)};
}

} // namespace

TEST(Euler, MatrixIsRzRxRyAndMatchesTheNotesEntries) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const rtr::EulerAngles e = randomAngles(rng, kPi / 2);
    const glm::mat4 f = rtr::eulerToMatrix(e);
    const glm::mat4 want = rtr::rotationZ(e.roll) * rtr::rotationX(e.pitch) * rtr::rotationY(e.head);
    EXPECT_EQ(f, want);
    EXPECT_LT(maxAbsDiff(f, glm::eulerAngleZXY(e.roll, e.pitch, e.head)), 2e-6f);
    // The entries printed in §4.2.2 (f_rc = f[c][r]).
    const float ch = std::cos(e.head), sh = std::sin(e.head), cp = std::cos(e.pitch), sp = std::sin(e.pitch);
    const float cr = std::cos(e.roll), sr = std::sin(e.roll);
    EXPECT_NEAR(f[0][0], cr * ch - sr * sp * sh, 2e-6f);
    EXPECT_NEAR(f[1][0], -sr * cp, 2e-6f);
    EXPECT_NEAR(f[2][0], cr * sh + sr * sp * ch, 2e-6f);
    EXPECT_NEAR(f[0][1], sr * ch + cr * sp * sh, 2e-6f);
    EXPECT_NEAR(f[1][1], cr * cp, 2e-6f);
    EXPECT_NEAR(f[2][1], sr * sh - cr * sp * ch, 2e-6f);
    EXPECT_NEAR(f[0][2], -cp * sh, 2e-6f);
    EXPECT_NEAR(f[1][2], sp, 2e-6f);
    EXPECT_NEAR(f[2][2], cp * ch, 2e-6f);
  }
}

TEST(Euler, BuildExtractBuildIsIdentityAwayFromGimbalLock) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    // |p| <= pi/2 - 0.05, so cos p >= 0.05: the angles are then determined to ~1e-7/0.05.
    const rtr::EulerAngles e = randomAngles(rng, kPi / 2 - 0.05f);
    const glm::mat3 f(rtr::eulerToMatrix(e));
    const rtr::EulerExtraction x = rtr::matrixToEuler(f);
    EXPECT_FALSE(x.gimbalLock);
    EXPECT_NEAR(wrapAngle(x.angles.head - e.head), 0.0f, 1e-5f);
    EXPECT_NEAR(x.angles.pitch, e.pitch, 1e-5f);
    EXPECT_NEAR(wrapAngle(x.angles.roll - e.roll), 0.0f, 1e-5f);
    EXPECT_LT(maxAbsDiff(glm::mat3(rtr::eulerToMatrix(x.angles)), f), 2e-6f);
    // They are the note's formulas: h = atan2(-f20, f22), p = asin(f21), r = atan2(-f01, f11).
    EXPECT_NEAR(x.angles.head, std::atan2(-f[0][2], f[2][2]), 1e-5f);
    EXPECT_NEAR(x.angles.pitch, std::asin(f[1][2]), 1e-4f); // asin itself is the less accurate one
    EXPECT_NEAR(wrapAngle(x.angles.roll - std::atan2(-f[1][0], f[1][1])), 0.0f, 1e-5f);
  }
}

TEST(Euler, GimbalLockSetsHeadToZeroAndStillReproducesTheMatrix) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    rtr::EulerAngles e = randomAngles(rng, 0.0f);
    const float sign = i % 2 ? 1.0f : -1.0f;
    e.pitch = sign * kPi / 2;
    const glm::mat3 f(rtr::eulerToMatrix(e));
    const rtr::EulerExtraction x = rtr::matrixToEuler(f);
    EXPECT_TRUE(x.gimbalLock);
    EXPECT_EQ(x.angles.head, 0.0f);
    EXPECT_NEAR(x.angles.pitch, sign * kPi / 2, 1e-5f);
    // Only r + h (p = pi/2) or r - h (p = -pi/2) survives (§4.2.1).
    EXPECT_NEAR(wrapAngle(x.angles.roll - (e.roll + sign * e.head)), 0.0f, 1e-5f);
    EXPECT_LT(maxAbsDiff(glm::mat3(rtr::eulerToMatrix(x.angles)), f), 2e-6f);
  }
  // The lost degree of freedom: at p = pi/2 the matrix depends on r + h alone.
  EXPECT_LT(maxAbsDiff(rtr::eulerToMatrix({0.4f, kPi / 2, 0.3f}), rtr::eulerToMatrix({0.0f, kPi / 2, 0.7f})),
            2e-6f);
}

TEST(Euler, NearGimbalLockTheMatrixIsStillReproduced) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    rtr::EulerAngles e = randomAngles(rng, 0.0f);
    // cos p between 1e-7 and 1e-2 (log-uniform): on both sides of the lock threshold.
    const float delta = std::pow(10.0f, uniform(rng, -7.0f, -2.0f));
    e.pitch = (i % 2 ? 1.0f : -1.0f) * (kPi / 2 - delta);
    const glm::mat3 f(rtr::eulerToMatrix(e));
    const rtr::EulerExtraction x = rtr::matrixToEuler(f);
    EXPECT_LT(maxAbsDiff(glm::mat3(rtr::eulerToMatrix(x.angles)), f), 2e-6f) << "cos p ~ " << delta;
  }
}
