// The OpenGL / DirectX / Vulkan projections, infinite far and reversed Z (core/projection.h, note §4.6),
// over kCases random view volumes each (fixed seed): frustum corners land on the canonical volume's
// corners of each convention, entries match the written formulas, the conventions are related by the
// flips they differ by, and reversed Z keeps distinct depths where standard Z cannot.
// Tolerance: 1e-4 on NDC coordinates (float, far/near up to 100).
#include "core/projection.h"
#include "core/transform.h"
#include "math_test_support.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <set>

using namespace mathtest;

namespace {

constexpr float kNdcTol = 1e-4f;

enum class Convention { GL, DX, Vk };

struct Volume {
  float l, r, b, t, n, f; // near-plane rectangle (frustum) or box (ortho), view y up
};

Volume randomVolume(std::mt19937& rng) {
  Volume v;
  v.n = uniform(rng, 0.05f, 5.0f);
  v.f = v.n * uniform(rng, 2.0f, 100.0f);
  v.l = uniform(rng, -3.0f, 1.0f);
  v.r = v.l + uniform(rng, 0.1f, 4.0f);
  v.b = uniform(rng, -3.0f, 1.0f);
  v.t = v.b + uniform(rng, 0.1f, 4.0f);
  return v;
}

glm::vec3 ndc(const glm::mat4& m, const glm::vec3& p) {
  const glm::vec4 c = m * glm::vec4(p, 1.0f);
  return glm::vec3(c) / c.w;
}

// The view-space point at depth d in front of the eye: z = -d for the right-handed GL/Vulkan views, +d
// for DirectX's left-handed one.
glm::vec3 viewPoint(Convention c, float x, float y, float d) {
  return {x, y, c == Convention::DX ? d : -d};
}

// Where the canonical volume puts the corner (sx, sy) in {-1, 1} (left/right, bottom/top in view space)
// at the near (or far) end.
glm::vec3 canonicalCorner(Convention c, float sx, float sy, bool nearEnd) {
  const float y = c == Convention::Vk ? -sy : sy; // Vulkan's clip y points down
  const float z = nearEnd ? (c == Convention::GL ? -1.0f : 0.0f) : 1.0f;
  return {sx, y, z};
}

glm::mat4 frustumFor(Convention c, const Volume& v) {
  switch (c) {
  case Convention::GL:
    return rtr::frustumGL(v.l, v.r, v.b, v.t, v.n, v.f);
  case Convention::DX:
    return rtr::frustumDX(v.l, v.r, v.b, v.t, v.n, v.f);
  case Convention::Vk:
    return rtr::frustumVk(v.l, v.r, v.b, v.t, v.n, v.f);
  }
  return glm::mat4(1.0f);
}

glm::mat4 orthoFor(Convention c, const Volume& v) {
  switch (c) {
  case Convention::GL:
    return rtr::orthographicGL(v.l, v.r, v.b, v.t, v.n, v.f);
  case Convention::DX:
    return rtr::orthographicDX(v.l, v.r, v.b, v.t, v.n, v.f);
  case Convention::Vk:
    return rtr::orthographicVk(v.l, v.r, v.b, v.t, v.n, v.f);
  }
  return glm::mat4(1.0f);
}

glm::mat4 perspectiveFor(Convention c, float yfov, float aspect, float n, float f) {
  switch (c) {
  case Convention::GL:
    return rtr::perspectiveGL(yfov, aspect, n, f);
  case Convention::DX:
    return rtr::perspectiveDX(yfov, aspect, n, f);
  case Convention::Vk:
    return rtr::perspectiveVk(yfov, aspect, n, f);
  }
  return glm::mat4(1.0f);
}

const Convention kAll[] = {Convention::GL, Convention::DX, Convention::Vk};

} // namespace

