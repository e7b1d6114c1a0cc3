// Fill rule (note §2.4.1-2; Vulkan "Polygon Rasterization"): shared edges of quads, fans, strips and
// meshes cover every pixel centre exactly once (verified through additive blending of 1/255, where a
// double hit reads 2, and through 50 % blending, where it reads 192 instead of 128), and pixel centres
// exactly on an edge follow the top-left rule of the y-down framebuffer. Expectations: expect.h's
// integer edge functions. Tolerance: none; every pixel must match exactly.
#include "rules_support.h"

#include <random>

namespace rtr::rules {
namespace {

class FillRule : public RulesTest {
protected:
  // Draws `r`, then checks every pixel's red channel against the integer coverage count and that no
  // pixel was covered more than `maxCount` times (a property that holds whatever the expectation says).
  void expectCounts(const DrawRequest& r, int maxCount) {
    auto want = expectedCoverage(r);
    ASSERT_TRUE(want) << want.error().message;
    const Image im = render(r);
    ASSERT_FALSE(im.empty());
    EXPECT_EQ(compareChannel(im, 0, [&](uint32_t x, uint32_t y) { return int(want->at(x, y, 0)); }), "");
    int most = 0;
    size_t covered = 0;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x) {
        most = std::max(most, int(im.u8[im.index(x, y, 0)]));
        covered += im.u8[im.index(x, y, 0)] > 0;
      }
    EXPECT_LE(most, maxCount) << "a pixel centre was covered more than " << maxCount << " time(s)";
    EXPECT_GT(covered, 0u) << "nothing drawn";
  }
};

// Two triangles of a quad share the diagonal, which passes through pixel centres (x+0.5, y+0.5).
TEST_P(FillRule, QuadDiagonalCoveredOnce) {
  for (double o : {0.0, 0.5, 0.25}) {
    DrawRequest r = makeRequest(32, 32, Blend::Additive);
    const double a = 4 + o, b = 28 + o;
    addTriangle(r, {{{a, a}, {b, a}, {b, b}}}, kCount);
    addTriangle(r, {{{a, a}, {b, b}, {a, b}}}, kCount);
    SCOPED_TRACE("offset " + std::to_string(o));
    expectCounts(r, 1);
  }
  // The other diagonal, x + y = 32, also through centres; the outer edges on centres too.
  DrawRequest r = makeRequest(32, 32, Blend::Additive);
  addTriangle(r, {{{2.5, 2.5}, {29.5, 2.5}, {2.5, 29.5}}}, kCount);
  addTriangle(r, {{{29.5, 2.5}, {29.5, 29.5}, {2.5, 29.5}}}, kCount);
  expectCounts(r, 1);
}

// 50 % white over black: once reads 128 (0.5 * 255 rounded), twice would read 192.
TEST_P(FillRule, QuadDiagonalHalfBlendShowsNoDoubleHit) {
  DrawRequest r = makeRequest(32, 32, Blend::Half);
  const glm::vec4 white(1.0f, 1.0f, 1.0f, 0.5f);
  addTriangle(r, {{{3.5, 3.5}, {27.5, 3.5}, {27.5, 27.5}}}, white);
  addTriangle(r, {{{3.5, 3.5}, {27.5, 27.5}, {3.5, 27.5}}}, white);
  auto want = expectedCoverage(r);
  ASSERT_TRUE(want) << want.error().message;
  const Image im = render(r);
  // Pixels 3..26 in x and y: centres 3.5..26.5 (left/top edges in, right/bottom out).
  EXPECT_EQ(compareChannel(im, 0,
                           [&](uint32_t x, uint32_t y) {
                             return want->at(x, y, 0) == 0 ? 0 : want->at(x, y, 0) == 1 ? 128 : 192;
                           }),
            "");
  EXPECT_EQ(compareChannel(
                im, 0, [](uint32_t x, uint32_t y) { return x >= 3 && x < 27 && y >= 3 && y < 27 ? 128 : 0; }),
            "");
}

// A fan around a centre (topology triangle-fan, Vulkan's (i+1, i+2, 0) order): the spokes are shared
// edges; rim vertices on half-pixel positions so that spokes and rim pass through centres.
TEST_P(FillRule, FanCoveredOnce) {
  DrawRequest r = makeRequest(32, 32, Blend::Additive);
  r.desc.inputAssembly.topology = gfx::PrimitiveTopology::TriangleFan;
  const glm::dvec2 rim[] = {{28.5, 16.5}, {24.5, 24.5}, {16.5, 28.5}, {8.5, 26.5},  {3.5, 16.5},
                            {6.5, 6.5},   {16.5, 3.5},  {22.5, 5.5},  {26.5, 10.5}, {28.5, 16.5}};
  r.vertices.push_back({clipAt(r, 16.5, 16.5), kCount});
  for (const auto& p : rim) r.vertices.push_back({clipAt(r, p.x, p.y), kCount});
  expectCounts(r, 1);
  // The same fan wound the other way round.
  DrawRequest rev = r;
  std::reverse(rev.vertices.begin() + 1, rev.vertices.end());
  expectCounts(rev, 1);
}

// A strip (odd triangles reversed, so both windings occur) zig-zagging over the target.
TEST_P(FillRule, StripCoveredOnce) {
  DrawRequest r = makeRequest(32, 32, Blend::Additive);
  r.desc.inputAssembly.topology = gfx::PrimitiveTopology::TriangleStrip;
  for (int i = 0; i <= 8; ++i) {
    r.vertices.push_back({clipAt(r, 2.5 + 3.0 * i, 4.5 + (i % 3)), kCount});
    r.vertices.push_back({clipAt(r, 1.5 + 3.0 * i + 0.25 * (i % 2), 27.5 - (i % 2)), kCount});
  }
  expectCounts(r, 1);
}

// A jittered grid mesh: vertices on the 1/2-px grid or at 1/256 px steps, two triangles per cell with
// alternating diagonals; interior pixels exactly once.
TEST_P(FillRule, JitteredMeshCoveredOnce) {
  std::mt19937 rng(20240603);
  for (int trial = 0; trial < 3; ++trial) {
    DrawRequest r = makeRequest(64, 64, Blend::Additive);
    const int n = 9;
    std::vector<glm::dvec2> v;
    std::uniform_int_distribution<int> halfSteps(-2, 2), fine(-300, 300);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        glm::dvec2 p(4.0 + 7.0 * i, 4.0 + 7.0 * j);
        if (i > 0 && i < n - 1 && j > 0 && j < n - 1)
          p += trial == 0 ? glm::dvec2(0.5 * halfSteps(rng), 0.5 * halfSteps(rng))
                          : glm::dvec2(fine(rng) / 256.0, fine(rng) / 256.0);
        v.push_back(p);
      }
    for (int j = 0; j + 1 < n; ++j)
      for (int i = 0; i + 1 < n; ++i) {
        const auto a = v[size_t(j * n + i)], b = v[size_t(j * n + i + 1)], c = v[size_t((j + 1) * n + i)],
                   d = v[size_t((j + 1) * n + i + 1)];
        if ((i + j) % 2) {
          addTriangle(r, {{a, b, d}}, kCount);
          addTriangle(r, {{a, d, c}}, kCount);
        } else {
          addTriangle(r, {{a, b, c}}, kCount);
          addTriangle(r, {{b, d, c}}, kCount);
        }
      }
    SCOPED_TRACE("trial " + std::to_string(trial));
    expectCounts(r, 1);
  }
}

