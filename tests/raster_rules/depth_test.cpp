// Depth precision near the far plane (note §2.4.4 z-buffer, §4.6.2 depth precision): a D32_SFLOAT
// buffer with the depth test Less must keep values 1 ulp apart (2^-24 just below 1) apart, a tie must
// keep the first triangle, z = 1 must lose against the cleared 1, and two triangles whose float32
// depths coincide although their view distances differ must resolve as the float32 values say.
// Expectations: float32 values computed here (constant-depth triangles interpolate to their vertex depth
// exactly; the sloped case uses dyadic slopes whose pixel-centre values are exact). Tolerance: none.
#include "rules_support.h"

#include <cmath>

namespace rtr::rules {
namespace {

const glm::vec4 kRed(1, 0, 0, 1), kGreen(0, 1, 0, 1);

DrawRequest depthRequest() {
  DrawRequest r = makeRequest(32, 32, Blend::Off);
  r.desc.targets.depth = gfx::DepthFormat::D32_SFLOAT;
  r.desc.depthStencil.depthTest = true;
  r.desc.depthStencil.depthWrite = true;
  r.desc.depthStencil.depthCompare = gfx::CompareOp::Less;
  r.clearDepth = 1.0f;
  return r;
}

// A rectangle of rows [y0, y1) across the target at depth z (clip w = 1, or the given clip z and w).
void addBand(DrawRequest& r, double y0, double y1, float zClip, float w, glm::vec4 color) {
  const double x0 = 0, x1 = r.width;
  const glm::dvec2 p[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  for (int i : {0, 1, 2, 0, 2, 3}) {
    glm::vec4 c = clipAt(r, p[i].x, p[i].y, 0.0f, w);
    c.z = zClip;
    r.vertices.push_back({c, color});
  }
}

// Expected colour of a band where a red triangle at `a` is drawn first and a green one at `b` second.
int expectedRed(float a, float b) {
  return a < 1.0f && !(b < a) ? 255 : 0;
}
int expectedGreen(float a, float b) {
  return b < 1.0f && b < std::min(a, 1.0f) ? 255 : 0;
}

class Depth : public RulesTest {};

TEST_P(Depth, OneUlpNearTheFarPlane) {
  const float one = 1.0f, below = std::nextafter(1.0f, 0.0f), below2 = std::nextafter(below, 0.0f);
  ASSERT_EQ(double(one) - double(below), std::ldexp(1.0, -24));
  struct Band {
    float a, b;
  };
  const Band bands[] = {{below, below2}, {below, below}, {below2, below},
                        {one, below},    {one, one},     {below2, below2}};
  DrawRequest r = depthRequest();
  const int rows = 4;
  for (size_t i = 0; i < std::size(bands); ++i) addBand(r, i * rows, (i + 1) * rows, bands[i].a, 1.0f, kRed);
  for (size_t i = 0; i < std::size(bands); ++i)
    addBand(r, i * rows, (i + 1) * rows, bands[i].b, 1.0f, kGreen);
  const Image im = render(r);
  ASSERT_FALSE(im.empty());
  auto band = [&](uint32_t y) -> const Band* {
    return y / rows < std::size(bands) ? &bands[y / rows] : nullptr;
  };
  EXPECT_EQ(
      compareChannel(im, 0,
                     [&](uint32_t, uint32_t y) { return band(y) ? expectedRed(band(y)->a, band(y)->b) : 0; }),
      "");
  EXPECT_EQ(
      compareChannel(
          im, 1, [&](uint32_t, uint32_t y) { return band(y) ? expectedGreen(band(y)->a, band(y)->b) : 0; }),
      "");
  // Stated directly: band 0 green (1 ulp nearer), band 1 red (tie), band 3 green (z = 1 never passes).
  EXPECT_EQ(im.u8[im.index(5, 1, 1)], 255);
  EXPECT_EQ(im.u8[im.index(5, 5, 0)], 255);
  EXPECT_EQ(im.u8[im.index(5, 13, 1)], 255);
  EXPECT_EQ(im.u8[im.index(5, 17, 0)] + im.u8[im.index(5, 17, 1)], 0) << "band 4: both at z = 1";
}

// Perspective depth z_ndc = z_clip / w with near 1, far 100 (Vulkan [0, 1] depth): near the far plane a
// view distance step of 2^-17 changes z_ndc by ~1e-9, far below its ulp 2^-24, so nearby distances may or
// may not map to distinct float32 depths. The bands pair a farther red
// triangle with a nearer green one; green wins exactly where float32 tells the two depths apart.
TEST_P(Depth, PerspectiveDepthPrecisionNearFar) {
  const float n = 1.0f, f = 100.0f;
  auto clipZ = [&](float d) { return f / (f - n) * d - n * f / (f - n); }; // view distance d = -z_view = w
  DrawRequest r = depthRequest();
  struct Band {
    float dRed, dGreen, zRed, zGreen;
  };
  std::vector<Band> bands;
  int distinct = 0, merged = 0;
  for (int i = 0; i < 8; ++i) {
    // The expectation must not depend on how the device divides: keep the first candidate pair for which
    // z / w and z * (1 / w) round to the same float for both triangles.
    bool found = false;
    for (int j = 0; j < 64 && !found; ++j) {
      const float dRed = 99.0f + 0.1f * float(i) + 0.0009765625f * float(j); // 2^-10 steps
      // 1, 8, 256 or 2048 float32 steps (2^-17 at 99) nearer: the first two are far below one depth ulp.
      const int steps[] = {1, 8, 256, 2048};
      const float dGreen = dRed - std::ldexp(1.0f, -17) * float(steps[i % 4]);
      const float zr = clipZ(dRed), zg = clipZ(dGreen);
      const Band b{dRed, dGreen, zr / dRed, zg / dGreen};
      if (b.zRed != zr * (1.0f / dRed) || b.zGreen != zg * (1.0f / dGreen)) continue;
      (b.zGreen < b.zRed ? distinct : merged)++;
      bands.push_back(b);
      found = true;
    }
    ASSERT_TRUE(found) << "band " << i << ": no candidate depths whose division is rounding-independent";
  }
  EXPECT_GT(distinct, 0);
  EXPECT_GT(merged, 0) << "the case is meant to include depths float32 cannot tell apart";
  for (size_t i = 0; i < bands.size(); ++i)
    addBand(r, i * 4.0, i * 4.0 + 4.0, clipZ(bands[i].dRed), bands[i].dRed, kRed);
  for (size_t i = 0; i < bands.size(); ++i)
    addBand(r, i * 4.0, i * 4.0 + 4.0, clipZ(bands[i].dGreen), bands[i].dGreen, kGreen);
  const Image im = render(r);
  ASSERT_FALSE(im.empty());
  EXPECT_EQ(
      compareChannel(
          im, 1, [&](uint32_t, uint32_t y) { return expectedGreen(bands[y / 4].zRed, bands[y / 4].zGreen); }),
      "");
  EXPECT_EQ(
      compareChannel(
          im, 0, [&](uint32_t, uint32_t y) { return expectedRed(bands[y / 4].zRed, bands[y / 4].zGreen); }),
      "");
  RecordProperty("merged_bands", merged);
}

// A sloped red triangle pair, z = z0 + x * 2^-20 (x in pixels, exact at every centre), drawn first; then a
// constant green one at c. Green wins where c < z(centre): at c = z0 + 16.25 * 2^-20 from x = 16 on; at
// c = z0 + 16.5 * 2^-20 (exactly the centre value of column 16, a tie under Less) from x = 17 on.
TEST_P(Depth, SlopedAgainstConstantAtCentreTies) {
  const double z0 = 1.0 - std::ldexp(1.0, -10), step = std::ldexp(1.0, -20);
  for (double k : {16.25, 16.5}) {
    DrawRequest r = depthRequest();
    const glm::dvec2 p[4] = {{0, 0}, {32, 0}, {32, 32}, {0, 32}};
    for (int i : {0, 1, 2, 0, 2, 3}) {
      glm::vec4 c = clipAt(r, p[i].x, p[i].y);
      c.z = float(z0 + p[i].x * step);
      r.vertices.push_back({c, kRed});
    }
    addBand(r, 0, 32, float(z0 + k * step), 1.0f, kGreen);
    SCOPED_TRACE("c = z0 + " + std::to_string(k) + " * 2^-20");
    const Image im = render(r);
    ASSERT_FALSE(im.empty());
    const double c = z0 + k * step;
    EXPECT_EQ(
        compareChannel(im, 1, [&](uint32_t x, uint32_t) { return c < z0 + (x + 0.5) * step ? 255 : 0; }), "");
  }
}

RTR_RULES_INSTANTIATE(Depth);

} // namespace
} // namespace rtr::rules