TEST(ProjectionConventions, FrustumAndBoxCornersLandOnTheCanonicalCorners) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const Volume v = randomVolume(rng);
    for (Convention c : kAll) {
      const glm::mat4 persp = frustumFor(c, v), ortho = orthoFor(c, v);
      for (bool nearEnd : {true, false})
        for (float sx : {-1.0f, 1.0f})
          for (float sy : {-1.0f, 1.0f}) {
            const float x = sx < 0 ? v.l : v.r, y = sy < 0 ? v.b : v.t, d = nearEnd ? v.n : v.f;
            const glm::vec3 want = canonicalCorner(c, sx, sy, nearEnd);
            // The frustum's corner at depth d is the near-plane corner scaled by d/n.
            const glm::vec3 pc = viewPoint(c, x * d / v.n, y * d / v.n, d);
            EXPECT_LT(maxAbsDiff(ndc(persp, pc), want), kNdcTol) << "perspective, convention " << int(c);
            EXPECT_LT(maxAbsDiff(ndc(ortho, viewPoint(c, x, y, d)), want), kNdcTol) << "ortho " << int(c);
          }
      // In front of the eye, w_c is the distance d.
      EXPECT_NEAR((persp * glm::vec4(viewPoint(c, 0, 0, 2.5f), 1)).w, 2.5f, 1e-6f);
    }
  }
}

TEST(ProjectionConventions, FovFormsAreTheSymmetricFrustum) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const float yfov = uniform(rng, 0.1f, 3.0f), aspect = uniform(rng, 0.2f, 5.0f);
    const float n = uniform(rng, 0.05f, 5.0f), f = n * uniform(rng, 2.0f, 100.0f);
    const float top = n * std::tan(yfov / 2), right = top * aspect;
    const Volume v{-right, right, -top, top, n, f};
    for (Convention c : kAll) {
      const glm::mat4 a = perspectiveFor(c, yfov, aspect, n, f), b = frustumFor(c, v);
      EXPECT_LT(maxAbsDiff(a, b), 1e-5f * std::max(1.0f, std::abs(a[3][2]))) << "convention " << int(c);
    }
  }
}

TEST(ProjectionConventions, EntriesMatchTheCorrectedFormulas) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const Volume v = randomVolume(rng);
    const float l = v.l, r = v.r, b = v.b, t = v.t, n = v.n, f = v.f;
    // OpenGL (DESIGN.md's correction of §4.6.2), rows written as m[column][row].
    glm::mat4 gl(0.0f);
    gl[0][0] = 2 * n / (r - l);
    gl[2][0] = (r + l) / (r - l);
    gl[1][1] = 2 * n / (t - b);
    gl[2][1] = (t + b) / (t - b);
    gl[2][2] = -(f + n) / (f - n);
    gl[3][2] = -2 * f * n / (f - n);
    gl[2][3] = -1;
    const float tol = 1e-5f * std::max(1.0f, 2 * f * n / (f - n));
    EXPECT_LT(maxAbsDiff(rtr::frustumGL(l, r, b, t, n, f), gl), tol);
    // DirectX: left-handed, w_c = z, depth (f z - f n)/(f - n) / z in [0, 1].
    glm::mat4 dx(0.0f);
    dx[0][0] = 2 * n / (r - l);
    dx[2][0] = -(r + l) / (r - l);
    dx[1][1] = 2 * n / (t - b);
    dx[2][1] = -(t + b) / (t - b);
    dx[2][2] = f / (f - n);
    dx[3][2] = -f * n / (f - n);
    dx[2][3] = 1;
    EXPECT_LT(maxAbsDiff(rtr::frustumDX(l, r, b, t, n, f), dx), tol);
    // Orthographic, DirectX (§4.6.1's P_o[0,1] for a left-handed view): z_ndc = (z - n)/(f - n).
    glm::mat4 odx(1.0f);
    odx[0][0] = 2 / (r - l);
    odx[3][0] = -(r + l) / (r - l);
    odx[1][1] = 2 / (t - b);
    odx[3][1] = -(t + b) / (t - b);
    odx[2][2] = 1 / (f - n);
    odx[3][2] = -n / (f - n);
    EXPECT_LT(maxAbsDiff(rtr::orthographicDX(l, r, b, t, n, f), odx),
              1e-5f * std::max(1.0f, n / (f - n) * 4));
  }
}

