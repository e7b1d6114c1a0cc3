// The fixed-point rasterizer against expectations computed here, never by the rasterizer:
// - snapping is re-derived with integer arithmetic and an explicit ties-to-even rule;
// - coverage is a brute-force point-in-triangle test with 128-bit orientation determinants and its own
//   tie rule: a sample on an edge counts iff the sample nudged by (e, e^2), e -> 0+ (a hair right, and a
//   hair further down) is strictly inside. In a y-down framebuffer that is exactly the top-left rule: a left
//   edge or a top horizontal edge takes its samples, a right or bottom one does not;
// - hand-counted pixel sets for edges through pixel centres, and an analytic depth plane.
#include "reference/raster.h"

#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <map>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

namespace rtr::ref {
namespace {

using Tri = std::array<RasterVertex, 3>;
using i128 = __int128;

// Independent snap: floor plus an explicit half-way rule (ties to the even neighbour).
int64_t snapRef(float v) {
  const double s = static_cast<double>(v) * 256.0;
  const double f = std::floor(s);
  const double r = s - f;
  auto fi = static_cast<int64_t>(f);
  if (r > 0.5 || (r == 0.5 && (fi % 2 != 0))) ++fi;
  return fi;
}

struct P {
  i128 x, y;
};

// Orientation of (a, b, p) with the nudge p + (e, e^2): returns the sign of the perturbed determinant.
int nudgedOrient(P a, P b, P p) {
  const i128 c = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
  if (c != 0) return c > 0 ? 1 : -1;
  const i128 ce = -(b.y - a.y); // coefficient of e
  if (ce != 0) return ce > 0 ? 1 : -1;
  const i128 ce2 = b.x - a.x; // coefficient of e^2
  return ce2 > 0 ? 1 : (ce2 < 0 ? -1 : 0);
}

// Sample offsets in 1/256 px, written out from the Vulkan spec's table (not taken from raster.h).
const int64_t kOff1[1][2] = {{128, 128}};
const int64_t kOff4[4][2] = {{96, 32}, {224, 96}, {32, 160}, {160, 224}};

P samplePos(int px, int py, int s, int samples) {
  const int64_t* o = samples == 1 ? kOff1[0] : kOff4[s];
  return {i128(px) * 256 + o[0], i128(py) * 256 + o[1]};
}

// Brute-force coverage of one sample by a polygon (convex, any winding), with the nudge tie rule.
bool insideConvex(const std::vector<P>& poly, P p) {
  i128 area = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const P a = poly[i], b = poly[(i + 1) % poly.size()];
    area += a.x * b.y - b.x * a.y;
  }
  if (area == 0) return false;
  const int want = area > 0 ? 1 : -1;
  for (size_t i = 0; i < poly.size(); ++i)
    if (nudgedOrient(poly[i], poly[(i + 1) % poly.size()], p) != want) return false;
  return true;
}

std::vector<P> snapped(const Tri& t) {
  std::vector<P> v;
  for (const RasterVertex& r : t) v.push_back({snapRef(r.x), snapRef(r.y)});
  return v;
}

using Coverage = std::map<std::pair<int, int>, uint8_t>; // (x, y) -> mask, covered pixels only

Coverage expectedCoverage(const std::vector<P>& poly, int w, int h, int samples) {
  Coverage c;
  for (int py = 0; py < h; ++py)
    for (int px = 0; px < w; ++px) {
      uint8_t m = 0;
      for (int s = 0; s < samples; ++s)
        if (insideConvex(poly, samplePos(px, py, s, samples))) m |= uint8_t(1u << s);
      if (m) c[{px, py}] = m;
    }
  return c;
}

// Runs the rasterizer and checks the quad invariants the later stages rely on.
Coverage rasterize(const Tri& t, int w, int h, int samples, RasterFaceState face = {},
                   RasterStatus expect = RasterStatus::Rasterized) {
  std::vector<RasterQuad> quads;
  const RasterResult r = rasterizeTriangle(t, {uint32_t(w), uint32_t(h), uint32_t(samples)}, face, quads);
  EXPECT_EQ(r.status, expect);
  Coverage c;
  for (const RasterQuad& q : quads) {
    EXPECT_EQ(q.x % 2, 0);
    EXPECT_EQ(q.y % 2, 0);
    EXPECT_NE(q.mask[0] | q.mask[1] | q.mask[2] | q.mask[3], 0) << "empty quad emitted";
    for (int i = 0; i < 4; ++i) {
      if (!q.mask[i]) continue;
      const std::pair<int, int> key{q.x + (i & 1), q.y + (i >> 1)};
      EXPECT_TRUE(key.first < w && key.second < h && key.first >= 0 && key.second >= 0);
      EXPECT_EQ(c.count(key), 0u) << "pixel emitted twice";
      EXPECT_EQ(q.mask[i] >> samples, 0) << "mask bit beyond the sample count";
      c[key] = q.mask[i];
    }
  }
  return c;
}

// Per-sample coverage counts summed over several triangles.
using Counts = std::map<std::tuple<int, int, int>, int>;
void accumulate(Counts& n, const Coverage& c) {
  for (const auto& [k, m] : c)
    for (int s = 0; s < 4; ++s)
      if (m & (1u << s)) ++n[{k.first, k.second, s}];
}

int countSamples(const Coverage& c) {
  int n = 0;
  for (const auto& kv : c) n += __builtin_popcount(kv.second);
  return n;
}

// ---------------------------------------------------------------------------------------------------

TEST(RasterSnap, RoundsToNearestTiesToEven) {
  EXPECT_EQ(snapToSubPixel(1.0f), 256);
  EXPECT_EQ(snapToSubPixel(0.5f / 256.0f), 0); // tie -> even 0
  EXPECT_EQ(snapToSubPixel(1.5f / 256.0f), 2); // tie -> even 2
  EXPECT_EQ(snapToSubPixel(-1.5f / 256.0f), -2);
  EXPECT_EQ(snapToSubPixel(0.6f / 256.0f), 1);
  EXPECT_EQ(snapToSubPixel(-3.3f), -845); // -844.8
}

TEST(RasterShared, SplitQuadCoversEachSampleOnce) {
  // Axis-aligned rectangles: by the top-left rule, coverage is the half-open box [x0, x1) x [y0, y1).
  struct Rect {
    float x0, y0, x1, y1;
  };
  const Rect rects[] = {
      {3.25f, 2.5f, 40.75f, 30.5f}, {0.5f, 0.5f, 16.5f, 16.5f}, {-4.1f, 7.0f, 52.3f, 9.375f}};
  for (const int samples : {1, 4})
    for (const Rect& r : rects) {
      const RasterVertex a{r.x0, r.y0, 0}, b{r.x1, r.y0, 0}, c{r.x1, r.y1, 0}, d{r.x0, r.y1, 0};
      Counts n;
      accumulate(n, rasterize({a, b, c}, 48, 40, samples));
      accumulate(n, rasterize({a, c, d}, 48, 40, samples));
      int expectedTotal = 0;
      for (int py = 0; py < 40; ++py)
        for (int px = 0; px < 48; ++px)
          for (int s = 0; s < samples; ++s) {
            const P p = samplePos(px, py, s, samples);
            const bool in =
                p.x >= snapRef(r.x0) && p.x < snapRef(r.x1) && p.y >= snapRef(r.y0) && p.y < snapRef(r.y1);
            expectedTotal += in;
            const auto it = n.find({px, py, s});
            EXPECT_EQ(it == n.end() ? 0 : it->second, in ? 1 : 0)
                << "rect " << r.x0 << "," << r.y0 << " pixel " << px << "," << py << " sample " << s;
          }
      EXPECT_GT(expectedTotal, 0);
    }
}

TEST(RasterShared, FanOfEightCoversEachSampleOnce) {
  struct Fan {
    float cx, cy, radius, phase;
  };
  // The second fan has its centre on a pixel centre and spokes along pixel-centre rows/diagonals.
  const Fan fans[] = {{20.3f, 18.7f, 13.0f, 0.3f}, {20.5f, 20.5f, 12.0f, 0.0f}};
  for (const int samples : {1, 4})
    for (const Fan& f : fans) {
      std::vector<RasterVertex> rim;
      for (int k = 0; k < 8; ++k) {
        const double a = f.phase + k * M_PI / 4.0;
        rim.push_back({float(f.cx + f.radius * std::cos(a)), float(f.cy + f.radius * std::sin(a)), 0});
      }
      if (f.phase == 0.0f) // make the axis-aligned spokes exact
        rim = {{32.5f, 20.5f, 0}, {28.5f, 28.5f, 0}, {20.5f, 32.5f, 0}, {12.5f, 28.5f, 0},
               {8.5f, 20.5f, 0},  {12.5f, 12.5f, 0}, {20.5f, 8.5f, 0},  {28.5f, 12.5f, 0}};
      const RasterVertex centre{f.cx, f.cy, 0};
      Counts n;
      std::vector<P> octagon;
      for (int k = 0; k < 8; ++k) {
        accumulate(n, rasterize({centre, rim[k], rim[(k + 1) % 8]}, 41, 41, samples));
        octagon.push_back({snapRef(rim[k].x), snapRef(rim[k].y)});
      }
      const Coverage want = expectedCoverage(octagon, 41, 41, samples);
      EXPECT_GT(countSamples(want), 100);
      for (int py = 0; py < 41; ++py)
        for (int px = 0; px < 41; ++px)
          for (int s = 0; s < samples; ++s) {
            const auto w = want.find({px, py});
            const int expect = (w != want.end() && (w->second & (1u << s))) ? 1 : 0;
            const auto it = n.find({px, py, s});
            EXPECT_EQ(it == n.end() ? 0 : it->second, expect) << px << "," << py << " s" << s;
          }
    }
}

TEST(RasterTies, RectangleThroughCentresTakesLeftAndTopOnly) {
  // Edges x=2.5 (left), x=6.5 (right), y=1.5 (top), y=5.5 (bottom), diagonal through centres too.
  Coverage all;
  const RasterVertex a{2.5f, 1.5f, 0}, b{6.5f, 1.5f, 0}, c{6.5f, 5.5f, 0}, d{2.5f, 5.5f, 0};
  for (const Tri& t : {Tri{a, b, c}, Tri{a, c, d}})
    for (const auto& [k, m] : rasterize(t, 10, 10, 1)) {
      EXPECT_EQ(all.count(k), 0u) << "shared diagonal covered twice at " << k.first << "," << k.second;
      all[k] = m;
    }
  ASSERT_EQ(all.size(), 16u);
  for (int py = 1; py <= 4; ++py)
    for (int px = 2; px <= 5; ++px) EXPECT_EQ(all.count({px, py}), 1u) << px << "," << py;
}

TEST(RasterTies, LeftAndTopEdgesInclusiveHypotenuseExclusive) {
  // Left edge x=2.5, top edge y=1.5, hypotenuse x+y=12 (a right/bottom edge): centres with px>=2, py>=1,
  // px+py<=10 are covered: 8*9/2 = 36 pixels.
  const Coverage c = rasterize({RasterVertex{2.5f, 1.5f, 0}, {2.5f, 9.5f, 0}, {10.5f, 1.5f, 0}}, 16, 16, 1);
  EXPECT_EQ(c.size(), 36u);
  for (int py = 0; py < 16; ++py)
    for (int px = 0; px < 16; ++px)
      EXPECT_EQ(c.count({px, py}), (px >= 2 && py >= 1 && px + py <= 10) ? 1u : 0u) << px << "," << py;
}

TEST(RasterTies, RightAndBottomEdgesExclusiveHypotenuseInclusive) {
  // Right edge x=10.5, bottom edge y=9.5, hypotenuse x+y=12 now a top-left edge: px<=9, py<=8,
  // px+py>=11 are covered: 7*8/2 = 28 pixels.
  const Coverage c = rasterize({RasterVertex{10.5f, 9.5f, 0}, {10.5f, 1.5f, 0}, {2.5f, 9.5f, 0}}, 16, 16, 1);
  EXPECT_EQ(c.size(), 28u);
  for (int py = 0; py < 16; ++py)
    for (int px = 0; px < 16; ++px)
      EXPECT_EQ(c.count({px, py}), (px <= 9 && py <= 8 && px + py >= 11) ? 1u : 0u) << px << "," << py;
}

TEST(RasterTies, FourSampleTiesFollowTheSameRule) {
  // Rectangle [4.375, 8.875] x [0.125, 5.125]: its left edge runs through sample 0 of column 4
  // (x = 4 + 96/256), its right edge through sample 1 of column 8 (x = 8 + 224/256), its top and bottom
  // edges through sample 0 of rows 0 and 5 (y = py + 32/256).
  const RasterVertex a{4.375f, 0.125f, 0}, b{8.875f, 0.125f, 0}, c{8.875f, 5.125f, 0}, d{4.375f, 5.125f, 0};
  Coverage all;
  for (const Tri& t : {Tri{a, b, c}, Tri{a, c, d}}) {
    const Coverage part = rasterize(t, 12, 8, 4);
    EXPECT_EQ(part, expectedCoverage(snapped(t), 12, 8, 4));
    for (const auto& [k, m] : part) {
      EXPECT_EQ(all[k] & m, 0) << "sample covered twice at " << k.first << "," << k.second;
      all[k] |= m;
    }
  }
  for (int py = 0; py < 8; ++py) {
    const bool s0InRow = py <= 4; // y = py + 0.125 in [0.125, 5.125): top edge in, bottom edge out
    const auto left = all.find({4, py});
    EXPECT_EQ(left != all.end() && (left->second & 1u), s0InRow) << "left edge, row " << py;
    const auto right = all.find({8, py});
    EXPECT_FALSE(right != all.end() && (right->second & 2u)) << "right edge must exclude, row " << py;
  }
}

TEST(RasterSmall, SliversAndSubPixelTrianglesMatchBruteForce) {
  const Tri tris[] = {
      {RasterVertex{0.1f, 0.3f, 0}, {60.2f, 40.7f, 0}, {60.25f, 40.9f, 0}}, // long sliver
      {RasterVertex{3.0f, 0.2f, 0}, {3.01f, 30.0f, 0}, {3.7f, 30.0f, 0}},   // near-vertical sliver
      {RasterVertex{5.4f, 5.4f, 0}, {5.6f, 5.45f, 0}, {5.45f, 5.6f, 0}},    // sub-pixel around a centre
      {RasterVertex{7.1f, 7.1f, 0}, {7.3f, 7.1f, 0}, {7.1f, 7.3f, 0}},      // sub-pixel, no sample
      {RasterVertex{9.5f, 9.5f, 0}, {9.52f, 9.5f, 0}, {9.5f, 9.52f, 0}},    // sub-pixel, vertex on centre
  };
  int covered = 0;
  for (const int samples : {1, 4})
    for (const Tri& t : tris) {
      const Coverage got = rasterize(t, 64, 48, samples);
      EXPECT_EQ(got, expectedCoverage(snapped(t), 64, 48, samples));
      covered += countSamples(got);
    }
  EXPECT_GT(covered, 20); // the set is not vacuous
  const Coverage around = rasterize(tris[2], 64, 48, 1);
  ASSERT_EQ(around.size(), 1u);
  EXPECT_EQ(around.begin()->first, std::make_pair(5, 5));
  EXPECT_TRUE(rasterize(tris[3], 64, 48, 1).empty());
  // A vertex on a centre with the triangle going right and down: the centre is on a left and a top edge.
  EXPECT_EQ(rasterize(tris[4], 64, 48, 1).size(), 1u);
}

TEST(RasterDegenerate, ZeroAreaCoversNothing) {
  for (const Tri& t :
       {Tri{RasterVertex{0, 0, 0}, {5, 5, 0}, {10, 10, 0}},                    // collinear
        Tri{RasterVertex{1.0001f, 1, 0}, {1.0002f, 1, 0}, {1.0f, 1.001f, 0}}}) // snaps to one point
    EXPECT_TRUE(rasterize(t, 16, 16, 4, {}, RasterStatus::Degenerate).empty());
}

TEST(RasterCull, VulkanFacingRule) {
  // a = -1/2 * sum(x_i*y_{i+1} - x_{i+1}*y_i) for (0,0), (0,10), (10,0): -1/2 * (0 - 100 + 0) = +50 > 0,
  // so this order is counter-clockwise by the Vulkan rule (and looks counter-clockwise on a y-down screen).
  const Tri ccw{RasterVertex{0, 0, 0}, {0, 10, 0}, {10, 0, 0}};
  const Tri cw{ccw[0], ccw[2], ccw[1]};
  using gfx::CullMode, gfx::FrontFace;
  struct Case {
    const Tri* t;
    CullMode cull;
    FrontFace front;
    bool drawn;
    bool frontFacing;
  };
  const Case cases[] = {
      {&ccw, CullMode::Back, FrontFace::CounterClockwise, true, true},
      {&cw, CullMode::Back, FrontFace::CounterClockwise, false, false},
      {&ccw, CullMode::Back, FrontFace::Clockwise, false, false},
      {&cw, CullMode::Back, FrontFace::Clockwise, true, true},
      {&ccw, CullMode::Front, FrontFace::CounterClockwise, false, true},
      {&cw, CullMode::Front, FrontFace::CounterClockwise, true, false},
      {&ccw, CullMode::FrontAndBack, FrontFace::CounterClockwise, false, true},
      {&cw, CullMode::None, FrontFace::CounterClockwise, true, false},
  };
  for (const Case& c : cases) {
    std::vector<RasterQuad> quads;
    const RasterResult r = rasterizeTriangle(*c.t, {16, 16, 1}, {c.cull, c.front}, quads);
    EXPECT_EQ(r.status, c.drawn ? RasterStatus::Rasterized : RasterStatus::Culled);
    EXPECT_EQ(r.frontFacing, c.frontFacing);
    EXPECT_EQ(quads.empty(), !c.drawn);
  }
}

TEST(RasterDepth, PerSampleDepthIsThePlaneAndBarycentricsReproduceTheCentre) {
  // z = 0.1 + 0.01 x + 0.005 y; vertices on the 1/256 grid so snapping leaves them in place.
  auto plane = [](double x, double y) { return 0.1 + 0.01 * x + 0.005 * y; };
  const double vx[3] = {1.25, 30.5, 12.125}, vy[3] = {2.0, 9.75, 27.5};
  Tri t;
  for (int i = 0; i < 3; ++i) t[i] = {float(vx[i]), float(vy[i]), float(plane(vx[i], vy[i]))};
  std::vector<RasterQuad> quads;
  ASSERT_EQ(rasterizeTriangle(t, {32, 32, 4}, {}, quads).status, RasterStatus::Rasterized);
  int checked = 0;
  for (const RasterQuad& q : quads)
    for (int i = 0; i < 4; ++i) {
      const int px = q.x + (i & 1), py = q.y + (i >> 1);
      for (int s = 0; s < 4; ++s) {
        if (!(q.mask[i] & (1u << s))) continue;
        const double sx = px + kOff4[s][0] / 256.0, sy = py + kOff4[s][1] / 256.0;
        EXPECT_NEAR(q.depth[i][s], plane(sx, sy), 1e-6) << px << "," << py << " s" << s;
        ++checked;
      }
      // Screen-space barycentrics at the centre: weights sum to 1 and rebuild the centre position.
      const auto& b = q.bary[i];
      EXPECT_NEAR(b[0] + b[1] + b[2], 1.0, 1e-5);
      EXPECT_NEAR(b[0] * vx[0] + b[1] * vx[1] + b[2] * vx[2], px + 0.5, 1e-4);
      EXPECT_NEAR(b[0] * vy[0] + b[1] * vy[1] + b[2] * vy[2], py + 0.5, 1e-4);
    }
  EXPECT_GT(checked, 1000);
}

TEST(RasterLimits, RejectsOutsideGuardAndBadTargets) {
  const Tri ok{RasterVertex{0, 0, 0}, {0, 10, 0}, {10, 0, 0}};
  Tri far = ok;
  far[1].y = 2.0e6f; // beyond 2^20 px
  Tri nan = ok;
  nan[2].x = std::nanf("");
  rasterize(far, 16, 16, 1, {}, RasterStatus::OutsideGuard);
  rasterize(nan, 16, 16, 1, {}, RasterStatus::OutsideGuard);
  rasterize(ok, 16, 16, 2, {}, RasterStatus::BadTarget);
  rasterize(ok, 0, 16, 1, {}, RasterStatus::BadTarget);
  // Inside the guard but mostly off-screen: only on-screen pixels, still exact.
  const Tri big{RasterVertex{-1.0e6f, -5.5f, 0}, {1.0e6f, -3.0f, 0}, {7.25f, 9.0e5f, 0}};
  EXPECT_EQ(rasterize(big, 16, 16, 4), expectedCoverage(snapped(big), 16, 16, 4));
}

TEST(RasterProperty, RandomTrianglesMatchBruteForce) {
  std::mt19937 rng(20261214);
  const int w = 61, h = 47; // odd sizes: edge quads carry out-of-target helpers
  std::uniform_real_distribution<float> coord(-10.0f, 71.0f);
  std::uniform_int_distribution<int> mode(0, 3);
  int mismatches = 0, total = 0, ties = 0;
  for (int n = 0; n < 2000; ++n) {
    const int samples = (n % 2) ? 4 : 1;
    const int m = mode(rng);
    Tri t;
    for (RasterVertex& v : t) {
      float x = coord(rng), y = coord(rng);
      if (m == 1) x = std::round(x * 2) / 2, y = std::round(y * 2) / 2; // half-pixel grid: centre ties
      if (m == 2) x = std::round(x * 8) / 8, y = std::round(y * 8) / 8; // 1/8 grid: 4x sample ties
      v = {x, y, 0.5f};
    }
    if (m == 3) // small triangles near the first vertex
      for (int i = 1; i < 3; ++i) t[i] = {t[0].x + coord(rng) / 40.0f, t[0].y + coord(rng) / 40.0f, 0.5f};
    const std::vector<P> poly = snapped(t);
    const i128 area =
        (poly[1].x - poly[0].x) * (poly[2].y - poly[0].y) - (poly[2].x - poly[0].x) * (poly[1].y - poly[0].y);
    const Coverage want = expectedCoverage(poly, w, h, samples);
    const Coverage got =
        rasterize(t, w, h, samples, {}, area == 0 ? RasterStatus::Degenerate : RasterStatus::Rasterized);
    for (int py = 0; py < h; ++py)
      for (int px = 0; px < w; ++px)
        for (int s = 0; s < samples; ++s) {
          const P p = samplePos(px, py, s, samples);
          for (size_t e = 0; e < 3; ++e) {
            const P a = poly[e], b = poly[(e + 1) % 3];
            ties += area != 0 && (b.x - a.x) * (p.y - a.y) == (b.y - a.y) * (p.x - a.x);
          }
        }
    if (got != want) ++mismatches;
    total += countSamples(want);
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(total, 100000); // the triangles do cover something
  EXPECT_GT(ties, 1000);    // and samples exactly on edges were exercised
}

} // namespace
} // namespace rtr::ref
