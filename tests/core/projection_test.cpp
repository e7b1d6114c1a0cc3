// Vulkan projections against the canonical view volume and the written-out formulas.
// Vulkan's canonical volume: x, y in [-1, 1] with y DOWN, z in [0, 1]; near -> 0, far -> 1.
#include "core/projection.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace {

constexpr float kTol = 1e-5f;

glm::vec3 toNdc(const glm::mat4& m, const glm::vec3& p) {
  const glm::vec4 c = m * glm::vec4(p, 1.0f);
  return glm::vec3(c) / c.w;
}

void expectNear(const glm::vec3& got, const glm::vec3& want, const char* what) {
  EXPECT_NEAR(got.x, want.x, kTol) << what;
  EXPECT_NEAR(got.y, want.y, kTol) << what;
  EXPECT_NEAR(got.z, want.z, kTol) << what;
}

void expectMatEq(const glm::mat4& a, const glm::mat4& b) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], 1e-6f) << "column " << c << " row " << r;
}

} // namespace

TEST(Projection, PerspectiveMapsFrustumCornersToCanonicalCorners) {
  const float yfov = glm::radians(60.0f), aspect = 1.5f, n = 0.5f, f = 20.0f;
  const glm::mat4 m = rtr::perspectiveVk(yfov, aspect, n, f);
  for (float depth : {n, f})
    for (float sx : {-1.0f, 1.0f})
      for (float sy : {-1.0f, 1.0f}) {
        // View-space corner: half height = depth * tan(yfov/2), half width = aspect * that, at z = -depth.
        const float hh = depth * std::tan(yfov / 2);
        const glm::vec3 corner(sx * hh * aspect, sy * hh, -depth);
        // View +y (top) lands on clip y = -1 (Vulkan's top row): y is flipped.
        expectNear(toNdc(m, corner), glm::vec3(sx, -sy, depth == n ? 0.0f : 1.0f), "corner");
      }
  // Points in front of the eye have w = distance along -Z.
  EXPECT_NEAR((m * glm::vec4(0, 0, -3, 1)).w, 3.0f, kTol);
}

TEST(Projection, PerspectiveEntriesMatchTheVulkanFormula) {
  const float yfov = 1.1f, aspect = 0.75f, n = 0.1f, f = 100.0f;
  const float g = 1.0f / std::tan(yfov / 2);
  glm::mat4 want(0.0f); // written as m[column][row]
  want[0][0] = g / aspect;
  want[1][1] = -g;
  want[2][2] = f / (n - f);
  want[3][2] = n * f / (n - f);
  want[2][3] = -1.0f;
  expectMatEq(rtr::perspectiveVk(yfov, aspect, n, f), want);

  glm::mat4 glmZo = glm::perspectiveRH_ZO(yfov, aspect, n, f);
  glmZo[1][1] = -glmZo[1][1]; // GLM's clip y points up
  expectMatEq(rtr::perspectiveVk(yfov, aspect, n, f), glmZo);
}

TEST(Projection, PerspectiveDepthIsMonotonic) {
  const glm::mat4 m = rtr::perspectiveVk(1.0f, 1.0f, 1.0f, 10.0f);
  float previous = -1.0f;
  for (float d = 1.0f; d <= 10.0f; d += 0.5f) {
    const float z = toNdc(m, glm::vec3(0, 0, -d)).z;
    EXPECT_GT(z, previous) << "distance " << d;
    previous = z;
  }
}

TEST(Projection, OrthographicMapsBoxCornersToCanonicalCorners) {
  const float l = -3, r = 5, b = -1, t = 2, n = 1, f = 9;
  const glm::mat4 m = rtr::orthographicVk(l, r, b, t, n, f);
  for (float z : {-n, -f})
    for (float x : {l, r})
      for (float y : {b, t}) {
        const glm::vec3 want(x == l ? -1.0f : 1.0f, y == t ? -1.0f : 1.0f, z == -n ? 0.0f : 1.0f);
        expectNear(toNdc(m, glm::vec3(x, y, z)), want, "corner");
      }
  EXPECT_EQ((m * glm::vec4(1, 1, -4, 1)).w, 1.0f);
}

TEST(Projection, OrthographicEntriesMatchTheFormulaAndGlm) {
  const float l = -2, r = 4, b = -3, t = 1, n = 0.5f, f = 50;
  glm::mat4 want(1.0f);
  want[0][0] = 2 / (r - l);
  want[3][0] = -(r + l) / (r - l);
  want[1][1] = -2 / (t - b);
  want[3][1] = (t + b) / (t - b);
  want[2][2] = -1 / (f - n);
  want[3][2] = -n / (f - n);
  expectMatEq(rtr::orthographicVk(l, r, b, t, n, f), want);

  glm::mat4 glmZo = glm::orthoRH_ZO(l, r, b, t, n, f);
  glmZo[1][1] = -glmZo[1][1]; // negate GLM's whole y row
  glmZo[3][1] = -glmZo[3][1];
  expectMatEq(rtr::orthographicVk(l, r, b, t, n, f), glmZo);
}

TEST(Projection, LookAtIsRigidAndLooksDownMinusZ) {
  const glm::vec3 eye(1, 2, 5), center(1, 2, 0);
  const glm::mat4 v = rtr::lookAt(eye, center, glm::vec3(0, 1, 0));
  expectNear(glm::vec3(v * glm::vec4(center, 1)), glm::vec3(0, 0, -5), "target on -Z");
  expectNear(glm::vec3(v * glm::vec4(eye, 1)), glm::vec3(0), "eye at origin");
  expectNear(glm::vec3(v * glm::vec4(1, 3, 0, 1)), glm::vec3(0, 1, -5), "world up stays up");
}

TEST(Projection, LookAtStraightDownOrAtItselfStaysFinite) {
  for (const glm::mat4& v : {rtr::lookAt(glm::vec3(0, 5, 0), glm::vec3(0), glm::vec3(0, 1, 0)),
                             rtr::lookAt(glm::vec3(1), glm::vec3(1), glm::vec3(0, 1, 0))}) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(v[c][r]));
    // Still a rotation: the upper 3x3 has determinant 1.
    EXPECT_NEAR(glm::determinant(glm::mat3(v)), 1.0f, 1e-5f);
  }
  // Looking straight down: the target is still straight ahead.
  const glm::mat4 down = rtr::lookAt(glm::vec3(0, 5, 0), glm::vec3(0), glm::vec3(0, 1, 0));
  expectNear(glm::vec3(down * glm::vec4(0, 0, 0, 1)), glm::vec3(0, 0, -5), "target ahead");
}
