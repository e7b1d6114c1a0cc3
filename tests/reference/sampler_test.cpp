// The reference sampler against expectations written out here from the Vulkan spec's formulas: the
// address-mode tables below are hand-derived for a 4-texel axis (not computed by wrapTexel), filter
// weights come from the texel-centre convention, and mip levels from ceil(lambda + 0.5) - 1 / frac(lambda).
#include "core/texture_image.h"
#include "reference/sampler.h"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>

namespace rtr::ref {
namespace {

using gfx::AddressMode;
using gfx::Filter;
using gfx::MipmapMode;

// A texture whose texel (x, y) of level L is (x, y, L, 1): every fetch tells where it came from.
Texture makeTexture(int w, int h, int levels) {
  TextureImage img;
  img.width = w;
  img.height = h;
  img.format = TexelFormat::RGBA32_SFLOAT;
  for (int l = 0; l < levels; ++l) {
    MipLevel m;
    m.width = std::max(1, w >> l);
    m.height = std::max(1, h >> l);
    std::vector<float> f;
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x) f.insert(f.end(), {float(x), float(y), float(l), 1.0f});
    m.bytes.resize(f.size() * 4);
    std::memcpy(m.bytes.data(), f.data(), m.bytes.size());
    img.levels.push_back(std::move(m));
  }
  Result<Texture> t = Texture::build(img);
  EXPECT_TRUE(t.ok());
  return t.ok() ? std::move(t).value() : Texture{};
}

// A sampler with every filter nearest (gfx::SamplerDesc defaults to trilinear).
gfx::SamplerDesc nearestDesc() {
  gfx::SamplerDesc d;
  d.magFilter = d.minFilter = Filter::Nearest;
  d.mipmapMode = MipmapMode::Nearest;
  return d;
}

void expectVec(const glm::vec4& got, const glm::vec4& want, float tol, const char* what) {
  for (int c = 0; c < 4; ++c)
    EXPECT_NEAR(got[c], want[c], tol) << what << " channel " << c << " got (" << got.x << ", " << got.y
                                      << ", " << got.z << ", " << got.w << ")";
}

// Texel index along a 4-texel axis for i = -6 .. 9, from the spec's wrapping formulas worked by hand;
// -1 means the border colour.
constexpr int kFirst = -6;
constexpr int kRepeat[16] = {2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1};
constexpr int kMirrored[16] = {2, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1};
constexpr int kEdge[16] = {0, 0, 0, 0, 0, 0, 0, 1, 2, 3, 3, 3, 3, 3, 3, 3};
constexpr int kBorder[16] = {-1, -1, -1, -1, -1, -1, 0, 1, 2, 3, -1, -1, -1, -1, -1, -1};
constexpr int kMirrorEdge[16] = {3, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 3, 3, 3, 3, 3};

struct ModeTable {
  AddressMode mode;
  const int* expected;
  const char* name;
};
constexpr ModeTable kModes[] = {{AddressMode::Repeat, kRepeat, "repeat"},
                                {AddressMode::MirroredRepeat, kMirrored, "mirrored-repeat"},
                                {AddressMode::ClampToEdge, kEdge, "clamp-to-edge"},
                                {AddressMode::ClampToBorder, kBorder, "clamp-to-border"},
                                {AddressMode::MirrorClampToEdge, kMirrorEdge, "mirror-clamp-to-edge"}};

const glm::vec4 kBorderColor(0.25f, 0.5f, 0.75f, 0.125f);

void setCustomBorder(gfx::SamplerDesc& d) {
  d.borderColor = gfx::BorderColor::FloatCustom;
  for (int c = 0; c < 4; ++c) d.customBorderColor[c] = kBorderColor[c];
}

TEST(Sampler, AddressModeGridFetchesExactTexelsNearest) {
  const Texture tex = makeTexture(4, 4, 1);
  for (const ModeTable& mu : kModes) {
    for (const ModeTable& mv : kModes) {
      gfx::SamplerDesc s = nearestDesc();
      s.addressU = mu.mode;
      s.addressV = mv.mode;
      setCustomBorder(s);
      for (int i = kFirst; i < kFirst + 16; ++i) {
        for (int j = kFirst; j < kFirst + 16; ++j) {
          // Texel centres, plus a point a quarter texel in: both must floor to texel (i, j).
          for (float off : {0.5f, 0.25f}) {
            const glm::vec2 st((float(i) + off) / 4.0f, (float(j) + off) / 4.0f);
            const int ex = mu.expected[i - kFirst], ey = mv.expected[j - kFirst];
            const glm::vec4 want = (ex < 0 || ey < 0) ? kBorderColor : glm::vec4(float(ex), float(ey), 0, 1);
            const glm::vec4 got = filterLevel(s, tex, 0, 0, Filter::Nearest, st);
            ASSERT_EQ(got, want) << mu.name << " x " << mv.name << " at texel (" << i << ", " << j << ")";
          }
        }
      }
    }
  }
}

TEST(Sampler, WrapTexelMatchesHandTables) {
  for (const ModeTable& m : kModes)
    for (int i = kFirst; i < kFirst + 16; ++i) {
      const int want = m.expected[i - kFirst];
      const int got = wrapTexel(m.mode, i, 4);
      if (want < 0)
        EXPECT_TRUE(got == -1 || got == 4) << m.name << " i=" << i << " got " << got;
      else
        EXPECT_EQ(got, want) << m.name << " i=" << i;
    }
}

TEST(Sampler, LinearAtTexelCentresReturnsTexelsHalfwayAverages) {
  const Texture tex = makeTexture(4, 4, 1);
  gfx::SamplerDesc s = nearestDesc(); // repeat
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const glm::vec2 centre((i + 0.5f) / 4.0f, (j + 0.5f) / 4.0f);
      EXPECT_EQ(filterLevel(s, tex, 0, 0, Filter::Linear, centre), glm::vec4(float(i), float(j), 0, 1));
    }
  // Halfway between texels 1 and 2 in u, at a row centre: their mean.
  expectVec(filterLevel(s, tex, 0, 0, Filter::Linear, {2.0f / 4.0f, 1.5f / 4.0f}), {1.5f, 1.0f, 0, 1}, 1e-6f,
            "u halfway");
  // Corner of four texels (1..2, 2..3): the mean of the four.
  expectVec(filterLevel(s, tex, 0, 0, Filter::Linear, {2.0f / 4.0f, 3.0f / 4.0f}), {1.5f, 2.5f, 0, 1}, 1e-6f,
            "corner");
  // A quarter of the way from texel 0 to texel 1: weights 0.75 / 0.25.
  expectVec(filterLevel(s, tex, 0, 0, Filter::Linear, {0.75f / 4.0f, 0.5f / 4.0f}), {0.25f, 0.0f, 0, 1},
            1e-6f, "quarter");
  // u = 0 with repeat: halfway between the last texel (3) and the first (0).
  expectVec(filterLevel(s, tex, 0, 0, Filter::Linear, {0.0f, 0.5f / 4.0f}), {1.5f, 0.0f, 0, 1}, 1e-6f,
            "wrap");
  // Clamp to edge at u = 0: both neighbours are texel 0.
  s.addressU = AddressMode::ClampToEdge;
  expectVec(filterLevel(s, tex, 0, 0, Filter::Linear, {0.0f, 0.5f / 4.0f}), {0.0f, 0.0f, 0, 1}, 0.0f, "edge");
  // Mirrored repeat at u = 0: texel -1 mirrors to texel 0.
  s.addressU = AddressMode::MirroredRepeat;
  expectVec(filterLevel(s, tex, 0, 0, Filter::Linear, {0.0f, 0.5f / 4.0f}), {0.0f, 0.0f, 0, 1}, 0.0f,
            "mirror");
}