// The conventions differ only by flips: DirectX = OpenGL's [0, 1]-depth matrix seen through the mirror
// S(1, 1, -1) (§4.6.1), Vulkan = that with clip y negated, OpenGL's depth = 2·z01 - w.
TEST(ProjectionConventions, ConventionsDifferByTheirFlips) {
  std::mt19937 rng(kSeed);
  const glm::mat4 mirrorZ = rtr::scaling(glm::vec3(1, 1, -1)), flipY = rtr::scaling(glm::vec3(1, -1, 1));
  glm::mat4 zeroOneToGl(1.0f); // z_gl = 2 z_c - w_c
  zeroOneToGl[2][2] = 2.0f;
  zeroOneToGl[3][2] = -1.0f;
  for (int i = 0; i < kCases; ++i) {
    const Volume v = randomVolume(rng);
    const float yfov = uniform(rng, 0.1f, 3.0f), aspect = uniform(rng, 0.2f, 5.0f);
    const glm::mat4 dxAsRightHanded = rtr::perspectiveDX(yfov, aspect, v.n, v.f) * mirrorZ;
    const float tol = 1e-5f * std::max(1.0f, v.n * 2);
    EXPECT_LT(maxAbsDiff(dxAsRightHanded, glm::perspectiveRH_ZO(yfov, aspect, v.n, v.f)), tol);
    EXPECT_LT(maxAbsDiff(flipY * dxAsRightHanded, rtr::perspectiveVk(yfov, aspect, v.n, v.f)), tol);
    EXPECT_LT(maxAbsDiff(zeroOneToGl * dxAsRightHanded, rtr::perspectiveGL(yfov, aspect, v.n, v.f)), tol);
    const glm::mat4 orthoDxRh = rtr::orthographicDX(v.l, v.r, v.b, v.t, v.n, v.f) * mirrorZ;
    EXPECT_LT(maxAbsDiff(flipY * orthoDxRh, rtr::orthographicVk(v.l, v.r, v.b, v.t, v.n, v.f)), tol);
    EXPECT_LT(maxAbsDiff(zeroOneToGl * orthoDxRh, rtr::orthographicGL(v.l, v.r, v.b, v.t, v.n, v.f)), tol);
  }
}

TEST(ProjectionConventions, ReversedZMapsNearToOneAndFarToZero) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const float yfov = uniform(rng, 0.1f, 3.0f), aspect = uniform(rng, 0.2f, 5.0f);
    const float n = uniform(rng, 0.05f, 5.0f), f = n * uniform(rng, 2.0f, 100.0f);
    const glm::mat4 vk = rtr::perspectiveVk(yfov, aspect, n, f),
                    vkRev = rtr::perspectiveReversedVk(yfov, aspect, n, f);
    const glm::mat4 dx = rtr::perspectiveDX(yfov, aspect, n, f),
                    dxRev = rtr::perspectiveReversedDX(yfov, aspect, n, f);
    EXPECT_NEAR(ndc(vkRev, glm::vec3(0, 0, -n)).z, 1.0f, kNdcTol);
    EXPECT_NEAR(ndc(vkRev, glm::vec3(0, 0, -f)).z, 0.0f, kNdcTol);
    EXPECT_NEAR(ndc(dxRev, glm::vec3(0, 0, n)).z, 1.0f, kNdcTol);
    EXPECT_NEAR(ndc(dxRev, glm::vec3(0, 0, f)).z, 0.0f, kNdcTol);
    // Everywhere in the frustum: reversed depth = 1 - standard depth, x and y unchanged.
    const float d = uniform(rng, n, f);
    const glm::vec3 p(uniform(rng, -1, 1) * d, uniform(rng, -1, 1) * d, -d), pLh(p.x, p.y, d);
    const glm::vec3 a = ndc(vk, p), b = ndc(vkRev, p);
    EXPECT_NEAR(b.z, 1.0f - a.z, kNdcTol);
    EXPECT_NEAR(b.x, a.x, kNdcTol);
    EXPECT_NEAR(b.y, a.y, kNdcTol);
    EXPECT_NEAR(ndc(dxRev, pLh).z, 1.0f - ndc(dx, pLh).z, kNdcTol);
  }
}

