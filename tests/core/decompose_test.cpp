// Property tests of the affine decomposition M = T·R·H·S (core/decompose.h), kCases random matrices each
// (fixed seed). Tolerance: 1e-5 relative to the largest entry of M.
#include "core/decompose.h"
#include "core/transform.h"
#include "math_test_support.h"

#include <gtest/gtest.h>
#include <limits>

using namespace mathtest;

namespace {

float largestEntry(const glm::mat4& m) {
  return maxAbsDiff(m, glm::mat4(0.0f));
}

glm::vec3 randomScale(std::mt19937& rng) {
  return glm::vec3(uniform(rng, 0.1f, 10.0f), uniform(rng, 0.1f, 10.0f), uniform(rng, 0.1f, 10.0f));
}

} // namespace

TEST(Decompose, RecomposesAndRecoversTheFactors) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    rtr::Decomposition want;
    want.translation = vector(rng, 100.0f);
    want.rotation = unitQuat(rng);
    want.shear = vector(rng, 1.0f);
    want.scale = randomScale(rng);
    const glm::mat4 m = rtr::recompose(want);
    EXPECT_EQ(m, rtr::translation(want.translation) * glm::mat4_cast(want.rotation) *
                     rtr::shearMatrix(want.shear) * rtr::scaling(want.scale));
    const rtr::Result<rtr::Decomposition> got = rtr::decompose(m);
    ASSERT_TRUE(got.ok()) << got.error().message;
    const float tol = 1e-5f * largestEntry(m);
    EXPECT_LT(maxAbsDiff(rtr::recompose(*got), m), tol);
    // Positive scales: the factorisation is unique, so every factor comes back (rotation up to sign).
    EXPECT_LT(maxAbsDiff(got->translation, want.translation), tol);
    EXPECT_LT(signlessDiff(got->rotation, want.rotation), 1e-4f);
    EXPECT_LT(maxAbsDiff(got->scale, want.scale), 1e-4f * 10);
    EXPECT_LT(maxAbsDiff(got->shear, want.shear), 1e-4f);
  }
}

TEST(Decompose, GltfStyleTrsHasNoShear) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const glm::vec3 t = vector(rng, 10.0f), s = randomScale(rng);
    const glm::quat q = unitQuat(rng);
    const rtr::Result<rtr::Decomposition> d = rtr::decompose(rtr::trs(t, q, s));
    ASSERT_TRUE(d.ok());
    EXPECT_LT(maxAbsDiff(d->shear, glm::vec3(0)), 1e-5f * 100); // s ratios up to 100
    EXPECT_LT(maxAbsDiff(d->scale, s), 1e-5f * 10);
    EXPECT_LT(signlessDiff(d->rotation, q), 1e-5f);
  }
}

TEST(Decompose, MirrorsBecomeANegativeZScaleWithAProperRotation) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    glm::vec3 s = randomScale(rng);
    s[i % 3] = -s[i % 3]; // one negative factor on any axis: a reflection
    const glm::mat4 m = rtr::concat(rtr::translation(vector(rng, 10)), glm::mat4_cast(unitQuat(rng)),
                                    rtr::shearMatrix(vector(rng, 1.0f)), rtr::scaling(s));
    const rtr::Result<rtr::Decomposition> d = rtr::decompose(m);
    ASSERT_TRUE(d.ok());
    EXPECT_GT(d->scale.x, 0.0f);
    EXPECT_GT(d->scale.y, 0.0f);
    EXPECT_LT(d->scale.z, 0.0f);
    EXPECT_NEAR(glm::determinant(glm::mat3_cast(d->rotation)), 1.0f, 1e-5f);
    EXPECT_LT(maxAbsDiff(rtr::recompose(*d), m), 1e-5f * largestEntry(m));
  }
}

TEST(Decompose, ShearMatrixIsTheProductOfTheNotesShears) {
  std::mt19937 rng(kSeed);
  using rtr::Axis;
  for (int i = 0; i < kCases; ++i) {
    const glm::vec3 h = vector(rng, 2.0f); // (xy, xz, yz)
    const glm::mat4 product = rtr::shear(Axis::Y, Axis::Z, h.z) * rtr::shear(Axis::X, Axis::Y, h.x) *
                              rtr::shear(Axis::X, Axis::Z, h.y);
    EXPECT_LT(maxAbsDiff(rtr::shearMatrix(h), product), 1e-6f);
  }
}

TEST(Decompose, RejectsProjectiveSingularAndNonFiniteMatrices) {
  const auto fails = [](const glm::mat4& m, const char* what) {
    const rtr::Result<rtr::Decomposition> d = rtr::decompose(m);
    ASSERT_FALSE(d.ok()) << what;
    EXPECT_EQ(d.error().message.rfind("decompose: ", 0), 0u) << d.error().message;
    EXPECT_EQ(d.error().message.find('\n'), std::string::npos);
  };
  glm::mat4 projective(1.0f);
  projective[2][3] = -1.0f;
  fails(projective, "projective");
  fails(rtr::scaling(glm::vec3(1, 0, 1)), "zero y scale");
  fails(rtr::scaling(glm::vec3(0, 1, 1)), "zero x scale");
  glm::mat4 flat(1.0f);
  flat[2] = glm::vec4(1, 1, 0, 0); // z axis in the x-y plane
  fails(flat, "flattened");
  glm::mat4 nan(1.0f);
  nan[1][1] = std::numeric_limits<float>::quiet_NaN();
  fails(nan, "NaN");
}