TEST(Sampler, BorderColourOutsideAndBlendedAtTheEdge) {
  const Texture tex = makeTexture(4, 4, 1);
  gfx::SamplerDesc s = nearestDesc();
  s.addressU = s.addressV = AddressMode::ClampToBorder;
  setCustomBorder(s);
  for (glm::vec2 st : {glm::vec2(-0.1f, 0.5f), glm::vec2(1.05f, 0.5f), glm::vec2(0.5f, -3.0f),
                       glm::vec2(0.5f, 1.0f), glm::vec2(2.0f, 2.0f)})
    EXPECT_EQ(filterLevel(s, tex, 0, 0, Filter::Nearest, st), kBorderColor) << st.x << ", " << st.y;
  // Linear at u = 0, v at row 0's centre: half border, half texel (0, 0).
  const glm::vec4 half = 0.5f * kBorderColor + 0.5f * glm::vec4(0, 0, 0, 1);
  expectVec(filterLevel(s, tex, 0, 0, Filter::Linear, {0.0f, 0.5f / 4.0f}), half, 1e-6f, "edge blend");
  // Far outside: all four taps are border.
  expectVec(filterLevel(s, tex, 0, 0, Filter::Linear, {-1.0f, -1.0f}), kBorderColor, 1e-6f, "outside");
}

