// ref::Texture decoding against the formats' definitions written out here: UNORM v/255, the sRGB EOTF
// (exact and llvmpipe's cubic), IEEE half bit patterns, layer-major layout, and the build-time budget.
#include "reference/texture.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>

namespace rtr::ref {
namespace {

TextureImage rgba8(TexelFormat format, int w, int h, int layers, const std::vector<uint8_t>& bytes) {
  TextureImage img;
  img.width = w;
  img.height = h;
  img.format = format;
  img.layers = layers;
  img.levels.push_back({w, h, bytes});
  return img;
}

TEST(Texture, SrgbExactDecodesToTheSpecValue) {
  // ((188/255 + 0.055) / 1.055)^2.4 = 0.50289...; 10/255 <= 0.04045: linear segment 10/255/12.92.
  EXPECT_NEAR(srgb8ToLinearExact(188), 0.50289, 5e-5);
  EXPECT_NEAR(srgb8ToLinearExact(188), std::pow((188.0 / 255.0 + 0.055) / 1.055, 2.4), 1e-7);
  EXPECT_NEAR(srgb8ToLinearExact(10), 10.0 / 255.0 / 12.92, 1e-8);
  EXPECT_EQ(srgb8ToLinearExact(0), 0.0f);
  EXPECT_NEAR(srgb8ToLinearExact(255), 1.0, 1e-7);
}

TEST(Texture, LavapipeSrgbIsLlvmpipesCubicAndRoundTrips) {
  // lp_build_srgb_to_linear: c <= 15: c / (12.6 * 255); else the cubic in x = c / 255.
  const double x = 188.0 / 255.0;
  EXPECT_NEAR(srgb8ToLinearLavapipe(188), 0.0023 + 0.0030 * x + 0.6935 * x * x + 0.3012 * x * x * x, 2e-6);
  EXPECT_NEAR(srgb8ToLinearLavapipe(12), 12.0 / (12.6 * 255.0), 1e-8);
  // Its author's accuracy claim: re-encoding with the exact inverse curve gives the byte back, and the
  // linear error stays below 0.0012 (0.3/255; largest at byte 218) for every byte.
  for (int c = 0; c < 256; ++c) {
    const double lin = srgb8ToLinearLavapipe(uint8_t(c));
    const double enc = lin <= 0.0031308 ? lin * 12.92 : 1.055 * std::pow(lin, 1.0 / 2.4) - 0.055;
    EXPECT_EQ(int(std::lround(enc * 255.0)), c) << "byte " << c;
    EXPECT_LT(std::fabs(lin - srgb8ToLinearExact(uint8_t(c))), 1.2e-3) << "byte " << c;
  }
}

TEST(Texture, DecodesEachFormat) {
  // UNORM: v times float(1/255), as lavapipe converts (the spec's v / 255 within one ulp, for every byte).
  // sRGB: RGB through the chosen curve, alpha as UNORM.
  auto u = Texture::build(rgba8(TexelFormat::RGBA8_UNORM, 1, 1, 1, {0, 51, 188, 255}));
  ASSERT_TRUE(u.ok());
  const float scale = float(1.0 / 255.0);
  EXPECT_EQ(u->texel(0, 0, 0, 0), glm::vec4(0.0f, 51.0f * scale, 188.0f * scale, 255.0f * scale));
  EXPECT_NE(51.0f * scale, 51.0f / 255.0f); // a byte where the two conversions differ (by one ulp)
  for (int c = 0; c < 256; ++c) {
    auto t = Texture::build(rgba8(TexelFormat::RGBA8_UNORM, 1, 1, 1, {uint8_t(c), 0, 0, 0}));
    ASSERT_TRUE(t.ok());
    const float v = t->texel(0, 0, 0, 0).r;
    EXPECT_LE(std::fabs(v - float(c) / 255.0f), std::nextafter(1.0f, 2.0f) - 1.0f) << "byte " << c;
    EXPECT_EQ(std::lround(v * 255.0f), c) << "byte " << c;
  }
  auto s = Texture::build(rgba8(TexelFormat::RGBA8_SRGB, 1, 1, 1, {188, 188, 10, 188}), SrgbDecode::Exact);
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s->texel(0, 0, 0, 0).r, 0.50289f, 5e-5f);
  EXPECT_NEAR(s->texel(0, 0, 0, 0).b, 10.0f / 255.0f / 12.92f, 1e-7f);
  EXPECT_EQ(s->texel(0, 0, 0, 0).a, 188.0f * float(1.0 / 255.0)); // alpha is not sRGB-encoded
  auto sl = Texture::build(rgba8(TexelFormat::RGBA8_SRGB, 1, 1, 1, {188, 0, 0, 0}));
  ASSERT_TRUE(sl.ok());
  EXPECT_EQ(sl->texel(0, 0, 0, 0).r, srgb8ToLinearLavapipe(188)); // the default decoder is lavapipe's

