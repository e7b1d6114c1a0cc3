// The lavapipe model of the reference sampler (SamplerModel kLavapipe) against llvmpipe's arithmetic written
// out here: fast log2 for lambda, 8.8 fixed-point filtering of RGBA8_UNORM, and where each applies.
#include "reference/sampler.h"

#include <cmath>
#include <gtest/gtest.h>

namespace rtr::ref {
namespace {

using gfx::AddressMode;
using gfx::Filter;
using gfx::MipmapMode;

Texture unorm8(int w, int h, const std::vector<std::vector<uint8_t>>& levelRed) {
  TextureImage img;
  img.width = w;
  img.height = h;
  img.format = TexelFormat::RGBA8_UNORM;
  for (size_t l = 0; l < levelRed.size(); ++l) {
    MipLevel m{std::max(1, w >> l), std::max(1, h >> l), {}};
    for (uint8_t r : levelRed[l]) m.bytes.insert(m.bytes.end(), {r, 0, 0, 255});
    img.levels.push_back(std::move(m));
  }
  auto t = Texture::build(img);
  EXPECT_TRUE(t.ok());
  return t.ok() ? std::move(t).value() : Texture{};
}

TEST(SamplerLavapipe, FastLog2IsExponentPlusMantissaMinusOne) {
  EXPECT_EQ(fastLog2(1.0f), 0.0f);
  EXPECT_EQ(fastLog2(8.0f), 3.0f);
  EXPECT_EQ(fastLog2(0.25f), -2.0f);
  EXPECT_EQ(fastLog2(3.0f), 1.5f);   // 1.5 * 2^1: 1 + 0.5
  EXPECT_EQ(fastLog2(1.5f), 0.5f);   // log2(1.5) = 0.585
  EXPECT_EQ(fastLog2(0.75f), -0.5f); // 1.5 * 2^-1
  EXPECT_EQ(fastLog2(0.0f), -INFINITY);
}

TEST(SamplerLavapipe, LambdaIsHalfTheFastLog2OfRhoSquared) {
  TextureImage img;
  img.width = img.height = 16;
  img.format = TexelFormat::RGBA8_UNORM;
  img.levels.push_back({16, 16, std::vector<uint8_t>(16 * 16 * 4)});
  const Texture tex = Texture::build(img).value();
  // rho = 2^3.25 texels: rho^2 = 2^6.5 = 1.4142 * 2^6 -> fastlog2 = 6 + 0.4142, lambda = 3.2071 (spec 3.25).
  const float step = std::exp2(3.25f) / 16.0f;
  EXPECT_NEAR(lodBase(tex, {step, 0}, {0, 0}), 0.5f * (6.0f + (std::sqrt(2.0f) - 1.0f)), 1e-5f);
  EXPECT_NEAR(lodBase(tex, {step, 0}, {0, 0}, kSpec), 3.25f, 1e-5f);
  // Powers of two agree exactly: rho = 4 -> lambda = 2 in both.
  EXPECT_EQ(lodBase(tex, {0, 4.0f / 16}, {0, 0}), 2.0f);
  EXPECT_EQ(lodBase(tex, {0, 4.0f / 16}, {0, 0}, kSpec), 2.0f);
}

// Expected result of lavapipe's 8-bit lerp, from its definition: a + floor((w (b - a) + 128) / 256).
int lerp8(int w, int a, int b) {
  return a + int(std::floor((w * (b - a) + 128) / 256.0));
}

TEST(SamplerLavapipe, Unorm8LinearUsesEightBitWeightsAndRounding) {
  const Texture tex = unorm8(2, 1, {{0, 255}});
  gfx::SamplerDesc d;
  d.addressU = d.addressV = AddressMode::ClampToEdge;
  d.mipmapMode = MipmapMode::Nearest;
  // u = 0.8 texels: fixed = round(0.8 * 256) - 128 = 77: taps 0 and 1, weight 77/256 (spec: alpha = 0.3).
  const float s = 0.8f / 2.0f;
  const int w = int(std::nearbyint(0.8f * 256.0f)) - 128;
  ASSERT_EQ(w, 77);
  const float want = float(lerp8(w, 0, 255)) / 255.0f; // 77/255 = 0.30196
  EXPECT_EQ(textureLod(d, tex, {s, 0.5f}, 0.0f).r, want);
  EXPECT_NEAR(textureLod(d, tex, {s, 0.5f}, 0.0f, 0, kSpec).r, 0.3f, 1e-6f);
  // Descending values round the same way: 255 + floor((77 * -255 + 128) / 256) = 255 - 77 = 178.
  const Texture down = unorm8(2, 1, {{255, 0}});
  EXPECT_EQ(textureLod(d, down, {s, 0.5f}, 0.0f).r, float(lerp8(w, 255, 0)) / 255.0f);
}

TEST(SamplerLavapipe, Unorm8MipLerpTruncatesTheWeight) {
  // Level 0 (2x2) all 0, level 1 (1x1) 255; lambda 0.3: weight trunc(0.3 * 256) = 76 -> 76/255.
  const Texture tex = unorm8(2, 2, {{0, 0, 0, 0}, {255}});
  gfx::SamplerDesc d; // trilinear, repeat
  const float got = textureLod(d, tex, {0.5f, 0.5f}, 0.3f).r;
  EXPECT_EQ(got, float(lerp8(int(0.3f * 256.0f), 0, 255)) / 255.0f);
  EXPECT_NEAR(textureLod(d, tex, {0.5f, 0.5f}, 0.3f, 0, kSpec).r, 0.3f, 1e-6f);
  // lambda 0.002: the weight truncates to 0 and the second level is not blended at all.
  EXPECT_EQ(textureLod(d, tex, {0.5f, 0.5f}, 0.002f).r, 0.0f);
}

TEST(SamplerLavapipe, Unorm8PathOnlyWhereLavapipeTakesIt) {
  const Texture tex = unorm8(2, 1, {{0, 255}});
  gfx::SamplerDesc d;
  d.mipmapMode = MipmapMode::Nearest;
  const glm::vec2 st(0.8f / 2.0f, 0.5f);
  d.addressU = AddressMode::MirroredRepeat; // not a "simple" wrap mode: float path, exact 0.3
  EXPECT_NEAR(textureLod(d, tex, st, 0.0f).r, 0.3f, 1e-6f);
  d.addressU = AddressMode::ClampToBorder;
  EXPECT_NEAR(textureLod(d, tex, st, 0.0f).r, 0.3f, 1e-6f);
  d.addressU = AddressMode::Repeat;
  EXPECT_EQ(textureLod(d, tex, st, 0.0f).r, float(lerp8(77, 0, 255)) / 255.0f);
  // sRGB textures never take it (util_format_fits_8unorm is false for sRGB).
  TextureImage img;
  img.width = 2;
  img.height = 1;
  img.format = TexelFormat::RGBA8_SRGB;
  img.levels.push_back({2, 1, {0, 0, 0, 0, 255, 0, 0, 255}});
  const Texture srgb = Texture::build(img).value();
  const float lin1 = srgb8ToLinearLavapipe(255);
  EXPECT_NEAR(textureLod(d, srgb, st, 0.0f).r, 0.3f * lin1, 1e-6f);
}

} // namespace
} // namespace rtr::ref