// A quad whose s steps by `dx` per pixel in x and t by `dy` per pixel in y, at texel centres of level 0.
std::array<glm::vec2, 4> quadAt(glm::vec2 origin, float dx, float dy) {
  return {origin, origin + glm::vec2(dx, 0), origin + glm::vec2(0, dy), origin + glm::vec2(dx, dy)};
}

// Level L of TestTexture has blue = L; sampled at (0.5, 0.5)/size with nearest it returns (0, 0, L, 1).
float levelOf(const glm::vec4& v) {
  return v.z;
}

TEST(Sampler, MipLevelFromQuadDerivatives) {
  const Texture tex = makeTexture(16, 16, 5); // 16, 8, 4, 2, 1
  gfx::SamplerDesc s = nearestDesc();
  s.minFilter = s.magFilter = Filter::Nearest;
  const glm::vec2 origin(0.0f, 0.0f); // texel (0, 0) of every level; exact differences (2.5 is a tie)
  // rho = 2^base level-0 texels per pixel, i.e. a step of 2^base / 16 in s; `bias` (a shader bias) reaches
  // the exact tie lambda = 2.5, which log2 of a rounded 2^2.5 could land on either side of.
  struct Case {
    float base, bias;
    float nearestLevel; // ceil(lambda + 0.5) - 1, clamped to q = 4
    float linearLevel;  // hi + frac(lambda) (blue is the level index, so the blend is linear in it)
  };
  for (Case c : {Case{0.0f, 0.0f, 0, 0}, Case{1.0f, 0.0f, 1, 1}, Case{2.0f, 0.5f, 2, 2.5f},
                 Case{3.25f, 0.0f, 3, 3.25f}, Case{3.75f, 0.0f, 4, 3.75f}, Case{6.0f, 0.0f, 4, 4}}) {
    const float step = std::exp2(c.base) / 16.0f;
    for (bool alongX : {true, false}) {
      const auto quad = alongX ? quadAt(origin, step, 0.0f) : quadAt(origin, 0.0f, step);
      s.mipmapMode = MipmapMode::Nearest;
      auto out = sampleQuad(s, tex, quad, c.bias, kSpec);
      EXPECT_EQ(levelOf(out[0]), c.nearestLevel) << "nearest lambda " << c.base + c.bias;
      EXPECT_EQ(out[0].x, 0.0f); // texel (0, 0) of that level
      s.mipmapMode = MipmapMode::Linear;
      out = sampleQuad(s, tex, quad, c.bias, kSpec);
      EXPECT_NEAR(levelOf(out[0]), c.linearLevel, 1e-4f) << "linear lambda " << c.base + c.bias;
    }
  }
}

TEST(Sampler, RhoMaxTakesTheLargerAxisAndIgnoresTheLastPixel) {
  const Texture tex = makeTexture(16, 16, 5);
  gfx::SamplerDesc s = nearestDesc();
  // x: 1 texel per pixel, y: 4 texels per pixel -> rho_max = 4, lambda = 2.
  std::array<glm::vec2, 4> quad = {glm::vec2(0.01f, 0.01f), glm::vec2(0.01f + 1.0f / 16, 0.01f),
                                   glm::vec2(0.01f, 0.01f + 4.0f / 16), glm::vec2(0.9f, 0.9f)};
  auto out = sampleQuad(s, tex, quad, 0.0f, kSpec);
  EXPECT_EQ(levelOf(out[0]), 2.0f);
  // Diagonal derivative (3, 4) texels: length 5 -> lambda = log2(5) = 2.32, nearest level 2.
  quad = {glm::vec2(0.01f, 0.01f), glm::vec2(0.01f + 3.0f / 16, 0.01f + 4.0f / 16), glm::vec2(0.01f, 0.01f),
          glm::vec2(0.5f, 0.5f)};
  EXPECT_NEAR(lodBase(tex, quad[1] - quad[0], quad[2] - quad[0], kSpec), std::log2(5.0f), 1e-5f);
  out = sampleQuad(s, tex, quad, 0.0f, kSpec);
  EXPECT_EQ(levelOf(out[0]), 2.0f);
  // Pixel 3 is far away, but coarse derivatives use the top row and the left column only.
  EXPECT_EQ(levelOf(out[3]), 2.0f);
}

