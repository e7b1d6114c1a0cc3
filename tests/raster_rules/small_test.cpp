// Slivers, sub-pixel triangles and degenerate triangles (note §2.4.1: triangle setup and traversal).
// Expectations: expect.h's integer edge functions on the snapped vertices, plus stated properties
// (a sliver on a top edge lights its row, one ending on a bottom edge lights nothing; a zero-area
// triangle lights nothing, also when it lies on a row of pixel centres). Tolerance: none.
#include "rules_support.h"

#include <random>

namespace rtr::rules {
namespace {

class Small : public RulesTest {
protected:
  Image drawAndCompare(const DrawRequest& r) {
    auto want = expectedCoverage(r);
    EXPECT_TRUE(want) << want.error().message;
    if (!want) return {};
    Image im = render(r);
    EXPECT_EQ(compareChannel(im, 0, [&](uint32_t x, uint32_t y) { return int(want->at(x, y, 0)); }), "");
    return im;
  }
  static int red(const Image& im, int x, int y) { return im.u8[im.index(x, y, 0)]; }
};

TEST_P(Small, Slivers) {
  DrawRequest r = makeRequest(64, 32, Blend::Additive);
  const double s = 1.0 / 256.0;
  // Row 4: top edge exactly on the centres y = 4.5, 1/256 px tall: lights x = 2..61 (centres 2.5..61.5).
  addTriangle(r, {{{2.5, 4.5}, {62.5, 4.5}, {2.5, 4.5 + s}}}, kCount);
  addTriangle(r, {{{62.5, 4.5}, {62.5, 4.5 + s}, {2.5, 4.5 + s}}}, kCount);
  // Row 8: bottom edge on the centres y = 8.5: nothing.
  addTriangle(r, {{{2.5, 8.5 - s}, {62.5, 8.5 - s}, {2.5, 8.5}}}, kCount);
  addTriangle(r, {{{62.5, 8.5 - s}, {62.5, 8.5}, {2.5, 8.5}}}, kCount);
  // A long diagonal needle 1/256 px wide, and one 1/2 px wide, crossing many rows.
  addTriangle(r, {{{1.0, 12.0}, {60.0, 30.0}, {60.0 + s, 30.0}}}, kCount);
  addTriangle(r, {{{3.25, 12.0}, {62.0, 29.0}, {62.5, 29.0}}}, kCount);
  // A vertical sliver on the centre column x = 40.5 as its left edge (lit) and one with x = 50.5 as its
  // right edge (dark).
  addTriangle(r, {{{40.5, 14.0}, {40.5 + s, 14.0}, {40.5, 24.0}}}, kCount);
  addTriangle(r, {{{50.5 - s, 14.0}, {50.5, 14.0}, {50.5, 24.0}}}, kCount);
  const Image im = drawAndCompare(r);
  ASSERT_FALSE(im.empty());
  for (int x = 2; x < 62; ++x) EXPECT_EQ(red(im, x, 4), 1) << "row 4, x " << x;
  for (int x = 0; x < 64; ++x) EXPECT_EQ(red(im, x, 8), 0) << "row 8, x " << x;
  EXPECT_EQ(red(im, 40, 14), 1);
  EXPECT_EQ(red(im, 50, 14), 0);
}

// Hundreds of triangles smaller than a pixel at random 1/256 px positions (some vertices on centres):
// each covers at most the one or two centres inside it.
TEST_P(Small, SubPixelTriangles) {
  std::mt19937 rng(11);
  DrawRequest r = makeRequest(32, 32, Blend::Additive);
  std::uniform_int_distribution<int> base(256, 30 * 256), off(-200, 200), snapToCentre(0, 3);
  for (int i = 0; i < 400; ++i) {
    const double bx = base(rng) / 256.0, by = base(rng) / 256.0;
    std::array<glm::dvec2, 3> t;
    for (auto& p : t) p = {bx + off(rng) / 256.0, by + off(rng) / 256.0};
    if (snapToCentre(rng) == 0) t[0] = {std::floor(bx) + 0.5, std::floor(by) + 0.5};
    addTriangle(r, t, kCount);
  }
  const Image im = drawAndCompare(r);
  ASSERT_FALSE(im.empty());
  int lit = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) lit += red(im, x, y) > 0;
  EXPECT_GT(lit, 20) << "some sub-pixel triangles must contain a centre";
}

// Zero area before or after snapping: nothing is drawn, whatever the cull state.
TEST_P(Small, DegenerateTrianglesDrawNothing) {
  for (gfx::CullMode cull : {gfx::CullMode::None, gfx::CullMode::Back, gfx::CullMode::Front}) {
    DrawRequest r = makeRequest(32, 32, Blend::Additive);
    r.desc.raster.cull = cull;
    addTriangle(r, {{{4.5, 4.5}, {20.5, 4.5}, {12.5, 4.5}}}, kCount);   // on a row of centres
    addTriangle(r, {{{6.5, 2.5}, {6.5, 28.5}, {6.5, 10.5}}}, kCount);   // on a column of centres
    addTriangle(r, {{{2.5, 2.5}, {26.5, 26.5}, {14.5, 14.5}}}, kCount); // on the diagonal of centres
    addTriangle(r, {{{9.5, 9.5}, {9.5, 9.5}, {9.5, 9.5}}}, kCount);     // a point on a centre
    addTriangle(r, {{{3.0, 20.0}, {29.0, 20.0}, {3.0, 20.0}}}, kCount); // repeated vertex
    // Collinear only after snapping: 1/1024 px off the line x = 16.5 rounds back onto it.
    addTriangle(r, {{{16.5, 2.0}, {16.5 + 1.0 / 1024.0, 15.0}, {16.5, 30.0}}}, kCount);
    SCOPED_TRACE(std::string("cull ") + gfx::name(cull));
    const Image im = render(r);
    ASSERT_FALSE(im.empty());
    EXPECT_EQ(compareChannel(im, 0, [](uint32_t, uint32_t) { return 0; }), "");
    auto want = expectedCoverage(r);
    ASSERT_TRUE(want);
    for (uint16_t c : want->count) ASSERT_EQ(c, 0) << "the expectation itself must see no coverage";
  }
}

RTR_RULES_INSTANTIATE(Small);

} // namespace
} // namespace rtr::rules
