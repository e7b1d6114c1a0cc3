// The reference framebuffer: validation, per-sample addressing, the format conversions (against the
// IEC 61966-2-1 formulas written out here, and hand-computed bytes), clears, write masks and the resolve.
#include "reference/framebuffer.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <glm/gtc/packing.hpp>
#include <gtest/gtest.h>
#include <limits>

namespace rtr::ref {
namespace {

using gfx::ColorFormat;

// The sRGB curves as the standard writes them, in double (independent of framebuffer.cpp).
double srgbEncodeFormula(double v) {
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}
double srgbDecodeFormula(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
int srgbByteFormula(float v) {
  const double c = v > 0.0f ? (v < 1.0f ? double(v) : 1.0) : 0.0;
  return int(std::floor(srgbEncodeFormula(c) * 255.0 + 0.5));
}

float fromBits(uint32_t b) {
  float f;
  std::memcpy(&f, &b, 4);
  return f;
}
uint32_t toBits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

Framebuffer make(uint32_t w, uint32_t h, uint32_t samples, ColorFormat f,
                 gfx::DepthFormat depth = gfx::DepthFormat::None) {
  FramebufferDesc d;
  d.width = w;
  d.height = h;
  d.samples = samples;
  d.color[0] = f;
  d.depth = depth;
  auto fb = Framebuffer::create(d);
  EXPECT_TRUE(fb.ok()) << fb.error().message;
  return std::move(fb).value();
}

void expectOneLineError(const FramebufferDesc& d, const char* fragment) {
  auto fb = Framebuffer::create(d);
  ASSERT_FALSE(fb.ok());
  const std::string& m = fb.error().message;
  EXPECT_NE(m.find(fragment), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

TEST(Framebuffer, CreateRejectsWhatTheReferenceDoesNotOffer) {
  FramebufferDesc d;
  d.width = 0;
  d.height = 4;
  expectOneLineError(d, "size 0x4");
  d.width = 16385;
  expectOneLineError(d, "16385x4");
  d.width = 4;
  d.height = 16385;
  expectOneLineError(d, "4x16385");
  d.height = 4;
  d.samples = 2;
  expectOneLineError(d, "2 samples");
  d.samples = 8;
  expectOneLineError(d, "8 samples");
  d.samples = 4;
  d.colorCount = 5;
  expectOneLineError(d, "5 colour targets");
  d.colorCount = 2;
  d.color[1] = ColorFormat::Count;
  expectOneLineError(d, "colour target 1");
  d.color[1] = ColorFormat::RGBA8_UNORM;
  d.depth = gfx::DepthFormat::Count;
  expectOneLineError(d, "depth format");
}

TEST(Framebuffer, CreateAcceptsTheLimitsAndNoColour) {
  FramebufferDesc d;
  d.width = 16384;
  d.height = 1;
  d.samples = 4;
  EXPECT_TRUE(Framebuffer::create(d).ok());
  d.width = 1;
  d.colorCount = 0;
  d.depth = gfx::DepthFormat::D32_SFLOAT_S8_UINT;
  auto fb = Framebuffer::create(d);
  ASSERT_TRUE(fb.ok());
  fb->clearDepthStencil(0.25f, 7);
  EXPECT_EQ(fb->depth(0, 0, 3), 0.25f);
  EXPECT_EQ(fb->stencil(0, 0, 3), 7);
}

TEST(Framebuffer, SrgbDecodeTableMatchesTheFormulaForAll256Bytes) {
  for (int c = 0; c < 256; ++c) EXPECT_NEAR(decodeSrgb8(uint8_t(c)), srgbDecodeFormula(c / 255.0), 1e-7) << c;
  // Hand-checked values: the linear segment, the midpoint, the ends.
  EXPECT_NEAR(decodeSrgb8(10), 10.0 / 255.0 / 12.92, 1e-9);
  EXPECT_NEAR(decodeSrgb8(128), 0.2158605, 1e-7);
  EXPECT_EQ(decodeSrgb8(0), 0.0f);
  EXPECT_EQ(decodeSrgb8(255), 1.0f);
}

TEST(Framebuffer, SrgbRoundTripsAll256Bytes) {
  for (int c = 0; c < 256; ++c) EXPECT_EQ(encodeSrgb8(decodeSrgb8(uint8_t(c))), c) << c;
}

TEST(Framebuffer, SrgbEncodeHandValues) {
  EXPECT_EQ(encodeSrgb8(0.5f), 188); // 1.055 * 0.5^(1/2.4) - 0.055 = 0.73536 -> 187.52
  EXPECT_EQ(encodeSrgb8(0.001f), 3); // linear segment: 0.001 * 12.92 * 255 = 3.29
  EXPECT_EQ(encodeSrgb8(0.2158605f), 128);
  EXPECT_EQ(encodeSrgb8(1.0f), 255);
  EXPECT_EQ(encodeSrgb8(7.0f), 255); // clamped
  EXPECT_EQ(encodeSrgb8(-0.5f), 0);  // clamped
  EXPECT_EQ(encodeSrgb8(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(encodeSrgb8(std::numeric_limits<float>::infinity()), 255);
  EXPECT_EQ(encodeSrgb8(1e-30f), 0);
}

// The fast encoder must equal round(encode(v) * 255) for every float. Checked on a dense sample of [2^-20, 1]
// and on every float within 256 ulps of each byte boundary (where a wrong threshold would show).
TEST(Framebuffer, SrgbEncodeEqualsTheExactFormula) {
  int mismatches = 0;
  for (uint32_t b = toBits(1.0f / 1048576.0f); b <= toBits(1.0f); b += 97) {
    const float v = fromBits(b);
    if (encodeSrgb8(v) != srgbByteFormula(v) && ++mismatches < 10) ADD_FAILURE() << v;
  }
  for (int k = 1; k < 256; ++k) {
    // The exact boundary between bytes k-1 and k: encode(v) * 255 = k - 0.5.
    const float edge = float(srgbDecodeFormula((k - 0.5) / 255.0));
    for (int d = -256; d <= 256; ++d) {
      const float v = fromBits(uint32_t(int64_t(toBits(edge)) + d));
      if (encodeSrgb8(v) != srgbByteFormula(v) && ++mismatches < 10) ADD_FAILURE() << k << " " << v;
    }
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(Framebuffer, Unorm8RoundsToNearest) {
  for (int k = 0; k < 256; ++k) EXPECT_EQ(encodeUnorm8(float(k) / 255.0f), k) << k;
  EXPECT_EQ(encodeUnorm8(0.5f), 128); // 127.5: a tie, to even
  EXPECT_EQ(encodeUnorm8(0.3f), 76);  // 0.3f * 255 is exactly 76.5 in float: a tie, to even
  EXPECT_EQ(encodeUnorm8(0.25f), 64); // 63.75
  EXPECT_EQ(encodeUnorm8(-1.0f), 0);
  EXPECT_EQ(encodeUnorm8(3.0f), 255);
  EXPECT_EQ(encodeUnorm8(std::numeric_limits<float>::quiet_NaN()), 0);
  for (int k = 0; k < 256; ++k) EXPECT_EQ(decodeUnorm8(uint8_t(k)), float(k / 255.0)) << k;
}

TEST(Framebuffer, HalfStoresAreUnclampedHalves) {
  Framebuffer fb = make(2, 2, 1, ColorFormat::RGBA16_SFLOAT);
  fb.store(0, 1, 1, 0, {0.1f, 3.5f, -2.0f, 70000.0f}, gfx::ColorWrite::All);
  const glm::vec4 v = fb.load(0, 1, 1, 0);
  EXPECT_EQ(v.r, 0.0999755859375f); // nearest half to 0.1: 1638/16384
  EXPECT_EQ(v.g, 3.5f);
  EXPECT_EQ(v.b, -2.0f);
  EXPECT_TRUE(std::isinf(v.a)); // above the largest half (65504)
  uint16_t h[4];
  std::memcpy(h, fb.colorBytes(0, 1, 1, 0), 8);
  EXPECT_EQ(h[1], glm::packHalf1x16(3.5f));
}

TEST(Framebuffer, SamplesAreAddressedPixelMajor) {
  Framebuffer fb = make(3, 2, 4, ColorFormat::RGBA8_UNORM);
  fb.clearColor(0, {0, 0, 0, 0});
  fb.store(0, 1, 1, 2, {1, 0, 0, 1}, gfx::ColorWrite::All);
  const uint8_t* base = fb.colorBytes(0, 0, 0, 0);
  // Element ((y * width + x) * samples + s), 4 bytes each: ((1 * 3 + 1) * 4 + 2) * 4 = 72.
  EXPECT_EQ(fb.colorBytes(0, 1, 1, 2) - base, 72);
  EXPECT_EQ(base[72], 255);
  EXPECT_EQ(base[75], 255);
  int nonZero = 0;
  for (int i = 0; i < 3 * 2 * 4 * 4; ++i) nonZero += base[i] != 0;
  EXPECT_EQ(nonZero, 2);
  EXPECT_EQ(fb.load(0, 1, 1, 2), glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(fb.load(0, 1, 1, 1), glm::vec4(0, 0, 0, 0));
}

TEST(Framebuffer, ClearEncodesAsAStore) {
  Framebuffer fb = make(2, 1, 4, ColorFormat::RGBA8_SRGB);
  fb.clearColor(0, {0.5f, 0.0f, 1.0f, 0.5f});
  for (uint32_t s = 0; s < 4; ++s) {
    const uint8_t* p = fb.colorBytes(0, 1, 0, s);
    EXPECT_EQ(p[0], 188); // sRGB-encoded
    EXPECT_EQ(p[1], 0);
    EXPECT_EQ(p[2], 255);
    EXPECT_EQ(p[3], 128); // alpha is linear: 127.5 to even
  }
  EXPECT_NEAR(fb.load(0, 0, 0, 0).r, 0.5029, 1e-4); // decode(188)
}

TEST(Framebuffer, StoreHonoursTheWriteMask) {
  Framebuffer fb = make(1, 1, 1, ColorFormat::RGBA8_UNORM);
  fb.clearColor(0, {0.2f, 0.4f, 0.6f, 0.8f}); // 51, 102, 153, 204
  fb.store(0, 0, 0, 0, {1, 1, 1, 1}, gfx::ColorWrite::R | gfx::ColorWrite::A);
  const uint8_t* p = fb.colorBytes(0, 0, 0, 0);
  EXPECT_EQ(p[0], 255);
  EXPECT_EQ(p[1], 102);
  EXPECT_EQ(p[2], 153);
  EXPECT_EQ(p[3], 255);
  Framebuffer h = make(1, 1, 1, ColorFormat::RGBA16_SFLOAT);
  h.clearColor(0, {1, 2, 3, 4});
  h.store(0, 0, 0, 0, {-1, -1, -1, -1}, gfx::ColorWrite::G);
  EXPECT_EQ(h.load(0, 0, 0, 0), glm::vec4(1, -1, 3, 4));
}

TEST(Framebuffer, ResolveOfUnormAveragesTheStoredBytesRoundingToNearest) {
  Framebuffer fb = make(2, 1, 4, ColorFormat::RGBA8_UNORM);
  const uint8_t px0[4][4] = {{0, 10, 1, 0}, {0, 11, 2, 0}, {0, 12, 2, 0}, {255, 13, 2, 1}};
  for (uint32_t s = 0; s < 4; ++s) std::memcpy(fb.colorBytes(0, 0, 0, s), px0[s], 4);
  for (uint32_t s = 0; s < 4; ++s) std::memset(fb.colorBytes(0, 1, 0, s), 200, 4);
  const Image im = fb.resolve(0);
  ASSERT_EQ(im.type, PixelType::U8);
  EXPECT_FALSE(im.srgb);
  ASSERT_EQ(im.width, 2);
  EXPECT_EQ(im.u8[0], 64); // 255 / 4 = 63.75
  EXPECT_EQ(im.u8[1], 12); // 46 / 4 = 11.5, halves up
  EXPECT_EQ(im.u8[2], 2);  // 7 / 4 = 1.75
  EXPECT_EQ(im.u8[3], 0);  // 1 / 4 = 0.25
  EXPECT_EQ(im.u8[4], 200);

  Framebuffer one = make(1, 1, 1, ColorFormat::RGBA8_UNORM);
  one.clearColor(0, {0.2f, 0.4f, 0.6f, 0.8f});
  EXPECT_EQ(one.resolve(0).u8, (std::vector<uint8_t>{51, 102, 153, 204}));
}

// sRGB colour resolves in linear light (lavapipe, measured: see framebuffer.h); alpha is a byte mean.
TEST(Framebuffer, ResolveOfSrgbAveragesInLinearLight) {
  Framebuffer fb = make(1, 1, 4, ColorFormat::RGBA8_SRGB);
  const uint8_t px[4][4] = {{0, 10, 100, 0}, {0, 11, 150, 0}, {0, 12, 200, 0}, {255, 13, 250, 1}};
  for (uint32_t s = 0; s < 4; ++s) std::memcpy(fb.colorBytes(0, 0, 0, s), px[s], 4);
  const Image im = fb.resolve(0);
  EXPECT_TRUE(im.srgb);
  // One white sample of four over black: linear 0.25 -> 1.055 * 0.25^(1/2.4) - 0.055 = 0.5371 -> 136.96;
  // the byte mean would be 64.
  EXPECT_EQ(im.u8[0], 137);
  for (int c = 1; c < 3; ++c) {
    double mean = 0;
    for (int s = 0; s < 4; ++s) mean += srgbDecodeFormula(px[s][c] / 255.0) / 4;
    EXPECT_EQ(im.u8[c], srgbByteFormula(float(mean))) << c;
  }
  EXPECT_EQ(im.u8[3], 0); // alpha: (0 + 0 + 0 + 1) / 4
  Framebuffer one = make(1, 1, 1, ColorFormat::RGBA8_SRGB);
  one.clearColor(0, {0.5f, 0.0f, 1.0f, 0.5f});
  EXPECT_EQ(one.resolve(0).u8, (std::vector<uint8_t>{188, 0, 255, 128}));
}

TEST(Framebuffer, ResolveOfHalvesIsTheFloatMean) {
  Framebuffer fb = make(1, 1, 4, ColorFormat::RGBA16_SFLOAT);
  fb.store(0, 0, 0, 0, {0.0f, 1.0f, -4.0f, 1.0f}, gfx::ColorWrite::All);
  fb.store(0, 0, 0, 1, {1.0f, 2.0f, 4.0f, 1.0f}, gfx::ColorWrite::All);
  fb.store(0, 0, 0, 2, {1.0f, 3.0f, 0.5f, 1.0f}, gfx::ColorWrite::All);
  fb.store(0, 0, 0, 3, {1.0f, 4.0f, 0.5f, 1.0f}, gfx::ColorWrite::All);
  const Image im = fb.resolve(0);
  ASSERT_EQ(im.type, PixelType::F32);
  EXPECT_EQ(im.f32[0], 0.75f);
  EXPECT_EQ(im.f32[1], 2.5f);
  EXPECT_EQ(im.f32[2], 0.25f);
  EXPECT_EQ(im.f32[3], 1.0f);
}

} // namespace
} // namespace rtr::ref