TEST(ProjectionConventions, InfiniteFarIsTheLimitAndKeepsFarPointsInside) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const float yfov = uniform(rng, 0.1f, 3.0f), aspect = uniform(rng, 0.2f, 5.0f),
                n = uniform(rng, 0.05f, 5.0f);
    const float d = n * std::pow(10.0f, uniform(rng, 0.0f, 6.0f)); // up to a million times the near distance
    const glm::vec3 rh(0.3f * d, -0.2f * d, -d), lh(rh.x, rh.y, d);
    EXPECT_NEAR(ndc(rtr::perspectiveInfiniteVk(yfov, aspect, n), rh).z, 1.0f - n / d, kNdcTol);
    EXPECT_NEAR(ndc(rtr::perspectiveInfiniteDX(yfov, aspect, n), lh).z, 1.0f - n / d, kNdcTol);
    EXPECT_NEAR(ndc(rtr::perspectiveInfiniteGL(yfov, aspect, n), rh).z, 1.0f - 2 * n / d, kNdcTol);
    EXPECT_NEAR(ndc(rtr::perspectiveInfiniteReversedVk(yfov, aspect, n), rh).z, n / d, kNdcTol);
    EXPECT_NEAR(ndc(rtr::perspectiveInfiniteReversedDX(yfov, aspect, n), lh).z, n / d, kNdcTol);
    // Never clipped by a far plane: 0 <= z_c <= w_c (reversed: same test).
    for (const glm::mat4& m :
         {rtr::perspectiveInfiniteVk(yfov, aspect, n), rtr::perspectiveInfiniteReversedVk(yfov, aspect, n)}) {
      const glm::vec4 c = m * glm::vec4(rh, 1.0f);
      EXPECT_GE(c.z, 0.0f);
      EXPECT_LE(c.z, c.w);
    }
    // x and y as the finite projection; depth the limit f -> inf of the finite entries.
    const glm::mat4 finite = rtr::perspectiveVk(yfov, aspect, n, n * 1e6f);
    const glm::mat4 inf = rtr::perspectiveInfiniteVk(yfov, aspect, n);
    EXPECT_LT(maxAbsDiff(finite, inf), 2e-6f * std::max(1.0f, n));
    const glm::mat4 finiteRev = rtr::perspectiveReversedVk(yfov, aspect, n, n * 1e6f);
    EXPECT_LT(maxAbsDiff(finiteRev, rtr::perspectiveInfiniteReversedVk(yfov, aspect, n)),
              2e-6f * std::max(1.0f, n));
  }
}

// Why reversed Z (projection.h): with float depth, distances 1000..1010 at n = 0.1 (a 1 cm step) collapse
// onto a few values with standard Z (all near 1, float spacing 6e-8) but stay distinct with reversed Z
// (near 1e-4, spacing 7e-12). z_ndc is computed as the GPU does: a float divide of clip z by w.
TEST(ProjectionConventions, ReversedZKeepsFarDepthsDistinctInFloat) {
  const float n = 0.1f, f = 1e4f;
  const glm::mat4 standard = rtr::perspectiveVk(1.0f, 1.0f, n, f),
                  reversed = rtr::perspectiveReversedVk(1.0f, 1.0f, n, f);
  const glm::mat4 reversedInf = rtr::perspectiveInfiniteReversedVk(1.0f, 1.0f, n);
  std::set<float> s, r, ri;
  float previous = 2.0f;
  bool decreasing = true;
  constexpr int kSteps = 1000;
  for (int k = 0; k < kSteps; ++k) {
    const float d = 1000.0f + 0.01f * float(k);
    s.insert(ndc(standard, glm::vec3(0, 0, -d)).z);
    const float z = ndc(reversed, glm::vec3(0, 0, -d)).z;
    decreasing = decreasing && z < previous;
    previous = z;
    r.insert(z);
    ri.insert(ndc(reversedInf, glm::vec3(0, 0, -d)).z);
  }
  EXPECT_LT(s.size(), size_t(100)) << "standard Z was expected to merge most of these depths";
  EXPECT_EQ(r.size(), size_t(kSteps));
  EXPECT_EQ(ri.size(), size_t(kSteps));
  EXPECT_TRUE(decreasing);
}
