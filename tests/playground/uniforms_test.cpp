// Each Shadertoy input, written into pixels by a tiny shader and read back exactly. The float target
// (R16G16B16A16_SFLOAT) holds every value used here exactly (integers below 2048, multiples of 1/4 or 1/2
// in range), so each check is an exact equality. Alpha is always 1 in the Image pass (opaque canvas), so
// the shaders use rgb only.
#include "playground_support.h"

#include <gtest/gtest.h>

namespace rtr::test {
namespace {

using playground::HeadlessClock;

HeadlessClock tiny(int w, int h) {
  HeadlessClock c;
  c.width = w;
  c.height = h;
  return c;
}

void expectPixel(const Image& im, int x, int y, float r, float g, float b) {
  ASSERT_FALSE(im.empty());
  EXPECT_EQ(im.channel(x, y, 0), r) << "pixel (" << x << ", " << y << ") red";
  EXPECT_EQ(im.channel(x, y, 1), g) << "pixel (" << x << ", " << y << ") green";
  EXPECT_EQ(im.channel(x, y, 2), b) << "pixel (" << x << ", " << y << ") blue";
}

class Uniforms : public PlaygroundVkTest {};

TEST_F(Uniforms, ResolutionIsWidthHeightAndOne) {
  Image im = render("void mainImage(out vec4 c, in vec2 p) { c = vec4(iResolution, 0.0); }", tiny(7, 5));
  expectPixel(im, 0, 0, 7, 5, 1);
  expectPixel(im, 6, 4, 7, 5, 1);
}

TEST_F(Uniforms, TimeIsStartPlusFrameOverFps) {
  HeadlessClock c = tiny(2, 2);
  c.startTime = 0.5;
  c.fps = 4;
  c.frames = 4; // last frame i = 3: iTime = 0.5 + 3/4
  Image im =
      render("void mainImage(out vec4 c, in vec2 p) { c = vec4(iTime, iTimeDelta, iFrameRate, 0.0); }", c);
  expectPixel(im, 1, 1, 1.25f, 0.25f, 4.0f);
}

TEST_F(Uniforms, TimeDefaultsToTheGivenStartOnOneFrame) {
  HeadlessClock c = tiny(2, 2);
  c.startTime = 2.75;
  Image im = render(
      "void mainImage(out vec4 c, in vec2 p) { c = vec4(iTime, float(iFrame), iTimeDelta * 60.0, 0.0); }", c);
  expectPixel(im, 0, 0, 2.75f, 0.0f, 1.0f); // default fps 60
}

TEST_F(Uniforms, FrameAfterNFramesIsNMinusOne) {
  HeadlessClock c = tiny(2, 2);
  c.frames = 10;
  Image im = render("void mainImage(out vec4 c, in vec2 p) { c = vec4(float(iFrame), 0.0, 0.0, 0.0); }", c);
  expectPixel(im, 0, 1, 9.0f, 0.0f, 0.0f);
}

TEST_F(Uniforms, MouseIsPassedAsGiven) {
  HeadlessClock c = tiny(2, 1);
  c.mouse = {12.5f, 3.0f, -4.0f, -7.5f}; // a released drag: zw negated, as Shadertoy does
  Image im = render("void mainImage(out vec4 c, in vec2 p) { c = p.x < 1.0 ? vec4(iMouse.xy, 0.0, 0.0) : "
                    "vec4(iMouse.zw, 0.0, 0.0); }",
                    c);
  expectPixel(im, 0, 0, 12.5f, 3.0f, 0.0f);
  expectPixel(im, 1, 0, -4.0f, -7.5f, 0.0f);
}

const char* kDateShader =
    "void mainImage(out vec4 c, in vec2 p) {\n"
    "  c = p.x < 1.0 ? vec4(iDate.xyz, 0.0) : vec4(floor(iDate.w / 60.0), mod(iDate.w, 60.0), 0.0, 0.0);\n"
    "}\n";

TEST_F(Uniforms, DateIsYearMonthFromZeroDaySecondsAdvancedByTime) {
  HeadlessClock c = tiny(2, 1);
  auto d = playground::parseDate("2024-03-05T01:02:03");
  ASSERT_TRUE(d.ok());
  c.date = *d;
  c.startTime = 2.5; // 01:02:05.5 = 3725.5 s since midnight
  Image im = render(kDateShader, c);
  expectPixel(im, 0, 0, 2024, 2, 5); // March is month 2
  expectPixel(im, 1, 0, 62, 5.5f, 0);
}

TEST_F(Uniforms, DateDefaultsToTheFixedEpochAndRollsOverMidnight) {
  Image first = render(kDateShader, tiny(2, 1));
  expectPixel(first, 0, 0, 2000, 0, 1);
  expectPixel(first, 1, 0, 0, 0, 0);
  HeadlessClock c = tiny(2, 1);
  c.date = {2023, 12, 31, 86399.0};
  c.startTime = 1.5;
  Image next = render(kDateShader, c);
  expectPixel(next, 0, 0, 2024, 0, 1);
  expectPixel(next, 1, 0, 0, 0.5f, 0);
}

TEST_F(Uniforms, UnboundChannelsReadOpaqueBlackWithZeroResolutionAndTime) {
  Image im = render("void mainImage(out vec4 c, in vec2 p) {\n"
                    "  vec2 uv = p / iResolution.xy;\n"
                    "  vec4 t0 = texture(iChannel0, uv), t3 = texture(iChannel3, uv);\n"
                    "  vec4 f1 = texelFetch(iChannel1, ivec2(0), 0), f2 = texture(iChannel2, uv);\n"
                    "  if (p.x < 1.0) c = vec4(t0.r + t0.g + t0.b + t3.r + t3.g + t3.b + f1.r + f2.g, t0.a + "
                    "t3.a, f1.a + f2.a, 0);\n"
                    "  else if (p.x < 2.0) c = vec4(iChannelResolution[0] + iChannelResolution[1] + "
                    "iChannelResolution[2] + iChannelResolution[3], 0);\n"
                    "  else c = vec4(iChannelTime[0] + iChannelTime[1] + iChannelTime[2] + iChannelTime[3], "
                    "iSampleRate - 44000.0, 0, 0);\n"
                    "}\n",
                    tiny(3, 1));
  expectPixel(im, 0, 0, 0, 2, 2);
  expectPixel(im, 1, 0, 0, 0, 0);
  expectPixel(im, 2, 0, 0, 100, 0); // iSampleRate 44100
}

TEST_F(Uniforms, FragCoordHasItsOriginAtTheBottomLeftPixelCentre) {
  const int w = 4, h = 3;
  Image im = render("void mainImage(out vec4 c, in vec2 p) { c = vec4(p, 0.0, 0.0); }", tiny(w, h));
  // The image's bottom row (y = h - 1, rows are stored top first) is Shadertoy's first row.
  expectPixel(im, 0, h - 1, 0.5f, 0.5f, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) expectPixel(im, x, y, x + 0.5f, (h - 1 - y) + 0.5f, 0);
}

TEST_F(Uniforms, OldShaderNamesAreAccepted) {
  HeadlessClock c = tiny(1, 1);
  c.startTime = 3.0;
  Image im = render("void mainImage(out vec4 c, in vec2 p) { c = vec4(iGlobalTime, texture2D(iChannel0, "
                    "vec2(0.5)).a, 0, 0); }",
                    c);
  expectPixel(im, 0, 0, 3, 1, 0);
}

TEST_F(Uniforms, UnormTargetStoresTheColourUnencodedWithOpaqueAlpha) {
  Image im = render("void mainImage(out vec4 c, in vec2 p) { c = vec4(0.2, 0.4, 0.8, 0.0); }", tiny(2, 2),
                    gfx::ColorFormat::RGBA8_UNORM);
  ASSERT_EQ(im.type, PixelType::U8);
  EXPECT_EQ(im.u8[im.index(1, 1, 0)], 51);
  EXPECT_EQ(im.u8[im.index(1, 1, 1)], 102);
  EXPECT_EQ(im.u8[im.index(1, 1, 2)], 204);
  EXPECT_EQ(im.u8[im.index(1, 1, 3)], 255) << "the Image pass is shown opaque, whatever alpha it writes";
}

TEST_F(Uniforms, SrgbTargetEncodesOnStore) {
  // linearToSrgb(0.2) * 255 = 123.55; Vulkan allows the conversion a small error, so within one level.
  Image im = render("void mainImage(out vec4 c, in vec2 p) { c = vec4(0.2, 0.0, 1.0, 1.0); }", tiny(1, 1),
                    gfx::ColorFormat::RGBA8_SRGB);
  ASSERT_EQ(im.type, PixelType::U8);
  EXPECT_NEAR(im.u8[0], 124, 1);
  EXPECT_EQ(im.u8[1], 0);
  EXPECT_EQ(im.u8[2], 255);
}

} // namespace
} // namespace rtr::test
