// Property tests of dual quaternions for rigid transforms and skinning (core/dual_quaternion.h, note §4.4,
// Kavan et al. 2007), kCases random transforms each (fixed seed). Points and translations are within
// ±10, so positions are compared to 1e-4 (1e-5 relative); unit-sized values to 2e-6.
#define GLM_ENABLE_EXPERIMENTAL // only for glm::dualquat, the cross-check of the convention
#include "core/dual_quaternion.h"
#include "core/transform.h"
#include "math_test_support.h"

#include <glm/gtx/dual_quaternion.hpp>
#include <gtest/gtest.h>
#include <vector>

using namespace mathtest;

namespace {

rtr::DualQuat randomRigid(std::mt19937& rng) {
  return rtr::dualQuatFrom(unitQuat(rng), vector(rng, 10.0f));
}

void expectUnit(const rtr::DualQuat& d) {
  EXPECT_NEAR(glm::length(d.real), 1.0f, 2e-6f);
  EXPECT_NEAR(glm::dot(d.real, d.dual), 0.0f, 1e-5f);
}

} // namespace

TEST(DualQuaternion, TransformsRandomPointsLikeTheRigidMatrix) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const glm::quat q = unitQuat(rng);
    const glm::vec3 t = vector(rng, 10.0f);
    const rtr::DualQuat d = rtr::dualQuatFrom(q, t);
    expectUnit(d);
    const glm::mat4 m = rtr::translation(t) * glm::mat4_cast(q);
    EXPECT_LT(maxAbsDiff(rtr::dualQuatToMatrix(d), m), 1e-5f * 10);
    EXPECT_LT(maxAbsDiff(rtr::dualQuatTranslation(d), t), 1e-5f * 10);
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 p = vector(rng, 10.0f);
      EXPECT_LT(maxAbsDiff(rtr::transformPoint(d, p), glm::vec3(m * glm::vec4(p, 1))), 1e-4f);
      EXPECT_LT(maxAbsDiff(rtr::transformVector(d, p), glm::vec3(m * glm::vec4(p, 0))), 1e-4f);
    }
    // -q̂ is the same transform.
    const rtr::DualQuat neg{-d.real, -d.dual};
    EXPECT_LT(maxAbsDiff(rtr::dualQuatToMatrix(neg), m), 1e-5f * 10);
  }
}

TEST(DualQuaternion, SameConventionAsGlmDualquat) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const glm::quat q = unitQuat(rng);
    const glm::vec3 t = vector(rng, 10.0f);
    const rtr::DualQuat ours = rtr::dualQuatFrom(q, t);
    const glm::dualquat theirs(q, t);
    EXPECT_LT(maxAbsDiff(ours.real, theirs.real), 1e-6f); // ours normalises q (last bit)
    EXPECT_LT(maxAbsDiff(ours.dual, theirs.dual), 1e-5f);
  }
}

TEST(DualQuaternion, FromMatrixKeepsTheRigidPartAndComposesLikeMatrices) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const rtr::DualQuat a = randomRigid(rng), b = randomRigid(rng);
    const glm::mat4 ma = rtr::dualQuatToMatrix(a), mb = rtr::dualQuatToMatrix(b);
    EXPECT_LT(maxAbsDiff(rtr::dualQuatToMatrix(rtr::dualQuatFromMatrix(ma)), ma), 1e-5f * 10);
    EXPECT_LT(maxAbsDiff(rtr::dualQuatToMatrix(a * b), ma * mb), 1e-4f);
    // A scaled matrix: scale is dropped, the rotation and translation stay.
    const glm::mat4 scaled = ma * rtr::scaling(glm::vec3(uniform(rng, 0.5f, 2), uniform(rng, 0.5f, 2), 1.5f));
    EXPECT_LT(maxAbsDiff(rtr::dualQuatToMatrix(rtr::dualQuatFromMatrix(scaled)), ma), 1e-4f);
  }
}