TEST(Sampler, NearestMipmapRoundsHalfDown) {
  const Texture tex = makeTexture(16, 16, 5);
  gfx::SamplerDesc s = nearestDesc();
  const glm::vec2 st(0.01f, 0.01f);
  // ceil(d + 0.5) - 1: 0.5 -> 0, 1.5 -> 1, 1.51 -> 2.
  EXPECT_EQ(levelOf(textureLod(s, tex, st, 0.5f, 0, kSpec)), 0.0f);
  EXPECT_EQ(levelOf(textureLod(s, tex, st, 1.5f, 0, kSpec)), 1.0f);
  EXPECT_EQ(levelOf(textureLod(s, tex, st, 1.51f, 0, kSpec)), 2.0f);
}

TEST(Sampler, BiasAndLodClamps) {
  const Texture tex = makeTexture(16, 16, 5);
  gfx::SamplerDesc s = nearestDesc();
  const glm::vec2 st(0.01f, 0.01f);
  const auto lambda0 = quadAt(st, 1.0f / 16, 1.0f / 16); // lambda_base = 0
  s.mipLodBias = 1.0f;
  EXPECT_EQ(levelOf(sampleQuad(s, tex, lambda0, 0.0f, kSpec)[0]), 1.0f);
  EXPECT_EQ(levelOf(sampleQuad(s, tex, lambda0, 1.0f, kSpec)[0]), 2.0f); // + shader bias
  s.mipLodBias = 0.0f;
  s.minLod = 3.0f;
  EXPECT_EQ(levelOf(sampleQuad(s, tex, lambda0, 0.0f, kSpec)[0]), 3.0f);
  s.minLod = 0.0f;
  s.maxLod = 1.0f;
  EXPECT_EQ(levelOf(textureLod(s, tex, st, 3.0f, 0, kSpec)), 1.0f);
  s.maxLod = 1000.0f;
  EXPECT_EQ(levelOf(textureLod(s, tex, st, 10.0f, 0, kSpec)), 4.0f); // clamped to the chain, q = 4
  s.mipLodBias = -5.0f;
  EXPECT_EQ(levelOf(textureLod(s, tex, st, 3.0f, 0, kSpec)), 0.0f);
  // Zero derivatives: lambda_base = -inf, the clamp gives minLod.
  s.mipLodBias = 0.0f;
  s.minLod = 2.0f;
  EXPECT_EQ(levelOf(sampleQuad(s, tex, quadAt(st, 0, 0), 0.0f, kSpec)[0]), 2.0f);
}

TEST(Sampler, MagnificationOnlyWhenLambdaAtMostZero) {
  const Texture tex = makeTexture(4, 4, 3);
  gfx::SamplerDesc s = nearestDesc();
  s.magFilter = Filter::Linear;
  s.minFilter = Filter::Nearest;
  const glm::vec2 halfway(2.0f / 4.0f, 1.5f / 4.0f); // between texels 1 and 2 of level 0
  // lambda = 0: magnified, linear -> 1.5.
  EXPECT_NEAR(textureLod(s, tex, halfway, 0.0f, 0, kSpec).x, 1.5f, 1e-6f);
  EXPECT_NEAR(textureLod(s, tex, halfway, -3.0f, 0, kSpec).x, 1.5f, 1e-6f);
  // lambda = 0.25: minified, nearest mipmap picks level 0 (ceil(0.75) - 1), min filter nearest -> texel 2.
  EXPECT_EQ(textureLod(s, tex, halfway, 0.25f, 0, kSpec), glm::vec4(2, 1, 0, 1));
}

TEST(Sampler, NonFiniteCoordinatesDoNotCrash) {
  const Texture tex = makeTexture(4, 4, 3);
  gfx::SamplerDesc s = nearestDesc();
  s.magFilter = s.minFilter = Filter::Linear;
  s.mipmapMode = MipmapMode::Linear;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  for (glm::vec2 st : {glm::vec2(nan, 0.5f), glm::vec2(inf, -inf), glm::vec2(1e30f, -1e30f)}) {
    const auto out = sampleQuad(s, tex, quadAt(st, 0.1f, 0.1f));
    for (const glm::vec4& v : out) EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.w));
  }
  EXPECT_EQ(textureLod(s, Texture{}, {0.5f, 0.5f}, 0.0f), glm::vec4(0.0f));
}

} // namespace
} // namespace rtr::ref
