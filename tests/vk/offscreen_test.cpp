// vk::OffscreenTarget: refuses sizes and sample counts the device cannot render with an Error naming the
// problem, and a cleared target reads back exactly the clear colour as the target format stores it
// (sRGB-encoded for RGBA8_SRGB, also through a 4x multisample resolve). Zero validation messages (fixture).
#include "support/vk_fixture.h"
#include "vk/offscreen.h"

#include <cmath>
#include <gtest/gtest.h>
#include <string>

namespace rtr::vk {
namespace {

using Offscreen = test::VkTest;

std::string errorOf(const Context& ctx, const OffscreenInfo& info) {
  auto t = OffscreenTarget::create(ctx, info);
  return t.ok() ? std::string() : t.error().message;
}

void expectMentions(const std::string& message, std::initializer_list<std::string> parts) {
  EXPECT_FALSE(message.empty()) << "creation succeeded";
  for (const auto& p : parts)
    EXPECT_NE(message.find(p), std::string::npos) << "'" << message << "' lacks '" << p << "'";
  EXPECT_EQ(message.find('\n'), std::string::npos) << "an Error is one line: " << message;
}

TEST_F(Offscreen, RefusesEmptySizes) {
  expectMentions(errorOf(ctx(), {0, 0}), {"0x0", "out of range"});
  expectMentions(errorOf(ctx(), {0, 16}), {"0x16", "out of range"});
  expectMentions(errorOf(ctx(), {16, 0}), {"16x0", "out of range"});
}

TEST_F(Offscreen, RefusesSizesAboveMaxImageDimension2D) {
  const uint32_t maxDim = ctx().properties().limits.maxImageDimension2D;
  const std::string over = std::to_string(maxDim + 1), max = std::to_string(maxDim);
  expectMentions(errorOf(ctx(), {maxDim + 1, 4}), {over + "x4", "out of range", max});
  expectMentions(errorOf(ctx(), {4, maxDim + 1}), {"4x" + over, "out of range", max});
}

TEST_F(Offscreen, RefusesSampleCountsTheDeviceDoesNotOffer) {
  for (int s : ctx().framebufferSampleCounts())
    ASSERT_TRUE(s != 2 && s != 8) << "device offers " << s << " samples";
  for (int samples : {2, 8, 3, 0}) {
    OffscreenInfo info{8, 8};
    info.samples = samples;
    expectMentions(errorOf(ctx(), info), {std::to_string(samples) + " samples", "not offered"});
  }
}

// The sRGB transfer function (IEC 61966-2-1), decoding an 8-bit code to linear.
double srgbToLinear(int code) {
  const double c = code / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

struct Cleared {
  rtr::Image image;
  bool ok = false;
};

Cleared clearAndRead(const Context& ctx, const OffscreenInfo& info, const glm::vec4& color) {
  auto t = OffscreenTarget::create(ctx, info);
  EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().message);
  if (!t.ok()) return {};
  auto ran = ctx.submitNow([&](VkCommandBuffer cmd) {
    t->begin(cmd, color);
    t->end(cmd);
    t->recordReadback(cmd);
  });
  EXPECT_TRUE(ran.ok()) << (ran.ok() ? "" : ran.error().message);
  if (!ran.ok()) return {};
  return {t->readback(), true};
}

// Every pixel equals `want` exactly (threshold: 0 codes of difference), reporting the first mismatch.
void expectEveryPixelU8(const rtr::Image& im, const int (&want)[4]) {
  ASSERT_EQ(im.type, PixelType::U8);
  int mismatches = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      for (int c = 0; c < 4; ++c)
        if (im.u8[im.index(x, y, c)] != want[c] && mismatches++ == 0)
          ADD_FAILURE() << "pixel (" << x << "," << y << ") channel " << c << " = "
                        << int(im.u8[im.index(x, y, c)]) << ", want " << want[c];
  EXPECT_EQ(mismatches, 0);
}

TEST_F(Offscreen, FourSampleSrgbTargetReadsBackTheEncodedClearColour) {
  // Codes chosen first, the clear colour is their exact linear value, so the correctly rounded encoding
  // is the code itself with no rounding tie anywhere near. Alpha is stored linearly: 0.6 * 255 = 153.
  const int codes[4] = {64, 128, 200, 153};
  const glm::vec4 linear(float(srgbToLinear(codes[0])), float(srgbToLinear(codes[1])),
                         float(srgbToLinear(codes[2])), 0.6f);
  OffscreenInfo info{17, 9}; // odd sizes: a row pitch mistake shows
  info.samples = 4;
  info.depth = gfx::DepthFormat::D32_SFLOAT_S8_UINT;
  auto r = clearAndRead(ctx(), info, linear);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.image.width, 17);
  EXPECT_EQ(r.image.height, 9);
  EXPECT_TRUE(r.image.srgb);
  expectEveryPixelU8(r.image, codes);
}

TEST_F(Offscreen, SingleSampleUnormTargetStoresValuesAsWritten) {
  OffscreenInfo info{5, 3};
  info.color = gfx::ColorFormat::RGBA8_UNORM;
  info.depth = gfx::DepthFormat::None;
  auto r = clearAndRead(ctx(), info, {0.2f, 0.4f, 0.6f, 0.8f}); // x 255 = 51, 102, 153, 204
  ASSERT_TRUE(r.ok);
  EXPECT_FALSE(r.image.srgb);
  expectEveryPixelU8(r.image, {51, 102, 153, 204});
}

TEST_F(Offscreen, FloatTargetKeepsValuesOutsideZeroToOne) {
  OffscreenInfo info{4, 4};
  info.color = gfx::ColorFormat::RGBA16_SFLOAT;
  info.samples = 4;
  const glm::vec4 clear(0.5f, -1.0f, 2.0f, 0.25f); // all exact in half precision
  auto r = clearAndRead(ctx(), info, clear);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.image.type, PixelType::F32);
  int mismatches = 0;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 4; ++c) mismatches += r.image.f32[r.image.index(x, y, c)] != clear[c];
  EXPECT_EQ(mismatches, 0);
}

} // namespace
} // namespace rtr::vk
