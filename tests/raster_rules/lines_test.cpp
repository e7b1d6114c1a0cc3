// Lines on both backends (lavapipe 22.3.6 and the reference): rectangular width-1 lines (Vulkan's
// default, non-strict), ends not extended, the top-left tie rule on the rectangle's edges, clipping at the
// viewport, line strips, polygon mode Line (each triangle's edges; shared edges drawn twice), MSAA.
// Expectations: line_expect.h (independent geometry) with exact ties for axis-aligned lines and a 0.01 px
// margin elsewhere (snapping moves a slanted line's boundary by < 1/256 px); coverage counted with
// additive blending (1/255 per hit, or 64/255 at 4 samples so the resolve is exact). Random draws: both
// backends must agree byte for byte.
#include "line_expect.h"
#include "rules_support.h"

#include <random>

namespace rtr::rules {
namespace {

using Topology = gfx::PrimitiveTopology;

DrawRequest lineRequest(uint32_t w, uint32_t h, uint32_t samples, Topology t = Topology::LineList) {
  DrawRequest r = makeRequest(w, h, Blend::Additive, samples);
  r.desc.inputAssembly.topology = t;
  return r;
}

glm::vec4 stepColor(int step) {
  return glm::vec4(float(step) / 255.0f);
}

class Lines : public RulesTest {};

// Ends on pixel centres, pixel edges and in between, both directions: the rectangle [x0, x1) x
// [y - 1/2, y + 1/2) (or its transpose) with left/top boundaries included. E.g. a line from (1.5, 1.5) to
// (10.5, 1.5) covers pixels 1..9 of row 1: the centre at x = 1.5 lies on the left end (covered), the one
// at 10.5 on the right end (not).
TEST_P(Lines, AxisAlignedLinesFollowTheTopLeftRule) {
  DrawRequest r = lineRequest(32, 32, 1);
  Expected e = makeExpected(32, 32, 1);
  const glm::dvec2 ends[][2] = {
      {{1.5, 1.5}, {10.5, 1.5}},     {{20.5, 3.5}, {12.5, 3.5}},    // centres, both ways
      {{1.0, 6.0}, {10.0, 6.0}},     {{11.25, 8.75}, {29.0, 8.75}}, // edges, between
      {{2.5, 12.0}, {2.5, 30.5}},    {{5.0, 29.0}, {5.0, 11.0}},    // vertical
      {{8.75, 12.25}, {8.75, 20.5}}, {{14.0, 14.5}, {14.0, 14.5}}}; // ..., empty
  for (const auto& l : ends) {
    r.vertices.push_back(vertexAt(r, l[0], kCount));
    r.vertices.push_back(vertexAt(r, l[1], kCount));
    addLine(e, l[0], l[1], 1.0, 0.0, true);
  }
  EXPECT_EQ(compareExpected(render(r), e, 1, 60), "");
}

// Diagonal, x-major and y-major lines with random ends (1/256 px grid) inside the target.
TEST_P(Lines, SlantedLinesCoverTheirRectangle) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coord(1 * 256, 47 * 256);
  DrawRequest r = lineRequest(48, 48, 1);
  Expected e = makeExpected(48, 48, 1);
  auto add = [&](glm::dvec2 a, glm::dvec2 b) {
    r.vertices.push_back(vertexAt(r, a, kCount));
    r.vertices.push_back(vertexAt(r, b, kCount));
    addLine(e, a, b);
  };
  add({2.5, 2.5}, {20.5, 20.5});   // 45 degrees through centres
  add({30.0, 4.0}, {44.0, 18.0});  // 45 degrees through corners
  add({3.0, 40.0}, {40.0, 30.0});  // x-major
  add({44.0, 24.0}, {38.0, 46.0}); // y-major
  for (int i = 0; i < 12; ++i)
    add({coord(rng) / 256.0, coord(rng) / 256.0}, {coord(rng) / 256.0, coord(rng) / 256.0});
  EXPECT_EQ(compareExpected(render(r), e, 1, 150), "");
}

// Lines leaving the viewport through every side and corner, and far outside: still the rectangle of the
// visible part (of the segment clipped to the view volume). Whether lavapipe clips in x, y at all shows in
// WideLineOutsideOnePlaneIsRejected below.
TEST_P(Lines, LinesLeavingTheViewportAreClipped) {
  DrawRequest r = lineRequest(32, 32, 1);
  Expected e = makeExpected(32, 32, 1);
  const glm::dvec2 ends[][2] = {{{8.0, 4.3}, {40.0, 36.3}},     {{20.2, 9.7}, {-30.6, 21.1}},
                                {{16.3, 20.9}, {9.1, -500.4}},  {{3.3, 26.2}, {700.7, 40.1}},
                                {{-10.0, 30.0}, {30.0, -10.0}}, {{-4.2, 3.1}, {37.9, 35.6}}};
  for (const auto& l : ends) {
    r.vertices.push_back(vertexAt(r, l[0], kCount));
    r.vertices.push_back(vertexAt(r, l[1], kCount));
    addLine(e, l[0], l[1]);
  }
  EXPECT_EQ(compareExpected(render(r), e, 1, 100), "");
}

// A width-3 line with both ends just right of the viewport would reach column 31 unclipped; clipping
// rejects it (both ends outside plane x <= w). The inside one draws rows 11..13.
TEST_P(Lines, WideLineOutsideOnePlaneIsRejected) {
  DrawRequest r = lineRequest(32, 32, 1);
  r.desc.raster.lineWidth = 3.0f;
  Expected e = makeExpected(32, 32, 1);
  r.vertices.push_back(vertexAt(r, {32.4, 2.0}, kCount));
  r.vertices.push_back(vertexAt(r, {32.4, 10.0}, kCount));
  r.vertices.push_back(vertexAt(r, {2.0, 12.5}, kCount));
  r.vertices.push_back(vertexAt(r, {9.0, 12.5}, kCount));
  addLine(e, {2.0, 12.5}, {9.0, 12.5}, 3.0, 0.0, true);
  EXPECT_EQ(compareExpected(render(r), e, 1, 21), "");
}

// A strip's segments meet end to start: along a row through pixel centres every pixel is hit once.
TEST_P(Lines, LineStripJointsAreCoveredOnce) {
  DrawRequest r = lineRequest(32, 8, 1, Topology::LineStrip);
  Expected e = makeExpected(32, 8, 1);
  const double xs[] = {1.5, 6.5, 7.5, 20.5, 30.5};
  for (double x : xs) r.vertices.push_back(vertexAt(r, {x, 3.5}, kCount));
  for (int i = 0; i + 1 < 5; ++i) addLine(e, {xs[i], 3.5}, {xs[i + 1], 3.5}, 1.0, 0.0, true);
  for (int c : e.count) ASSERT_LE(c, 1) << "the expectation must see single hits";
  EXPECT_EQ(compareExpected(render(r), e, 1, 29), "");
}

// 4x MSAA: the same rectangles at the standard sample locations (64/255 per hit: exact resolve).
TEST_P(Lines, MultisampledLinesCoverSamplesInTheirRectangle) {
  DrawRequest r = lineRequest(32, 32, 4);
  Expected e = makeExpected(32, 32, 4);
  const glm::dvec2 ends[][2] = {{{1.5, 1.5}, {10.5, 1.5}},
                                {{1.0, 3.0}, {10.0, 3.0}},
                                {{13.5, 1.5}, {13.5, 12.5}},
                                {{20.25, 4.0}, {20.25, 30.0}},
                                {{2.125, 20.875}, {17.0, 20.875}}};
  for (const auto& l : ends) {
    r.vertices.push_back(vertexAt(r, l[0], stepColor(64)));
    r.vertices.push_back(vertexAt(r, l[1], stepColor(64)));
    addLine(e, l[0], l[1], 1.0, 0.0, true);
  }
  r.vertices.push_back(vertexAt(r, {3.0, 24.0}, stepColor(64)));
  r.vertices.push_back(vertexAt(r, {29.0, 31.0}, stepColor(64)));
  addLine(e, {3.0, 24.0}, {29.0, 31.0});
  EXPECT_EQ(compareExpected(render(r), e, 64, 80), "");
}

// Polygon mode Line: a triangle's three edges as lines. The quad's two triangles share the diagonal,
// which is drawn twice (count 2 on its pixels), the outer edges once.
TEST_P(Lines, PolygonModeLineDrawsEveryEdge) {
  DrawRequest r = makeRequest(32, 32, Blend::Additive, 1);
  r.desc.raster.polygon = gfx::PolygonMode::Line;
  Expected e = makeExpected(32, 32, 1);
  const glm::dvec2 q[4] = {{2.5, 2.5}, {2.5, 14.5}, {14.5, 2.5}, {14.5, 14.5}};
  const glm::dvec2 t[3] = {{18.0, 20.0}, {18.0, 30.0}, {30.0, 25.0}};
  addTriangle(r, {q[0], q[1], q[2]}, kCount);
  addTriangle(r, {q[2], q[1], q[3]}, kCount);
  addTriangle(r, {t[0], t[1], t[2]}, kCount);
  const std::pair<glm::dvec2, glm::dvec2> edges[] = {{q[0], q[1]}, {q[0], q[2]}, {q[1], q[2]},
                                                     {q[2], q[1]}, {q[2], q[3]}, {q[1], q[3]},
                                                     {t[0], t[1]}, {t[1], t[2]}, {t[2], t[0]}};
  for (const auto& [a, b] : edges) addLine(e, a, b, 1.0, 0.01, a.x == b.x || a.y == b.y);
  const Image im = render(r);
  EXPECT_EQ(compareExpected(im, e, 1, 70), "");
  ASSERT_FALSE(im.empty());
  for (int k = 4; k <= 10; ++k) EXPECT_EQ(im.u8[im.index(k, 16 - k, 0)], 2) << "diagonal pixel " << k;
}

// Polygon mode Line culls like Fill: with back faces culled a clockwise triangle draws nothing, and a
// degenerate (zero-area) triangle counts as back-facing: drawn without culling, gone with it.
TEST_P(Lines, PolygonModeLineCullsBeforeDrawingEdges) {
  DrawRequest r = makeRequest(32, 32, Blend::Additive, 1);
  r.desc.raster.polygon = gfx::PolygonMode::Line;
  addTriangle(r, {{{4.5, 4.5}, {12.5, 4.5}, {4.5, 12.5}}}, kCount);     // clockwise on screen: back
  addTriangle(r, {{{16.5, 16.5}, {20.5, 20.5}, {24.5, 24.5}}}, kCount); // degenerate
  const Image all = render(r);
  r.desc.raster.cull = gfx::CullMode::Back;
  const Image culled = render(r);
  ASSERT_FALSE(all.empty());
  ASSERT_FALSE(culled.empty());
  EXPECT_EQ(all.u8[all.index(8, 4, 0)], 1);
  EXPECT_EQ(all.u8[all.index(18, 18, 0)], 2); // on two of the degenerate triangle's three edges
  EXPECT_EQ(compareChannel(culled, 0, [](uint32_t, uint32_t) { return 0; }), "");
}

// Random lines, strips and wide lines, many leaving the viewport, at 1 and 4 samples: identical bytes.
TEST(LinesAgree, RandomLinesAtOneAndFourSamples) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<float> u(-1.3f, 1.3f), z(-0.1f, 1.1f);
  for (uint32_t samples : {1u, 4u})
    for (Topology t : {Topology::LineList, Topology::LineStrip})
      for (float width : {1.0f, 2.5f}) {
        DrawRequest r = lineRequest(64, 48, samples, t);
        r.desc.raster.lineWidth = width;
        for (int i = 0; i < 120; ++i) r.vertices.push_back({{u(rng), u(rng), z(rng), 1.0f}, stepColor(40)});
        const Image a = renderOn(Which::Vulkan, r), b = renderOn(Which::Reference, r);
        EXPECT_EQ(compareImages(a, b), "") << samples << " samples, " << gfx::name(t) << ", width " << width;
      }
}

// Random triangles in polygon mode Line (some crossing the near/far planes or the viewport), every cull
// mode, 1 and 4 samples: identical bytes.
TEST(LinesAgree, RandomPolygonModeLine) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<float> u(-1.4f, 1.4f), z(-0.2f, 1.2f);
  for (uint32_t samples : {1u, 4u})
    for (gfx::CullMode cull : {gfx::CullMode::None, gfx::CullMode::Back, gfx::CullMode::Front}) {
      DrawRequest r = makeRequest(64, 48, Blend::Additive, samples);
      r.desc.raster.polygon = gfx::PolygonMode::Line;
      r.desc.raster.cull = cull;
      for (int i = 0; i < 3 * 40; ++i) r.vertices.push_back({{u(rng), u(rng), z(rng), 1.0f}, stepColor(40)});
      const Image a = renderOn(Which::Vulkan, r), b = renderOn(Which::Reference, r);
      EXPECT_EQ(compareImages(a, b), "") << samples << " samples, cull " << gfx::name(cull);
    }
}

RTR_RULES_INSTANTIATE(Lines);

} // namespace
} // namespace rtr::rules
