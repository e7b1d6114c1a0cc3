// 4x MSAA with Vulkan's standard sample locations (note §5.6): per-sample coverage seen through the
// resolve of an RGBA8_UNORM target. With white triangles (no blending) over black, a pixel whose k of 4
// samples are covered resolves to the mean of the stored bytes: 0, 64, 128, 191, 255 (mean rounded to
// nearest). With additive 64/255 per hit the resolve is 16 x (sum of per-sample hit counts), exact, so a
// shared edge hitting a sample twice shows. Expectations: expect.h at the sample positions. Tolerance: none.
#include "rules_support.h"

#include <random>

namespace rtr::rules {
namespace {

class Msaa : public RulesTest {
protected:
  void expectLevels(const DrawRequest& r) {
    auto want = expectedCoverage(r);
    ASSERT_TRUE(want) << want.error().message;
    const Image im = render(r);
    ASSERT_FALSE(im.empty());
    EXPECT_EQ(
        compareChannel(im, 0,
                       [&](uint32_t x, uint32_t y) { return resolvedLevel(coveredSamples(*want, x, y), 4); }),
        "");
  }
};

// A left edge at x = 8 + o for o in eighths: samples at x offsets 3/8, 7/8, 1/8, 5/8 fall on its right
// (covered) or on the edge itself (covered: a left edge). Row band i has o = i/8.
TEST_P(Msaa, StandardSampleLocationsOnAVerticalEdge) {
  DrawRequest r = makeRequest(32, 32, Blend::Off, 4);
  const glm::vec4 white(1.0f);
  for (int i = 0; i < 8; ++i) {
    const double x0 = 8 + i / 8.0, y0 = 2.0 + 3.0 * i, y1 = y0 + 3.0;
    addTriangle(r, {{{x0, y0}, {x0, y1}, {24, y0}}}, white);
    addTriangle(r, {{{24, y0}, {x0, y1}, {24, y1}}}, white);
  }
  expectLevels(r);
  const Image im = render(r);
  ASSERT_FALSE(im.empty());
  // Stated directly from the locations: o = 0, 1/8: all four (1/8 is on the edge); 2/8: three (not the
  // sample at 1/8); 3/8: three (3/8 on the edge); 4/8: two; 5/8: two; 6/8: one; 7/8: one.
  const int levels[8] = {255, 255, 191, 191, 128, 128, 64, 64};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(im.u8[im.index(8, 3 + 3 * i, 0)], levels[i]) << "band " << i;
}

// The resolve rounds a mean that falls exactly between two levels to the even one (lavapipe converts the
// float mean with round-to-nearest-even): two of four samples (a left edge at x = 8.5, see above) holding
// byte c give c/2: 1 -> 0.5 -> 0, 3 -> 1.5 -> 2, 5 -> 2.5 -> 2, 255 -> 127.5 -> 128.
TEST_P(Msaa, ResolveRoundsHalvesToEven) {
  DrawRequest r = makeRequest(32, 32, Blend::Off, 4);
  const int bytes[4] = {1, 3, 5, 255};
  for (int i = 0; i < 4; ++i) {
    const double x0 = 8.5, y0 = 2.0 + 3.0 * i, y1 = y0 + 3.0;
    const glm::vec4 c(float(bytes[i]) / 255.0f, 0.0f, 0.0f, 1.0f);
    addTriangle(r, {{{x0, y0}, {x0, y1}, {24, y0}}}, c);
    addTriangle(r, {{{24, y0}, {x0, y1}, {24, y1}}}, c);
  }
  const Image im = render(r);
  ASSERT_FALSE(im.empty());
  const int want[4] = {0, 2, 2, 128};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(im.u8[im.index(8, 3 + 3 * i, 0)], want[i]) << "byte " << bytes[i];
}

// The same along a horizontal (top) edge at y = 8 + o, through the sample rows 1/8, 3/8, 5/8, 7/8.
TEST_P(Msaa, StandardSampleLocationsOnAHorizontalEdge) {
  DrawRequest r = makeRequest(32, 32, Blend::Off, 4);
  const glm::vec4 white(1.0f);
  for (int i = 0; i < 8; ++i) {
    const double y0 = 8 + i / 8.0, x0 = 2.0 + 3.0 * i, x1 = x0 + 3.0;
    addTriangle(r, {{{x0, y0}, {x0, 24}, {x1, y0}}}, white);
    addTriangle(r, {{{x1, y0}, {x0, 24}, {x1, 24}}}, white);
  }
  expectLevels(r);
}

TEST_P(Msaa, RandomTrianglesPerSampleCoverage) {
  std::mt19937 rng(5);
  DrawRequest r = makeRequest(64, 64, Blend::Off, 4);
  std::uniform_int_distribution<int> coord(0, 64 * 256), grid(0, 64 * 8);
  for (int i = 0; i < 40; ++i) {
    std::array<glm::dvec2, 3> t;
    // Half the triangles on the 1/8 px grid, where edges often pass exactly through sample positions.
    for (auto& p : t)
      p = i % 2 ? glm::dvec2(coord(rng) / 256.0, coord(rng) / 256.0)
                : glm::dvec2(grid(rng) / 8.0, grid(rng) / 8.0);
    addTriangle(r, t, glm::vec4(1.0f));
  }
  expectLevels(r);
}

// A jittered fan on the 1/8 px grid drawn additively at 64/255: every sample inside is hit once, so
// interior pixels resolve to 64, edge pixels to 16 x (covered samples), and a double hit would add 16.
TEST_P(Msaa, SharedEdgesCoverEachSampleOnce) {
  DrawRequest r = makeRequest(32, 32, Blend::Additive, 4);
  r.desc.inputAssembly.topology = gfx::PrimitiveTopology::TriangleFan;
  const glm::vec4 c(64.0f / 255.0f);
  r.vertices.push_back({clipAt(r, 16.125, 15.875), c});
  const double rim[][2] = {{29.0, 16.0}, {25.375, 25.5}, {16.0, 29.625}, {6.75, 25.25}, {3.125, 16.0},
                           {6.5, 6.375}, {16.0, 2.25},   {25.5, 6.5},    {29.0, 16.0}};
  for (const auto& p : rim) r.vertices.push_back({clipAt(r, p[0], p[1]), c});
  auto want = expectedCoverage(r);
  ASSERT_TRUE(want);
  const Image im = render(r);
  ASSERT_FALSE(im.empty());
  EXPECT_EQ(compareChannel(im, 0,
                           [&](uint32_t x, uint32_t y) {
                             int sum = 0;
                             for (uint32_t s = 0; s < 4; ++s) sum += want->at(x, y, s);
                             return 16 * sum;
                           }),
            "");
  for (uint16_t n : want->count) ASSERT_LE(n, 1) << "the expectation must see single hits only";
}

RTR_RULES_INSTANTIATE(Msaa);

} // namespace
} // namespace rtr::rules