// A centre exactly on an edge: covered on a left or top edge, not on a right or bottom one, for both
// windings. Spot checks state the rule directly, beside the integer expectation.
TEST_P(FillRule, PixelCentreTies) {
  for (bool reversed : {false, true}) {
    DrawRequest r = makeRequest(32, 32, Blend::Additive);
    // Top edge y = 8.5, left edge x = 8.5, hypotenuse x + y = 29 (a right/bottom edge) through centres.
    std::array<glm::dvec2, 3> t = {{{8.5, 8.5}, {20.5, 8.5}, {8.5, 20.5}}};
    if (reversed) std::swap(t[1], t[2]);
    addTriangle(r, t, kCount);
    // Bottom edge y = 26.5 and right edge x = 28.5, with the interior above/left of them.
    std::array<glm::dvec2, 3> u = {{{28.5, 14.5}, {28.5, 26.5}, {16.5, 26.5}}};
    if (reversed) std::swap(u[1], u[2]);
    addTriangle(r, u, kCount);
    SCOPED_TRACE(reversed ? "clockwise" : "counter-clockwise");
    auto want = expectedCoverage(r);
    ASSERT_TRUE(want);
    const Image im = render(r);
    ASSERT_FALSE(im.empty());
    EXPECT_EQ(compareChannel(im, 0, [&](uint32_t x, uint32_t y) { return int(want->at(x, y, 0)); }), "");
    auto at = [&](int x, int y) { return int(im.u8[im.index(x, y, 0)]); };
    EXPECT_EQ(at(8, 8), 1) << "top-left corner centre (8.5, 8.5): on a top and a left edge";
    EXPECT_EQ(at(14, 8), 1) << "centre on the top edge";
    EXPECT_EQ(at(8, 14), 1) << "centre on the left edge";
    EXPECT_EQ(at(20, 8), 0) << "top-right corner: on the hypotenuse (a right edge)";
    EXPECT_EQ(at(14, 14), 0) << "centre (14.5, 14.5) on the hypotenuse x + y = 29";
    EXPECT_EQ(at(13, 14), 1) << "centre just inside the hypotenuse";
    EXPECT_EQ(at(28, 20), 0) << "centre on the right edge x = 28.5";
    EXPECT_EQ(at(27, 20), 1);
    EXPECT_EQ(at(22, 26), 0) << "centre on the bottom edge y = 26.5";
    EXPECT_EQ(at(22, 25), 1);
  }
}