  // Half: 0x3c00 = 1, 0xc000 = -2, 0x3555 = 0.333251953125, 0x0001 = 2^-24 (smallest subnormal).
  TextureImage h;
  h.width = h.height = 1;
  h.format = TexelFormat::RGBA16_SFLOAT;
  const uint16_t halves[4] = {0x3c00, 0xc000, 0x3555, 0x0001};
  h.levels.push_back({1, 1, std::vector<uint8_t>(8)});
  std::memcpy(h.levels[0].bytes.data(), halves, 8);
  auto ht = Texture::build(h);
  ASSERT_TRUE(ht.ok());
  EXPECT_EQ(ht->texel(0, 0, 0, 0), glm::vec4(1.0f, -2.0f, 0.333251953125f, std::ldexp(1.0f, -24)));

  TextureImage f;
  f.width = f.height = 1;
  f.format = TexelFormat::RGBA32_SFLOAT;
  const float floats[4] = {-3.5f, 1e6f, 0.25f, 2.0f};
  f.levels.push_back({1, 1, std::vector<uint8_t>(16)});
  std::memcpy(f.levels[0].bytes.data(), floats, 16);
  auto ft = Texture::build(f);
  ASSERT_TRUE(ft.ok());
  EXPECT_EQ(ft->texel(0, 0, 0, 0), glm::vec4(-3.5f, 1e6f, 0.25f, 2.0f)); // unclamped
}

TEST(Texture, LayersAreLayerMajorWithinALevel) {
  // 2x1, 3 layers: bytes of layer k are texels (k*10 + x).
  std::vector<uint8_t> b;
  for (int k = 0; k < 3; ++k)
    for (int x = 0; x < 2; ++x) b.insert(b.end(), {uint8_t(k * 10 + x), 0, 0, 255});
  auto t = Texture::build(rgba8(TexelFormat::RGBA8_UNORM, 2, 1, 3, b));
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->layers(), 3);
  for (int k = 0; k < 3; ++k)
    for (int x = 0; x < 2; ++x) EXPECT_EQ(t->texel(0, k, x, 0).r, float(k * 10 + x) / 255.0f);
}

TEST(Texture, RejectsMalformedImages) {
  EXPECT_FALSE(Texture::build(TextureImage{}).ok()); // no levels
  auto shortBytes = rgba8(TexelFormat::RGBA8_UNORM, 2, 2, 1, std::vector<uint8_t>(15));
  auto r = Texture::build(shortBytes);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("expected 16"), std::string::npos) << r.error().message;
  auto cube = rgba8(TexelFormat::RGBA8_UNORM, 1, 1, 5, std::vector<uint8_t>(20));
  cube.cube = true;
  EXPECT_FALSE(Texture::build(cube).ok()); // a cube needs 6 layers
  auto layers = rgba8(TexelFormat::RGBA8_UNORM, 1, 1, 0, {});
  EXPECT_FALSE(Texture::build(layers).ok());
}

// Speed is measured with `rtr bench`, never by a timed unit test (the machine is noisy): this checks only
// that a full 1024^2 chain builds with every level.
TEST(Texture, BuildsA1024TextureWithItsWholeChain) {
  TextureImage img;
  img.width = img.height = 1024;
  img.format = TexelFormat::RGBA8_SRGB;
  for (int l = 0, s = 1024; s >= 1; ++l, s /= 2) {
    std::vector<uint8_t> bytes(size_t(s) * size_t(s) * 4);
    for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = uint8_t(i * 7 + size_t(l));
    img.levels.push_back({s, s, std::move(bytes)});
  }
  Result<Texture> t = Texture::build(img);
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->levels(), 11);
  EXPECT_EQ(t->width(10), 1);
}

} // namespace
} // namespace rtr::ref