TEST(DualQuaternion, NormalizeGivesAUnitDualQuaternionOfTheSameTransform) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const rtr::DualQuat d = randomRigid(rng);
    // Scale it and break the q_r·q_d = 0 constraint along q_r, as a weighted sum does.
    const float k = uniform(rng, 0.2f, 5.0f), drift = uniform(rng, -1.0f, 1.0f);
    const rtr::DualQuat off{d.real * k, d.dual * k + d.real * drift};
    const rtr::DualQuat n = rtr::normalize(off);
    expectUnit(n);
    EXPECT_LT(maxAbsDiff(rtr::dualQuatToMatrix(n), rtr::dualQuatToMatrix(d)), 1e-4f);
  }
  EXPECT_EQ(
      rtr::dualQuatToMatrix(rtr::normalize(rtr::DualQuat{glm::quat(0, 0, 0, 0), glm::quat(0, 1, 0, 0)})),
      glm::mat4(1.0f));
}

TEST(DualQuaternion, BlendIsSignAlignedUnitAndExactForEqualTransforms) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    std::vector<rtr::DualQuat> ds;
    std::vector<float> ws;
    for (int k = 0; k < 4; ++k) {
      rtr::DualQuat d = randomRigid(rng);
      if (k % 2) d = {-d.real, -d.dual}; // either sign: blend must align them
      ds.push_back(d);
      ws.push_back(uniform(rng, 0.0f, 1.0f));
    }
    const rtr::DualQuat b = rtr::blend(ds, ws);
    expectUnit(b);
    EXPECT_GE(glm::dot(b.real, ds[0].real), 0.0f); // in the first joint's half of the sphere
    // Any weights on copies of one transform (with either sign) give that transform.
    const std::vector<rtr::DualQuat> same = {ds[0], {-ds[0].real, -ds[0].dual}, ds[0]};
    EXPECT_LT(maxAbsDiff(rtr::dualQuatToMatrix(rtr::blend(same, std::vector<float>{0.2f, 0.5f, 0.3f})),
                         rtr::dualQuatToMatrix(ds[0])),
              1e-4f);
    // A single weight picks its transform.
    EXPECT_LT(maxAbsDiff(rtr::dualQuatToMatrix(rtr::blend(ds, std::vector<float>{0, 0, 1, 0})),
                         rtr::dualQuatToMatrix(ds[2])),
              1e-4f);
  }
}

// The property that makes DQS worth it (§4.4): blending two joint transforms is again rigid, so a twisted
// joint keeps its volume; linear blending of the matrices shrinks it (the candy-wrapper collapse).
TEST(DualQuaternion, BlendingATwistStaysRigidWhereLinearBlendCollapses) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const glm::vec3 axis = unitVector(rng);
    const float twist = uniform(rng, 0.0f, 0.99f * kPi);
    const rtr::DualQuat a = rtr::dualQuatFrom(glm::quat(1, 0, 0, 0), glm::vec3(0));
    const rtr::DualQuat b = rtr::dualQuatFrom(glm::angleAxis(twist, axis), glm::vec3(0));
    const glm::vec3 p = glm::normalize(glm::cross(axis, unitVector(rng))); // a skin point ⟂ the bone
    const rtr::DualQuat dqs = rtr::blend(std::vector<rtr::DualQuat>{a, b}, std::vector<float>{0.5f, 0.5f});
    const glm::vec3 moved = rtr::transformPoint(dqs, p);
    EXPECT_NEAR(glm::length(moved), 1.0f, 2e-6f);                                   // no shrinking
    EXPECT_NEAR(glm::dot(moved, glm::angleAxis(twist / 2, axis) * p), 1.0f, 1e-5f); // half the twist
    const glm::vec3 lbs = 0.5f * (p + glm::angleAxis(twist, axis) * p);
    EXPECT_NEAR(glm::length(lbs), std::cos(twist / 2), 1e-5f); // linear blend: shrinks to cos(twist/2)
  }
}