// Vertices halfway between two 1/256 px steps snap to the even step (round half to even): an edge at
// x = 8.5 + 1/512 snaps onto the centres x = 8.5 (a left edge: covered), one at x = 20.5 + 1/512 snaps to
// 20.5 (a right edge: not covered); rounding halves up would give the opposite for both columns.
TEST_P(FillRule, SnapRoundsHalfToEven) {
  DrawRequest r = makeRequest(32, 32, Blend::Additive);
  const double h = 1.0 / 512.0;
  addTriangle(r, {{{8.5 + h, 4}, {8.5 + h, 28}, {20.5 + h, 4}}}, kCount);
  addTriangle(r, {{{20.5 + h, 4}, {8.5 + h, 28}, {20.5 + h, 28}}}, kCount);
  auto want = expectedCoverage(r);
  ASSERT_TRUE(want);
  const Image im = render(r);
  ASSERT_FALSE(im.empty());
  EXPECT_EQ(compareChannel(im, 0, [&](uint32_t x, uint32_t y) { return int(want->at(x, y, 0)); }), "");
  EXPECT_EQ(im.u8[im.index(8, 16, 0)], 1) << "column 8: left edge snapped onto its centres";
  EXPECT_EQ(im.u8[im.index(20, 16, 0)], 0) << "column 20: right edge snapped onto its centres";
}

// Many overlapping random triangles in one draw with vertices on the 1/2-px grid (most edges meet
// centres) and on the 1/256 px grid; the additive count must match per pixel.
TEST_P(FillRule, RandomTrianglesCountExactly) {
  std::mt19937 rng(7);
  for (int grid : {2, 256}) {
    DrawRequest r = makeRequest(64, 64, Blend::Additive);
    std::uniform_int_distribution<int> coord(0, 64 * grid);
    for (int i = 0; i < 60; ++i)
      addTriangle(r,
                  {{{coord(rng) / double(grid), coord(rng) / double(grid)},
                    {coord(rng) / double(grid), coord(rng) / double(grid)},
                    {coord(rng) / double(grid), coord(rng) / double(grid)}}},
                  kCount);
    SCOPED_TRACE("grid 1/" + std::to_string(grid) + " px");
    expectCounts(r, 255);
  }
}

RTR_RULES_INSTANTIATE(FillRule);

} // namespace
} // namespace rtr::rules
