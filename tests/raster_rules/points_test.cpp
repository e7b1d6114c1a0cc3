// Points on both backends (lavapipe 22.3.6 and the reference): gl_PointSize squares around the point
// (sizes below 1 draw as 1), the left/top boundary covered and the right/bottom not, points partly
// off-screen (22.3.6 clips points against z only), points outside the depth range dropped, polygon mode
// Point (each triangle's vertices; shared vertices drawn twice), 4x MSAA. Expectations: line_expect.h
// addPoint (exact: positions and sizes on the 1/256 grid); coverage counted with additive blending.
// Random draws: both backends must agree byte for byte.
#include "line_expect.h"
#include "rules_support.h"

#include <random>

namespace rtr::rules {
namespace {

DrawRequest pointRequest(uint32_t w, uint32_t h, uint32_t samples) {
  DrawRequest r = makeRequest(w, h, Blend::Additive, samples);
  r.desc.inputAssembly.topology = gfx::PrimitiveTopology::PointList;
  return r;
}

class Points : public RulesTest {};

struct P {
  glm::dvec2 at;
  float size;
};

void addAll(DrawRequest& r, Expected& e, const std::vector<P>& points, glm::vec4 color) {
  for (const P& p : points) {
    r.vertices.push_back(vertexAt(r, p.at, color, p.size));
    addPoint(e, p.at, p.size);
  }
}

// Size 1 at a centre covers that pixel; on a vertical pixel edge x = 4 the square [3.5, 4.5) takes the
// pixel on the left (centre 3.5 on its left boundary); on a corner (9, 3) the pixel up-left (8, 2).
// Larger sizes, odd and even, at centres, edges and corners; 0.5 draws as 1.
TEST_P(Points, SquaresAroundThePointWithTopLeftBoundaries) {
  DrawRequest r = pointRequest(32, 32, 1);
  Expected e = makeExpected(32, 32, 1);
  addAll(r, e,
         {{{1.5, 1.5}, 1},
          {{4.0, 1.5}, 1},
          {{6.5, 2.0}, 1},
          {{9.0, 3.0}, 1},
          {{12.25, 1.75}, 1},
          {{3.0, 8.0}, 3},
          {{10.5, 8.5}, 3},
          {{18.0, 8.0}, 4},
          {{26.5, 8.5}, 4},
          {{4.0, 16.5}, 2},
          {{12.5, 16.5}, 2},
          {{20.0, 20.0}, 7},
          {{28.5, 28.5}, 0.5f},
          {{5.125, 26.875}, 2.5f}},
         kCount);
  const Image im = render(r);
  EXPECT_EQ(compareExpected(im, e, 1, 110), "");
  ASSERT_FALSE(im.empty());
  EXPECT_EQ(im.u8[im.index(3, 1, 0)], 1); // (4.0, 1.5): the left pixel
  EXPECT_EQ(im.u8[im.index(8, 2, 0)], 1); // (9, 3): the up-left pixel
}

// Points whose square sticks out of the target, centres inside and outside it: the visible part draws
// (the centre at x = -1 with size 6 still covers columns 0 and 1).
TEST_P(Points, PartlyOffScreenPointsDrawTheirVisiblePart) {
  DrawRequest r = pointRequest(32, 32, 1);
  Expected e = makeExpected(32, 32, 1);
  addAll(r, e,
         {{{-1.0, 5.0}, 6},
          {{0.5, 12.5}, 4},
          {{31.5, 2.0}, 5},
          {{33.0, 20.0}, 8},
          {{16.0, -2.0}, 7},
          {{20.5, 31.0}, 3},
          {{-0.5, -0.5}, 4},
          {{33.5, 33.5}, 6}},
         kCount);
  EXPECT_EQ(compareExpected(render(r), e, 1, 40), "");
}

// Snapping rounds halves away from zero (llvmpipe's util_iround), not to even as for triangles: a size-1
// point at x = 2 + 1/512 has x - 1/2 = 384.5/256, rounded up to 385/256, so its square starts right of
// pixel 1's centre and covers pixel 2 (ties to even would give pixel 1). Likewise in y. At 6 - 1/512 both
// rules round to 1408/256 (pixel 5).
TEST_P(Points, SnappingRoundsHalvesAwayFromZero) {
  DrawRequest r = pointRequest(16, 16, 1);
  r.vertices.push_back(vertexAt(r, {2.0 + 1.0 / 512, 2.5}, kCount));
  r.vertices.push_back(vertexAt(r, {4.5, 4.0 + 1.0 / 512}, kCount));
  r.vertices.push_back(vertexAt(r, {6.0 - 1.0 / 512, 6.5}, kCount));
  const Image im = render(r);
  EXPECT_EQ(compareChannel(im, 0,
                           [](uint32_t x, uint32_t y) {
                             return (x == 2 && y == 2) || (x == 4 && y == 4) || (x == 5 && y == 6) ? 1 : 0;
                           }),
            "");
}

// z outside [0, w] removes the point (near/far clipping); inside it draws.
TEST_P(Points, PointsOutsideTheDepthRangeAreDropped) {
  DrawRequest r = pointRequest(16, 16, 1);
  r.vertices.push_back(vertexAt(r, {3.5, 3.5}, kCount, 3.0f, -0.01f));
  r.vertices.push_back(vertexAt(r, {8.5, 8.5}, kCount, 3.0f, 1.01f));
  r.vertices.push_back(vertexAt(r, {12.5, 12.5}, kCount, 3.0f, 1.0f));
  Expected e = makeExpected(16, 16, 1);
  addPoint(e, {12.5, 12.5}, 3.0);
  EXPECT_EQ(compareExpected(render(r), e, 1, 9), "");
}

// 4x MSAA: the squares at the standard sample locations (64/255 per hit, exact resolve).
TEST_P(Points, MultisampledPointsCoverSamplesInTheirSquare) {
  DrawRequest r = pointRequest(32, 32, 4);
  Expected e = makeExpected(32, 32, 4);
  addAll(r, e,
         {{{1.5, 1.5}, 1},
          {{4.0, 1.5}, 1},
          {{6.5, 2.0}, 1},
          {{9.0, 3.0}, 1},
          {{5.25, 12.125}, 1},
          {{2.0, 6.0}, 3},
          {{12.5, 12.5}, 2},
          {{20.375, 20.625}, 3.5f},
          {{-0.75, 25.0}, 3}},
         glm::vec4(64.0f / 255.0f));
  EXPECT_EQ(compareExpected(render(r), e, 64, 20), "");
}

// Polygon mode Point: every triangle's three vertices. A strip's inner vertices belong to two or three
// triangles and are drawn that many times.
TEST_P(Points, PolygonModePointDrawsEveryVertex) {
  DrawRequest r = makeRequest(32, 32, Blend::Additive, 1);
  r.desc.raster.polygon = gfx::PolygonMode::Point;
  r.desc.inputAssembly.topology = gfx::PrimitiveTopology::TriangleStrip;
  const glm::dvec2 v[5] = {{2.5, 2.5}, {2.5, 20.5}, {12.5, 2.5}, {12.5, 20.5}, {24.5, 6.5}};
  const float size[5] = {1, 3, 2, 4, 5};
  const int uses[5] = {1, 2, 3, 2, 1}; // strip triangles (0,1,2), (2,1,3), (2,3,4)
  Expected e = makeExpected(32, 32, 1);
  for (int i = 0; i < 5; ++i) {
    r.vertices.push_back(vertexAt(r, v[i], kCount, size[i]));
    for (int k = 0; k < uses[i]; ++k) addPoint(e, v[i], size[i]);
  }
  EXPECT_EQ(compareExpected(render(r), e, 1, 40), "");
}

// Random points (positions on the 1/64 px grid, some off-screen or outside the depth range; random sizes)
// at 1 and 4 samples, and random triangles in polygon mode Point (vertices off-screen and crossing the
// near plane, all cull modes): identical bytes on both backends.
TEST(PointsAgree, RandomPointsAndPolygonModePoint) {
  std::mt19937 rng(31);
  std::uniform_int_distribution<int> grid(-8 * 64, 72 * 64);
  std::uniform_real_distribution<float> size(0.25f, 9.0f), z(-0.1f, 1.1f), u(-1.3f, 1.3f);
  for (uint32_t samples : {1u, 4u}) {
    DrawRequest r = pointRequest(64, 64, samples);
    for (int i = 0; i < 200; ++i) {
      ClipVertex v = vertexAt(r, {grid(rng) / 64.0, grid(rng) / 64.0}, glm::vec4(40.0f / 255.0f), size(rng));
      v.position.z = z(rng);
      r.vertices.push_back(v);
    }
    EXPECT_EQ(compareImages(renderOn(Which::Vulkan, r), renderOn(Which::Reference, r)), "") << samples;
    for (gfx::CullMode cull : {gfx::CullMode::None, gfx::CullMode::Back}) {
      DrawRequest p = makeRequest(64, 64, Blend::Additive, samples);
      p.desc.raster.polygon = gfx::PolygonMode::Point;
      p.desc.raster.cull = cull;
      for (int i = 0; i < 3 * 60; ++i)
        p.vertices.push_back(
            {{u(rng), u(rng), z(rng) * 1.2f - 0.1f, 1.0f}, glm::vec4(40.0f / 255.0f), size(rng)});
      EXPECT_EQ(compareImages(renderOn(Which::Vulkan, p), renderOn(Which::Reference, p)), "")
          << samples << " samples, polygon mode point, cull " << gfx::name(cull);
    }
  }
}

RTR_RULES_INSTANTIATE(Points);

} // namespace
} // namespace rtr::rules
