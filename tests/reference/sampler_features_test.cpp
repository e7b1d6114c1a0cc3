// Array layers, depth compare, unnormalized coordinates, border colours, texelFetch / textureSize, against
// the spec's rules written out here.
#include "reference/sampler.h"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>

namespace rtr::ref {
namespace {

using gfx::AddressMode;
using gfx::CompareOp;
using gfx::Filter;
using gfx::MipmapMode;

// w x h float texture with `layers` layers; texel (x, y) of layer k = (x, y, k, 1).
Texture makeTexture(int w, int h, int layers) {
  TextureImage img;
  img.width = w;
  img.height = h;
  img.layers = layers;
  img.format = TexelFormat::RGBA32_SFLOAT;
  std::vector<float> f;
  for (int k = 0; k < layers; ++k)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) f.insert(f.end(), {float(x), float(y), float(k), 1.0f});
  MipLevel m{w, h, std::vector<uint8_t>(f.size() * 4)};
  std::memcpy(m.bytes.data(), f.data(), m.bytes.size());
  img.levels.push_back(std::move(m));
  return Texture::build(img).value();
}

gfx::SamplerDesc nearest() {
  gfx::SamplerDesc d;
  d.magFilter = d.minFilter = Filter::Nearest;
  d.mipmapMode = MipmapMode::Nearest;
  return d;
}

TEST(SamplerFeatures, ArrayLayerRoundsToEvenAndClamps) {
  const Texture tex = makeTexture(2, 2, 4);
  struct Case {
    float r;
    int layer;
  };
  // clamp(roundEven(r), 0, 3)
  for (Case c : {Case{0.5f, 0}, Case{1.5f, 2}, Case{2.5f, 2}, Case{1.49f, 1}, Case{-0.7f, 0}, Case{9.0f, 3},
                 Case{3.5f, 3}, Case{NAN, 0}})
    EXPECT_EQ(arrayLayer(tex, c.r), c.layer) << c.r;
  const Quad3 q = {glm::vec3(0.25f, 0.25f, 0.5f), glm::vec3(0.75f, 0.25f, 1.5f),
                   glm::vec3(0.25f, 0.75f, 2.5f), glm::vec3(0.75f, 0.75f, 2.6f)};
  const QuadColor out = sampleQuadArray(nearest(), tex, q);
  EXPECT_EQ(out[0], glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(out[1], glm::vec4(1, 0, 2, 1));
  EXPECT_EQ(out[2], glm::vec4(0, 1, 2, 1));
  EXPECT_EQ(out[3], glm::vec4(1, 1, 3, 1));
}

float depth(int x, int y) {
  return 0.2f + 0.2f * float(x + 2 * y); // 0.2 0.4 / 0.6 0.8
}

TEST(SamplerFeatures, CompareOpsPerTexelBeforeFiltering) {
  gfx::SamplerDesc d = nearest();
  d.compare = true;
  d.addressU = d.addressV = AddressMode::ClampToEdge;
  // A depth texture: red holds D (compare reads the red channel).
  TextureImage img;
  img.width = img.height = 2;
  img.format = TexelFormat::RGBA32_SFLOAT;
  std::vector<float> f;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) f.insert(f.end(), {depth(x, y), 0, 0, 1});
  img.levels.push_back({2, 2, std::vector<uint8_t>(64)});
  std::memcpy(img.levels[0].bytes.data(), f.data(), 64);
  const Texture dtex = Texture::build(img).value();
  // Spec: the result is 1 when (Dref op D) holds.
  struct Case {
    CompareOp op;
    bool below, equal, above; // dref = D - 0.1, D, D + 0.1
  };
  const Case cases[] = {
      {CompareOp::Never, false, false, false},        {CompareOp::Less, true, false, false},
      {CompareOp::Equal, false, true, false},         {CompareOp::LessOrEqual, true, true, false},
      {CompareOp::Greater, false, false, true},       {CompareOp::NotEqual, true, false, true},
      {CompareOp::GreaterOrEqual, false, true, true}, {CompareOp::Always, true, true, true}};
  const Quad2 st = {glm::vec2(0.75f, 0.25f), glm::vec2(0.75f, 0.25f), glm::vec2(0.75f, 0.25f),
                    glm::vec2(0.75f, 0.25f)}; // texel (1, 0): D = 0.4
  const float D = depth(1, 0);
  for (const Case& c : cases) {
    d.compareOp = c.op;
    const auto r = sampleQuadShadow(d, dtex, st, {D - 0.1f, D, D + 0.1f, D});
    EXPECT_EQ(r[0], c.below ? 1.0f : 0.0f) << int(c.op);
    EXPECT_EQ(r[1], c.equal ? 1.0f : 0.0f) << int(c.op);
    EXPECT_EQ(r[2], c.above ? 1.0f : 0.0f) << int(c.op);
  }
  // Linear at the centre of the four texels (0.2, 0.4, 0.6, 0.8), dref = 0.5, LessOrEqual: two of four pass.
  d.compareOp = CompareOp::LessOrEqual;
  d.magFilter = d.minFilter = Filter::Linear;
  const Quad2 centre = {glm::vec2(0.5f), glm::vec2(0.5f), glm::vec2(0.5f), glm::vec2(0.5f)};
  EXPECT_NEAR(sampleQuadShadow(d, dtex, centre, {0.5f, 0.5f, 0.5f, 0.5f})[0], 0.5f, 1e-6f);
  // A quarter texel towards (1, 1) (weights 9/16 on 0.8): 0.7 <= D passes for 0.8 only.
  const Quad2 q = {glm::vec2(0.625f), glm::vec2(0.625f), glm::vec2(0.625f), glm::vec2(0.625f)};
  EXPECT_NEAR(sampleQuadShadow(d, dtex, q, {0.7f, 0.7f, 0.7f, 0.7f})[0], 9.0f / 16.0f, 1e-6f);
}

TEST(SamplerFeatures, UnnormalizedCoordinatesAreTexelSpace) {
  const Texture tex = makeTexture(4, 4, 1);
  gfx::SamplerDesc d = nearest();
  d.unnormalizedCoordinates = true;
  d.addressU = d.addressV = AddressMode::ClampToEdge;
  d.maxLod = 0.0f;
  EXPECT_TRUE(unnormalizedAllowed(d, tex));
  EXPECT_EQ(textureLod(d, tex, {2.5f, 1.5f}, 0.0f), glm::vec4(2, 1, 0, 1));
  EXPECT_EQ(textureLod(d, tex, {9.0f, -3.0f}, 0.0f), glm::vec4(3, 0, 0, 1)); // clamp to edge
  d.magFilter = d.minFilter = Filter::Linear;
  EXPECT_NEAR(textureLod(d, tex, {2.0f, 1.5f}, 0.0f).x, 1.5f, 1e-6f); // between texels 1 and 2
  d.addressU = AddressMode::Repeat;
  EXPECT_FALSE(unnormalizedAllowed(d, tex));
}

TEST(SamplerFeatures, BorderColours) {
  gfx::SamplerDesc d;
  const struct {
    gfx::BorderColor c;
    glm::vec4 v;
  } cases[] = {{gfx::BorderColor::FloatTransparentBlack, {0, 0, 0, 0}},
               {gfx::BorderColor::IntOpaqueBlack, {0, 0, 0, 1}},
               {gfx::BorderColor::FloatOpaqueBlack, {0, 0, 0, 1}},
               {gfx::BorderColor::FloatOpaqueWhite, {1, 1, 1, 1}}};
  for (const auto& c : cases) {
    d.borderColor = c.c;
    EXPECT_EQ(borderColor(d), c.v) << int(c.c);
  }
  d.borderColor = gfx::BorderColor::FloatCustom;
  const float custom[4] = {0.1f, 0.2f, 0.3f, 0.4f};
  std::memcpy(d.customBorderColor, custom, sizeof custom);
  EXPECT_EQ(borderColor(d), glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
  // Through a fetch: clamp-to-border outside the image.
  const Texture tex = makeTexture(2, 2, 1);
  d.addressU = AddressMode::ClampToBorder;
  EXPECT_EQ(fetchTexel(d, tex, 0, 0, -1, 0), glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
  EXPECT_EQ(fetchTexel(d, tex, 0, 0, 1, 0), glm::vec4(1, 0, 0, 1));
}

TEST(SamplerFeatures, TexelFetchAndTextureSize) {
  const Texture tex = makeTexture(4, 2, 3);
  EXPECT_EQ(texelFetch(tex, 0, {3, 1}, 2), glm::vec4(3, 1, 2, 1));
  EXPECT_EQ(texelFetch(tex, 0, {4, 1}, 0), glm::vec4(0.0f)); // outside: zero (robust access)
  EXPECT_EQ(texelFetch(tex, 1, {0, 0}, 0), glm::vec4(0.0f)); // no level 1
  EXPECT_EQ(texelFetch(tex, 0, {0, 0}, 3), glm::vec4(0.0f)); // no layer 3
  EXPECT_EQ(textureSize(tex, 0), glm::ivec2(4, 2));
  EXPECT_EQ(textureSize(tex, 1), glm::ivec2(0, 0));
}

TEST(SamplerFeatures, TextureGradSelectsTheLevelOfItsDerivatives) {
  // Levels of a 16x16 texture carry their index in blue; rho = 4 texels -> lambda 2.
  TextureImage img;
  img.width = img.height = 16;
  img.format = TexelFormat::RGBA32_SFLOAT;
  for (int l = 0; l < 5; ++l) {
    const int s = 16 >> l;
    std::vector<float> f(size_t(s * s) * 4);
    for (size_t i = 0; i < f.size(); i += 4) f[i + 2] = float(l);
    MipLevel m{s, s, std::vector<uint8_t>(f.size() * 4)};
    std::memcpy(m.bytes.data(), f.data(), m.bytes.size());
    img.levels.push_back(std::move(m));
  }
  const Texture tex = Texture::build(img).value();
  gfx::SamplerDesc d = nearest();
  EXPECT_EQ(textureGrad(d, tex, {0.3f, 0.3f}, {4.0f / 16, 0}, {0, 1.0f / 16}).z, 2.0f);
  EXPECT_EQ(textureGrad(d, tex, {0.3f, 0.3f}, {0, 0}, {0, 16.0f / 16}).z, 4.0f);
  d.mipmapMode = MipmapMode::Linear;
  // rho = 2^1.5: exact lambda 1.5 (kSpec) -> halfway between levels 1 and 2.
  EXPECT_NEAR(textureGrad(d, tex, {0.3f, 0.3f}, {std::exp2(1.5f) / 16, 0}, {0, 0}, 0, kSpec).z, 1.5f, 1e-4f);
}

} // namespace
} // namespace rtr::ref
