// Clipping against expectations worked out by hand from the rules in clip.h (Mesa's draw-module clipper):
// which plane cuts where, which endpoint the intersection is measured from, and the noperspective t.
#include "reference/clip.h"

#include <cmath>
#include <gtest/gtest.h>

namespace rtr::ref {
namespace {

ClipVertex vtx(float x, float y, float z, float w, float v0 = 0.0f, float v1 = 0.0f, float v2 = 0.0f) {
  ClipVertex v;
  v.position = {x, y, z, w};
  v.varyings[0] = v0, v.varyings[1] = v1, v.varyings[2] = v2;
  return v;
}

VaryingLayout layout3() {
  VaryingLayout l;
  l.count = 3;
  l.mode[0] = Interpolation::Perspective;
  l.mode[1] = Interpolation::NoPerspective;
  l.mode[2] = Interpolation::Flat;
  return l;
}

void expectPos(const ClipPolygonVertex& v, float x, float y, float z, float w, float tol) {
  EXPECT_NEAR(v.v.position.x, x, tol);
  EXPECT_NEAR(v.v.position.y, y, tol);
  EXPECT_NEAR(v.v.position.z, z, tol);
  EXPECT_NEAR(v.v.position.w, w, tol);
}

TEST(ClipCodes, MesaPlaneOrder) {
  EXPECT_EQ(clipCodes({0, 0, 0.5f, 1}), 0u);
  EXPECT_EQ(clipCodes({1, -1, 0, 1}), 0u); // on the planes is inside
  EXPECT_EQ(clipCodes({2, 0, 0.5f, 1}), 1u);
  EXPECT_EQ(clipCodes({-2, 0, 0.5f, 1}), 2u);
  EXPECT_EQ(clipCodes({0, 2, 0.5f, 1}), 4u);
  EXPECT_EQ(clipCodes({0, -2, 0.5f, 1}), 8u);
  EXPECT_EQ(clipCodes({0, 0, -0.1f, 1}), 16u);
  EXPECT_EQ(clipCodes({0, 0, 1.5f, 1}), 32u);
}

// A outside the near plane z >= 0 (z = -0.25), B and C inside (z = 0.5). The pass starts at A:
// A->B comes in with d_prev = -0.25, d = 0.5, t = 0.25/0.75 = 1/3 < 0.5, measured from A: N1 = A + (B-A)/3.
// B, C are kept; C->A goes out with d = -0.25: t = -0.25/(-0.75) = 1/3 < 0.5, measured from A:
// N2 = A + (C-A)/3. Polygon: N1, B, C, N2; flat values of A (the provoking vertex) on N1.
TEST(ClipTriangle, NearPlaneCrossingMakesAQuad) {
  const ClipVertex a = vtx(-0.5f, -0.5f, -0.25f, 1, 0.0f, 0.0f, 7.0f);
  const ClipVertex b = vtx(0.5f, -0.5f, 0.5f, 1, 3.0f, 3.0f, 8.0f);
  const ClipVertex c = vtx(-0.5f, 0.5f, 0.5f, 1, 6.0f, 6.0f, 9.0f);
  ClipPolygon p;
  ASSERT_EQ(clipTriangle(a, b, c, layout3(), p), 4);
  expectPos(p.v[0], -0.5f + 1.0f / 3, -0.5f, 0.0f, 1.0f, 1e-6f);
  expectPos(p.v[1], 0.5f, -0.5f, 0.5f, 1.0f, 0.0f);
  expectPos(p.v[2], -0.5f, 0.5f, 0.5f, 1.0f, 0.0f);
  expectPos(p.v[3], -0.5f, -0.5f + 1.0f / 3, 0.0f, 1.0f, 1e-6f);
  EXPECT_FALSE(p.v[0].original);
  EXPECT_TRUE(p.v[1].original);
  EXPECT_TRUE(p.v[2].original);
  EXPECT_FALSE(p.v[3].original);
  EXPECT_NEAR(p.v[0].v.varyings[0], 1.0f, 1e-6f); // 0 + (3 - 0) / 3
  EXPECT_NEAR(p.v[3].v.varyings[0], 2.0f, 1e-6f); // 0 + (6 - 0) / 3
  EXPECT_EQ(p.v[0].v.varyings[2], 7.0f);          // provoking vertex's flat value
}

// Plane 0 (x <= w) with different w at the ends: P = (0,0,.5,1) in, Q = (4,0,1,2) out (x/w = 2).
// P->Q goes out with d = 2 - 4 = -2, d_prev = 1: t = d/(d - d_prev) = 2/3 >= 0.5, so it is measured from P
// with t = 1/3: N1 = (4/3, 0, 2/3, 4/3), x/w = 1. Perspective varyings use t = 1/3; noperspective ones
// the screen-space t: x/w goes 0 -> 2 and is 1 at N1, t = 1/2.
TEST(ClipTriangle, NoPerspectiveUsesScreenSpaceT) {
  const ClipVertex p = vtx(0, 0, 0.5f, 1, 0.0f, 0.0f, 5.0f);
  const ClipVertex q = vtx(4, 0, 1, 2, 1.0f, 1.0f, 6.0f);
  const ClipVertex r = vtx(0, 0.5f, 0.5f, 1, 0.0f, 0.0f, 7.0f);
  ClipPolygon poly;
  ASSERT_EQ(clipTriangle(p, q, r, layout3(), poly), 4);
  expectPos(poly.v[0], 0, 0, 0.5f, 1, 0.0f);
  expectPos(poly.v[1], 4.0f / 3, 0, 2.0f / 3, 4.0f / 3, 1e-6f);
  EXPECT_NEAR(poly.v[1].v.varyings[0], 1.0f / 3, 1e-6f);
  EXPECT_NEAR(poly.v[1].v.varyings[1], 0.5f, 1e-6f);
  // Q->R comes in with d_prev = -2, d = 1: t = 2/3 >= 0.5, measured from R with 1/3: R + (Q - R)/3.
  expectPos(poly.v[2], 4.0f / 3, 1.0f / 3, 2.0f / 3, 4.0f / 3, 1e-6f);
  expectPos(poly.v[3], 0, 0.5f, 0.5f, 1, 0.0f);
  EXPECT_EQ(poly.v[0].v.varyings[2], 5.0f);
}

TEST(ClipTriangle, BehindTheEyeIsRejected) {
  ClipPolygon p;
  // All w < 0: every vertex has x > w for x = 0, so all are outside plane 0.
  EXPECT_EQ(clipTriangle(vtx(0, 0, 0.5f, -1), vtx(0.5f, 0, 0.5f, -1), vtx(0, 0.5f, 0.5f, -2), layout3(), p),
            0);
  EXPECT_EQ(p.count, 0);
  // Entirely beyond the far plane.
  EXPECT_EQ(clipTriangle(vtx(0, 0, 2, 1), vtx(0.5f, 0, 2, 1), vtx(0, 0.5f, 2, 1), layout3(), p), 0);
}

// One vertex behind the eye (w = -1): what is left lies in the view volume with w > 0.
TEST(ClipTriangle, VertexBehindTheEyeIsCutAway) {
  ClipPolygon p;
  const int n = clipTriangle(vtx(0, 0, 0.5f, 1), vtx(0.5f, 0, 0.5f, 1), vtx(0, 0, 0.2f, -1), layout3(), p);
  ASSERT_GE(n, 3);
  for (int i = 0; i < n; ++i) {
    const glm::vec4& v = p.v[i].v.position;
    EXPECT_GT(v.w, 0.0f) << i;
    EXPECT_LE(std::fabs(v.x), v.w * (1 + 1e-6f)) << i;
    EXPECT_LE(std::fabs(v.y), v.w * (1 + 1e-6f)) << i;
    EXPECT_GE(v.z, -1e-6f) << i;
    EXPECT_LE(v.z, v.w * (1 + 1e-6f)) << i;
  }
}

// A triangle reaching 10^4 outside the view on three sides contains the whole square: the clipped polygon
// is the square's four corners. Tolerance: float32 at 10^4 has a 2^-10 ulp; one lerp is a few ulps.
TEST(ClipTriangle, FarOutsideVerticesClipToTheViewSquare) {
  ClipPolygon p;
  const int n =
      clipTriangle(vtx(-1e4f, -1, 0.5f, 1), vtx(1e4f, -1, 0.5f, 1), vtx(0, 1e4f, 0.5f, 1), layout3(), p);
  ASSERT_EQ(n, 4);
  const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (const auto& c : corners) {
    int found = 0;
    for (int i = 0; i < n; ++i)
      if (std::fabs(p.v[i].v.position.x - c[0]) < 4e-3f && std::fabs(p.v[i].v.position.y - c[1]) < 4e-3f)
        ++found;
    EXPECT_EQ(found, 1) << c[0] << "," << c[1];
  }
}

TEST(ClipTriangle, NonFiniteDistanceRejects) {
  ClipPolygon p;
  EXPECT_EQ(clipTriangle(vtx(0, 0, 0.5f, 1), vtx(INFINITY, 0, 0.5f, 1), vtx(0, 0.5f, 0.5f, 1), layout3(), p),
            0);
}

// x_fb = (x * (1/w)) * (W/2) + W/2: clip (1, -1) at w = 2 is NDC (0.5, -0.5), on 100 x 60 that is
// (0.5*50+50, -0.5*30+30) = (75, 15); z_fb = 0.5 / 2.
TEST(ToWindow, ViewportTransform) {
  for (bool fused : {false, true}) {
    const WindowVertex v = toWindow({1.0f, -1.0f, 0.5f, 2.0f}, fused, 50.0f, 30.0f);
    EXPECT_EQ(v.p.x, 75.0f);
    EXPECT_EQ(v.p.y, 15.0f);
    EXPECT_EQ(v.p.z, 0.25f);
    EXPECT_EQ(v.invW, 0.5f);
  }
}

} // namespace
} // namespace rtr::ref
