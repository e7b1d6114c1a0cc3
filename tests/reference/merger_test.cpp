// The merger against hand-computed expectations: every depth compare op, every stencil op with masks,
// reference and both faces, the 8-bit fixed-point blend of UNORM targets (every factor, every op), the float
// blend of sRGB and half targets, write masks, sample masks, dual source, constants, alpha to coverage.
// 8-bit products are checked against round(a * b / 255) computed here in integers.
#include "reference/merger.h"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>

namespace rtr::ref {
namespace {

using gfx::BlendFactor;
using gfx::BlendOp;
using gfx::ColorFormat;
using gfx::CompareOp;
using gfx::StencilOp;

Framebuffer make(uint32_t samples, ColorFormat f = ColorFormat::RGBA8_UNORM,
                 gfx::DepthFormat depth = gfx::DepthFormat::D32_SFLOAT_S8_UINT, uint8_t colorCount = 1) {
  FramebufferDesc d;
  d.width = 2;
  d.height = 2;
  d.samples = samples;
  d.colorCount = colorCount;
  for (auto& c : d.color) c = f;
  d.depth = depth;
  auto fb = Framebuffer::create(d);
  EXPECT_TRUE(fb.ok());
  return std::move(fb).value();
}

const std::array<float, 4> kZ(float z) {
  return {z, z, z, z};
}

// ---- depth ----

TEST(Merger, EveryDepthCompareOp) {
  // Fragment depth 0.25 / 0.5 / 0.75 against a stored 0.5: does it pass?
  struct Row {
    CompareOp op;
    bool less, equal, greater;
  };
  const Row rows[] = {
      {CompareOp::Never, false, false, false},        {CompareOp::Less, true, false, false},
      {CompareOp::Equal, false, true, false},         {CompareOp::LessOrEqual, true, true, false},
      {CompareOp::Greater, false, false, true},       {CompareOp::NotEqual, true, false, true},
      {CompareOp::GreaterOrEqual, false, true, true}, {CompareOp::Always, true, true, true}};
  for (const Row& r : rows) {
    const float zs[3] = {0.25f, 0.5f, 0.75f};
    const bool expect[3] = {r.less, r.equal, r.greater};
    for (int i = 0; i < 3; ++i) {
      for (bool write : {false, true}) {
        Framebuffer fb = make(1, ColorFormat::RGBA8_UNORM, gfx::DepthFormat::D32_SFLOAT);
        fb.clearDepthStencil(0.5f, 0);
        gfx::DepthStencilState ds;
        ds.depthTest = true;
        ds.depthWrite = write;
        ds.depthCompare = r.op;
        const uint8_t m = depthStencil(fb, ds, 1, 0, 1, kZ(zs[i]), true);
        EXPECT_EQ(m, expect[i] ? 1 : 0) << gfx::name(r.op) << " z=" << zs[i];
        EXPECT_EQ(fb.depth(1, 0, 0), write && expect[i] ? zs[i] : 0.5f) << gfx::name(r.op) << " z=" << zs[i];
        EXPECT_EQ(fb.depth(0, 0, 0), 0.5f); // another pixel is untouched
      }
    }
  }
}

TEST(Merger, DepthTestOffPassesAndNeverWrites) {
  Framebuffer fb = make(4);
  fb.clearDepthStencil(0.5f, 0);
  gfx::DepthStencilState ds;
  ds.depthTest = false;
  ds.depthWrite = true;
  EXPECT_EQ(depthStencil(fb, ds, 0, 0, 0b1011, kZ(0.9f), true), 0b1011);
  for (uint32_t s = 0; s < 4; ++s) EXPECT_EQ(fb.depth(0, 0, s), 0.5f);

  Framebuffer none = make(1, ColorFormat::RGBA8_UNORM, gfx::DepthFormat::None);
  ds.depthTest = true;
  ds.stencilTest = true;
  ds.front.compare = CompareOp::Never;
  EXPECT_EQ(depthStencil(none, ds, 0, 0, 1, kZ(0.9f), true), 1); // no attachment: both tests pass
}

TEST(Merger, DepthIsTestedPerCoveredSample) {
  Framebuffer fb = make(4);
  fb.clearDepthStencil(0.5f, 0);
  gfx::DepthStencilState ds;
  ds.depthTest = true;
  ds.depthWrite = true;
  ds.depthCompare = CompareOp::Less;
  // Samples 0, 1, 3 covered; sample 1 is behind.
  const uint8_t m = depthStencil(fb, ds, 1, 1, 0b1011, {0.1f, 0.7f, 0.2f, 0.3f}, true);
  EXPECT_EQ(m, 0b1001);
  EXPECT_EQ(fb.depth(1, 1, 0), 0.1f);
  EXPECT_EQ(fb.depth(1, 1, 1), 0.5f);
  EXPECT_EQ(fb.depth(1, 1, 2), 0.5f); // not covered: not tested, not written
  EXPECT_EQ(fb.depth(1, 1, 3), 0.3f);
}

TEST(Merger, FragmentDepthIsClampedToTheDepthRange) {
  Framebuffer fb = make(1);
  fb.clearDepthStencil(1.0f, 0);
  gfx::DepthStencilState ds;
  ds.depthTest = true;
  ds.depthWrite = true;
  ds.depthCompare = CompareOp::Less;
  EXPECT_EQ(depthStencil(fb, ds, 0, 0, 1, kZ(1.5f), true), 0); // 1.5 -> 1.0, not less than 1.0
  ds.depthCompare = CompareOp::LessOrEqual;
  EXPECT_EQ(depthStencil(fb, ds, 0, 0, 1, kZ(1.5f), true), 1);
  EXPECT_EQ(fb.depth(0, 0, 0), 1.0f);
  EXPECT_EQ(depthStencil(fb, ds, 0, 0, 1, kZ(-3.0f), true), 1);
  EXPECT_EQ(fb.depth(0, 0, 0), 0.0f);
}

// ---- stencil ----

uint8_t runStencilOp(StencilOp op, uint8_t stored, uint8_t ref, uint8_t writeMask = 0xff) {
  Framebuffer fb = make(1);
  fb.clearDepthStencil(0.5f, stored);
  gfx::DepthStencilState ds;
  ds.stencilTest = true;
  ds.front.compare = CompareOp::Always;
  ds.front.pass = op;
  ds.front.reference = ref;
  ds.front.writeMask = writeMask;
  EXPECT_EQ(depthStencil(fb, ds, 0, 0, 1, kZ(0.5f), true), 1);
  return fb.stencil(0, 0, 0);
}

TEST(Merger, EveryStencilOp) {
  EXPECT_EQ(runStencilOp(StencilOp::Keep, 5, 9), 5);
  EXPECT_EQ(runStencilOp(StencilOp::Zero, 5, 9), 0);
  EXPECT_EQ(runStencilOp(StencilOp::Replace, 5, 9), 9);
  EXPECT_EQ(runStencilOp(StencilOp::IncrementAndClamp, 5, 9), 6);
  EXPECT_EQ(runStencilOp(StencilOp::DecrementAndClamp, 5, 9), 4);
  EXPECT_EQ(runStencilOp(StencilOp::Invert, 5, 9), 250);
  EXPECT_EQ(runStencilOp(StencilOp::IncrementAndWrap, 5, 9), 6);
  EXPECT_EQ(runStencilOp(StencilOp::DecrementAndWrap, 5, 9), 4);
  // The ends: clamp stays, wrap wraps.
  EXPECT_EQ(runStencilOp(StencilOp::IncrementAndClamp, 255, 0), 255);
  EXPECT_EQ(runStencilOp(StencilOp::IncrementAndWrap, 255, 0), 0);
  EXPECT_EQ(runStencilOp(StencilOp::DecrementAndClamp, 0, 0), 0);
  EXPECT_EQ(runStencilOp(StencilOp::DecrementAndWrap, 0, 0), 255);
}

TEST(Merger, StencilWriteMaskKeepsTheMaskedOffBits) {
  // (0xAA & ~0x0F) | (0x55 & 0x0F) = 0xA0 | 0x05
  EXPECT_EQ(runStencilOp(StencilOp::Replace, 0xAA, 0x55, 0x0F), 0xA5);
  // Invert of 0x0F under mask 0x3C: (0x0F & 0xC3) | (0xF0 & 0x3C) = 0x03 | 0x30
  EXPECT_EQ(runStencilOp(StencilOp::Invert, 0x0F, 0, 0x3C), 0x33);
  EXPECT_EQ(runStencilOp(StencilOp::Zero, 0xFF, 0, 0x00), 0xFF);
}

TEST(Merger, StencilCompareUsesTheCompareMaskOnBothSides) {
  struct Row {
    CompareOp op;
    uint8_t ref, stored, compareMask;
    bool pass;
  };
  const Row rows[] = {
      {CompareOp::Equal, 0x13, 0xF3, 0x0F, true},  // 0x03 == 0x03
      {CompareOp::Equal, 0x13, 0xF3, 0xFF, false}, // 0x13 != 0xF3
      {CompareOp::Less, 0x02, 0x13, 0x0F, true},   // ref 0x02 < stored 0x03
      {CompareOp::Less, 0x03, 0x13, 0x0F, false},
      {CompareOp::Greater, 0x80, 0x7F, 0xFF, true},
      {CompareOp::Greater, 0x80, 0x7F, 0x7F, false}, // 0x00 > 0x7F is false
      {CompareOp::LessOrEqual, 0x05, 0x05, 0xFF, true},
      {CompareOp::GreaterOrEqual, 0x04, 0x05, 0xFF, false},
      {CompareOp::NotEqual, 0x04, 0x05, 0xFE, false}, // 0x04 == 0x04
      {CompareOp::Never, 0, 0, 0xFF, false},
      {CompareOp::Always, 1, 0, 0xFF, true},
  };
  for (const Row& r : rows) {
    Framebuffer fb = make(1);
    fb.clearDepthStencil(0.5f, r.stored);
    gfx::DepthStencilState ds;
    ds.stencilTest = true;
    ds.front.compare = r.op;
    ds.front.reference = r.ref;
    ds.front.compareMask = r.compareMask;
    EXPECT_EQ(depthStencil(fb, ds, 0, 0, 1, kZ(0.5f), true), r.pass ? 1 : 0)
        << gfx::name(r.op) << " ref " << int(r.ref) << " stored " << int(r.stored);
  }
}

TEST(Merger, StencilOpFollowsTheOutcome) {
  // fail -> Zero, depthFail -> Invert, pass -> Replace; stored 0x11, compare mask 0x0F (so reference 0x01
  // passes), depth stored 0.5, Less.
  gfx::DepthStencilState ds;
  ds.stencilTest = true;
  ds.depthTest = true;
  ds.depthWrite = true;
  ds.depthCompare = CompareOp::Less;
  ds.front = {StencilOp::Zero, StencilOp::Replace, StencilOp::Invert, CompareOp::Equal, 0x0f, 0xff, 0, 0};
  auto run = [&](uint8_t ref, float z, uint8_t& stencil, float& depth) {
    Framebuffer fb = make(1);
    fb.clearDepthStencil(0.5f, 0x11);
    gfx::DepthStencilState d = ds;
    d.front.reference = ref;
    const uint8_t m = depthStencil(fb, d, 0, 0, 1, kZ(z), true);
    stencil = fb.stencil(0, 0, 0);
    depth = fb.depth(0, 0, 0);
    return m;
  };
  uint8_t s;
  float z;
  EXPECT_EQ(run(0x02, 0.25f, s, z), 0); // stencil fails: fail op, no depth test, no depth write
  EXPECT_EQ(s, 0);
  EXPECT_EQ(z, 0.5f);
  EXPECT_EQ(run(0x01, 0.75f, s, z), 0); // stencil passes, depth fails: depthFail op
  EXPECT_EQ(s, 0xEE);
  EXPECT_EQ(z, 0.5f);
  EXPECT_EQ(run(0x01, 0.25f, s, z),
            1); // both pass: pass op (replace with the whole reference), depth written
  EXPECT_EQ(s, 0x01);
  EXPECT_EQ(z, 0.25f);
}

TEST(Merger, StencilFaceIsChosenByFacing) {
  gfx::DepthStencilState ds;
  ds.stencilTest = true;
  ds.front = {
      StencilOp::Keep, StencilOp::IncrementAndClamp, StencilOp::Keep, CompareOp::Equal, 0xff, 0xff, 1, 0};
  ds.back = {
      StencilOp::Invert, StencilOp::DecrementAndWrap, StencilOp::Keep, CompareOp::Equal, 0xff, 0xff, 2, 0};
  for (bool front : {true, false}) {
    Framebuffer fb = make(4);
    fb.clearDepthStencil(0.5f, 2);
    const uint8_t m = depthStencil(fb, ds, 0, 1, 0b0110, kZ(0.5f), front);
    EXPECT_EQ(m, front ? 0 : 0b0110);
    // Front: ref 1 != 2 fails -> Keep (2). Back: ref 2 == 2 passes -> DecrementAndWrap (1).
    EXPECT_EQ(fb.stencil(0, 1, 1), front ? 2 : 1);
    EXPECT_EQ(fb.stencil(0, 1, 2), front ? 2 : 1);
    EXPECT_EQ(fb.stencil(0, 1, 0), 2); // uncovered samples keep their value
    EXPECT_EQ(fb.stencil(0, 1, 3), 2);
  }
}

TEST(Merger, StencilTestNeedsAStencilAspect) {
  Framebuffer fb = make(1, ColorFormat::RGBA8_UNORM, gfx::DepthFormat::D32_SFLOAT);
  gfx::DepthStencilState ds;
  ds.stencilTest = true;
  ds.front.compare = CompareOp::Never;
  EXPECT_EQ(depthStencil(fb, ds, 0, 0, 1, kZ(0.5f), true), 1);
}

// ---- alpha to coverage ----

TEST(Merger, AlphaToCoverageAtFourSamples) {
  // llvmpipe: sample s on iff alpha > s / 4.
  EXPECT_EQ(alphaToCoverageMask(0.0f, 4), 0b0000);
  EXPECT_EQ(alphaToCoverageMask(0.1f, 4), 0b0001);
  EXPECT_EQ(alphaToCoverageMask(0.25f, 4), 0b0001);
  EXPECT_EQ(alphaToCoverageMask(0.26f, 4), 0b0011);
  EXPECT_EQ(alphaToCoverageMask(0.5f, 4), 0b0011);
  EXPECT_EQ(alphaToCoverageMask(0.6f, 4), 0b0111);
  EXPECT_EQ(alphaToCoverageMask(0.75f, 4), 0b0111);
  EXPECT_EQ(alphaToCoverageMask(0.76f, 4), 0b1111);
  EXPECT_EQ(alphaToCoverageMask(1.0f, 4), 0b1111);
  EXPECT_EQ(alphaToCoverageMask(2.0f, 4), 0b1111);
  EXPECT_EQ(alphaToCoverageMask(-1.0f, 4), 0b0000);
  EXPECT_EQ(alphaToCoverageMask(std::numeric_limits<float>::quiet_NaN(), 4), 0b0000);
}

TEST(Merger, AlphaToCoverageAtOneSampleIsAHalfThreshold) {
  EXPECT_EQ(alphaToCoverageMask(0.0f, 1), 0);
  EXPECT_EQ(alphaToCoverageMask(0.5f, 1), 0);
  EXPECT_EQ(alphaToCoverageMask(0.51f, 1), 1);
  EXPECT_EQ(alphaToCoverageMask(1.0f, 1), 1);
  EXPECT_EQ(alphaToCoverageMask(std::numeric_limits<float>::quiet_NaN(), 1), 0);
}

// ---- blending ----

// round(a * b / 255); never a tie since 255 is odd.
int mul255(int a, int b) {
  return (2 * a * b + 255) / 510;
}

const uint8_t* bytes(const Framebuffer& fb, int t = 0, uint32_t s = 0) {
  return fb.colorBytes(t, 1, 0, s);
}

void setBytes(Framebuffer& fb, const uint8_t v[4], int t = 0) {
  for (uint32_t s = 0; s < fb.samples(); ++s) std::memcpy(fb.colorBytes(t, 1, 0, s), v, 4);
}

gfx::BlendTargetState blendOf(BlendFactor src, BlendFactor dst, BlendOp op = BlendOp::Add) {
  gfx::BlendTargetState b;
  b.enable = true;
  b.srcColor = b.srcAlpha = src;
  b.dstColor = b.dstAlpha = dst;
  b.colorOp = b.alphaOp = op;
  return b;
}

void blend1(Framebuffer& fb, const gfx::BlendTargetState& bt, const glm::vec4& src,
            const glm::vec4& src1 = {}, const glm::vec4& constants = {}, uint8_t mask = 1) {
  gfx::BlendState bs;
  bs.targets[0] = bt;
  for (int c = 0; c < 4; ++c) bs.constants[c] = constants[c];
  gfx::TargetFormats tf;
  tf.color[0] = fb.desc().color[0];
  FragmentColors fc;
  fc.color[0] = src;
  fc.src1 = src1;
  blendAndWrite(fb, bs, tf, 1, 0, mask, fc);
}

// Factor values for S = (51,102,153,204) (src 0.2,0.4,0.6,0.8), D = (10,100,200,50), C = (255,0,153,102)
// (constants 1,0,0.6,0.4), S1 = (102,153,204,51) (src1 0.4,0.6,0.8,0.2), listed by hand per channel.
struct FactorRow {
  BlendFactor f;
  int v[4];
};
const FactorRow kUnormFactors[] = {
    {BlendFactor::Zero, {0, 0, 0, 0}},
    {BlendFactor::One, {255, 255, 255, 255}},
    {BlendFactor::SrcColor, {51, 102, 153, 204}},
    {BlendFactor::OneMinusSrcColor, {204, 153, 102, 51}},
    {BlendFactor::DstColor, {10, 100, 200, 50}},
    {BlendFactor::OneMinusDstColor, {245, 155, 55, 205}},
    {BlendFactor::SrcAlpha, {204, 204, 204, 204}},
    {BlendFactor::OneMinusSrcAlpha, {51, 51, 51, 51}},
    {BlendFactor::DstAlpha, {50, 50, 50, 50}},
    {BlendFactor::OneMinusDstAlpha, {205, 205, 205, 205}},
    {BlendFactor::ConstantColor, {255, 0, 153, 102}},
    {BlendFactor::OneMinusConstantColor, {0, 255, 102, 153}},
    {BlendFactor::ConstantAlpha, {102, 102, 102, 102}},
    {BlendFactor::OneMinusConstantAlpha, {153, 153, 153, 153}},
    {BlendFactor::SrcAlphaSaturate, {204, 204, 204, 255}}, // min(204, 255 - 50); alpha: 1
    {BlendFactor::Src1Color, {102, 153, 204, 51}},
    {BlendFactor::OneMinusSrc1Color, {153, 102, 51, 204}},
    {BlendFactor::Src1Alpha, {51, 51, 51, 51}},
    {BlendFactor::OneMinusSrc1Alpha, {204, 204, 204, 204}},
};
static_assert(std::size(kUnormFactors) == size_t(BlendFactor::Count));

TEST(Merger, Unorm8EveryBlendFactorOnBothSides) {
  const glm::vec4 src(0.2f, 0.4f, 0.6f, 0.8f), src1(0.4f, 0.6f, 0.8f, 0.2f), k(1.0f, 0.0f, 0.6f, 0.4f);
  const uint8_t dst[4] = {10, 100, 200, 50};
  const int S[4] = {51, 102, 153, 204};
  for (const FactorRow& row : kUnormFactors) {
    Framebuffer fb = make(1);
    setBytes(fb, dst);
    blend1(fb, blendOf(row.f, BlendFactor::Zero), src, src1, k);
    for (int c = 0; c < 4; ++c)
      EXPECT_EQ(bytes(fb)[c], mul255(S[c], row.v[c])) << gfx::name(row.f) << " src " << c;

    Framebuffer fd = make(1);
    setBytes(fd, dst);
    blend1(fd, blendOf(BlendFactor::Zero, row.f), src, src1, k);
    for (int c = 0; c < 4; ++c)
      EXPECT_EQ(bytes(fd)[c], mul255(dst[c], row.v[c])) << gfx::name(row.f) << " dst " << c;
  }
}

TEST(Merger, Unorm8EveryBlendOpSaturates) {
  const glm::vec4 src(0.2f, 0.4f, 0.6f, 0.8f); // 51, 102, 153, 204
  const uint8_t dst[4] = {10, 100, 200, 50};
  struct Row {
    BlendOp op;
    BlendFactor f;
    uint8_t expect[4];
  };
  const Row rows[] = {
      {BlendOp::Add, BlendFactor::One, {61, 202, 255, 254}}, // 353 saturates
      {BlendOp::Subtract, BlendFactor::One, {41, 2, 0, 154}},
      {BlendOp::ReverseSubtract, BlendFactor::One, {0, 0, 47, 0}},
      {BlendOp::Min, BlendFactor::Zero, {10, 100, 153, 50}}, // factors ignored
      {BlendOp::Max, BlendFactor::Zero, {51, 102, 200, 204}},
  };
  for (const Row& r : rows) {
    Framebuffer fb = make(1);
    setBytes(fb, dst);
    blend1(fb, blendOf(r.f, r.f, r.op), src);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(bytes(fb)[c], r.expect[c]) << gfx::name(r.op) << " " << c;
  }
  // Separate alpha op: colour adds, alpha reverse-subtracts (50 - 204 -> 0).
  Framebuffer fb = make(1);
  setBytes(fb, dst);
  gfx::BlendTargetState bt = blendOf(BlendFactor::One, BlendFactor::One);
  bt.alphaOp = BlendOp::ReverseSubtract;
  blend1(fb, bt, src);
  EXPECT_EQ(bytes(fb)[0], 61);
  EXPECT_EQ(bytes(fb)[3], 0);
}

TEST(Merger, Unorm8HalfWhiteOverBlackTwiceReads192) {
  Framebuffer fb = make(1);
  fb.clearColor(0, {0, 0, 0, 0});
  const glm::vec4 white(1.0f, 1.0f, 1.0f, 0.5f); // alpha -> 128 (127.5 to even)
  blend1(fb, gfx::blendOver(), white);
  // 255 * 128 / 255 = 128; alpha 1 * 128 + 0.
  EXPECT_EQ(bytes(fb)[0], 128);
  EXPECT_EQ(bytes(fb)[3], 128);
  blend1(fb, gfx::blendOver(), white);
  // 128 + round(128 * 127 / 255 = 63.75) = 192, for colour and alpha.
  for (int c = 0; c < 4; ++c) EXPECT_EQ(bytes(fb)[c], 192) << c;
}

TEST(Merger, Unorm8QuantisesTheSourceBeforeBlending) {
  // Alpha 0.3 is 76 in 8 bits (0.3f * 255 is 76.5 in float, to even). Over dst 2:
  // 8-bit: 76 + round(2 * 179 / 255 = 1.40) = 77; blending in float would give 76.5 + 1.4 = 77.9 -> 78.
  Framebuffer fb = make(1);
  fb.clearColor(0, {2.0f / 255.0f, 2.0f / 255.0f, 2.0f / 255.0f, 0.0f});
  blend1(fb, gfx::blendOver(), {1.0f, 1.0f, 1.0f, 0.3f});
  EXPECT_EQ(bytes(fb)[0], 77);
  EXPECT_EQ(bytes(fb)[3], 76);
}

TEST(Merger, Unorm8ClampsSourceAndConstants) {
  Framebuffer fb = make(1);
  fb.clearColor(0, {0, 0, 0, 0});
  // src (2, -1, 0.5, 1) times constants (4, 0.5, -3, 1): clamped to (1, 0, 0.5, 1) x (1, 0.5, 0, 1).
  blend1(fb, blendOf(BlendFactor::ConstantColor, BlendFactor::Zero), {2.0f, -1.0f, 0.5f, 1.0f}, {},
         {4.0f, 0.5f, -3.0f, 1.0f});
  EXPECT_EQ(bytes(fb)[0], 255);
  EXPECT_EQ(bytes(fb)[1], 0);
  EXPECT_EQ(bytes(fb)[2], 0);
  EXPECT_EQ(bytes(fb)[3], 255);
}

TEST(Merger, DualSourceBlendUsesSrc1) {
  Framebuffer fb = make(1);
  const uint8_t dst[4] = {10, 100, 200, 50};
  setBytes(fb, dst);
  gfx::BlendTargetState bt = blendOf(BlendFactor::Src1Color, BlendFactor::OneMinusSrc1Color);
  bt.srcAlpha = BlendFactor::Src1Alpha;
  bt.dstAlpha = BlendFactor::OneMinusSrc1Alpha;
  blend1(fb, bt, {1, 1, 1, 1}, {0.2f, 0.4f, 0.6f, 0.8f}); // S1 = 51, 102, 153, 204
  // 51 + round(10 * 204 / 255 = 8); 102 + round(100 * 153 / 255 = 60); 153 + round(200 * 102 / 255 = 80);
  // alpha 204 + round(50 * 51 / 255 = 10).
  EXPECT_EQ(bytes(fb)[0], 59);
  EXPECT_EQ(bytes(fb)[1], 162);
  EXPECT_EQ(bytes(fb)[2], 233);
  EXPECT_EQ(bytes(fb)[3], 214);
}

TEST(Merger, SrcAlphaSaturateIsMinOfSrcAlphaAndOneMinusDstAlpha) {
  for (int dstAlpha : {50, 100}) {
    Framebuffer fb = make(1);
    const uint8_t dst[4] = {0, 0, 0, uint8_t(dstAlpha)};
    setBytes(fb, dst);
    blend1(fb, blendOf(BlendFactor::SrcAlphaSaturate, BlendFactor::Zero), {1, 1, 1, 0.8f}); // As = 204
    EXPECT_EQ(bytes(fb)[0], dstAlpha == 50 ? 204 : 155); // min(204, 205) / min(204, 155)
    EXPECT_EQ(bytes(fb)[3], 204);                        // alpha factor is one
  }
}

TEST(Merger, WriteMaskKeepsChannelsWithAndWithoutBlending) {
  const uint8_t dst[4] = {10, 100, 200, 50};
  for (bool enable : {false, true}) {
    Framebuffer fb = make(1);
    setBytes(fb, dst);
    gfx::BlendTargetState bt = blendOf(BlendFactor::One, BlendFactor::One);
    bt.enable = enable;
    bt.writeMask = gfx::ColorWrite::R | gfx::ColorWrite::B;
    blend1(fb, bt, {0.2f, 0.4f, 0.6f, 0.8f});
    EXPECT_EQ(bytes(fb)[0], enable ? 61 : 51);
    EXPECT_EQ(bytes(fb)[1], 100);
    EXPECT_EQ(bytes(fb)[2], enable ? 255 : 153);
    EXPECT_EQ(bytes(fb)[3], 50);
  }
  Framebuffer fb = make(1);
  setBytes(fb, dst);
  gfx::BlendTargetState off;
  off.writeMask = 0;
  blend1(fb, off, {1, 1, 1, 1});
  EXPECT_EQ(std::memcmp(bytes(fb), dst, 4), 0);
}

TEST(Merger, OnlyCoveredSamplesAreWritten) {
  Framebuffer fb = make(4);
  fb.clearColor(0, {0, 0, 1, 0});
  blend1(fb, gfx::BlendTargetState{}, {1, 0, 0, 1}, {}, {}, 0b0101);
  for (uint32_t s = 0; s < 4; ++s) {
    const bool on = s == 0 || s == 2;
    EXPECT_EQ(bytes(fb, 0, s)[0], on ? 255 : 0) << s;
    EXPECT_EQ(bytes(fb, 0, s)[2], on ? 0 : 255) << s;
  }
  EXPECT_EQ(fb.colorBytes(0, 0, 0, 0)[2], 255); // the neighbour pixel is untouched
}

TEST(Merger, SrgbBlendsInLinearLight) {
  Framebuffer fb = make(1, ColorFormat::RGBA8_SRGB);
  fb.clearColor(0, {0, 0, 0, 1});
  const glm::vec4 white(1.0f, 1.0f, 1.0f, 0.5f);
  blend1(fb, gfx::blendOver(), white);
  EXPECT_EQ(bytes(fb)[0], 188); // linear 0.5, encoded: 187.52
  EXPECT_EQ(bytes(fb)[3], 255); // alpha 0.5 * 1 + 1 * 0.5
  blend1(fb, gfx::blendOver(), white);
  // 0.5 + 0.5 * decode(188) = 0.5 + 0.5 * 0.502886 = 0.751443 -> 224.80 (UNORM reads 192)
  EXPECT_EQ(bytes(fb)[0], 225);
  EXPECT_EQ(bytes(fb)[1], 225);
  EXPECT_EQ(bytes(fb)[2], 225);
}

TEST(Merger, SrgbClampsTheSourceAndTheConstants) {
  Framebuffer fb = make(1, ColorFormat::RGBA8_SRGB);
  fb.clearColor(0, {0, 0, 0, 0});
  blend1(fb, blendOf(BlendFactor::ConstantColor, BlendFactor::Zero), {2.0f, 0.5f, 0.5f, 1.0f}, {},
         {1.0f, 2.0f, -1.0f, 1.0f});
  EXPECT_EQ(bytes(fb)[0], 255); // min(2, 1) * 1
  EXPECT_EQ(bytes(fb)[1], 188); // 0.5 * min(2, 1)
  EXPECT_EQ(bytes(fb)[2], 0);   // 0.5 * max(-1, 0)
  EXPECT_EQ(bytes(fb)[3], 255);
}

TEST(Merger, HalfBlendsInFloatWithoutClamping) {
  Framebuffer fb = make(1, ColorFormat::RGBA16_SFLOAT);
  fb.clearColor(0, {1.5f, 1.0f, 0.25f, 0.5f});
  blend1(fb, blendOf(BlendFactor::One, BlendFactor::One), {2.0f, -3.0f, 0.5f, 0.25f});
  EXPECT_EQ(fb.load(0, 1, 0, 0), glm::vec4(3.5f, -2.0f, 0.75f, 0.75f));
  blend1(fb, blendOf(BlendFactor::One, BlendFactor::One, BlendOp::ReverseSubtract), {4.0f, 0.0f, 1.0f, 0.0f});
  EXPECT_EQ(fb.load(0, 1, 0, 0), glm::vec4(-0.5f, -2.0f, -0.25f, 0.75f));
}

// The float path, every factor: S = (0.25, 0.5, 0.75, 0.5), D = (1, 2, 0.5, 0.25), C = (0.5, 0.25, 2, 0.75),
// S1 = (0.125, 1, 0.5, 0.25), all exact in half. Factor values by hand; products are exact too.
TEST(Merger, HalfEveryBlendFactor) {
  const glm::vec4 S(0.25f, 0.5f, 0.75f, 0.5f), D(1.0f, 2.0f, 0.5f, 0.25f), C(0.5f, 0.25f, 2.0f, 0.75f),
      S1(0.125f, 1.0f, 0.5f, 0.25f);
  struct Row {
    BlendFactor f;
    glm::vec4 v;
  };
  const Row rows[] = {
      {BlendFactor::Zero, {0, 0, 0, 0}},
      {BlendFactor::One, {1, 1, 1, 1}},
      {BlendFactor::SrcColor, {0.25f, 0.5f, 0.75f, 0.5f}},
      {BlendFactor::OneMinusSrcColor, {0.75f, 0.5f, 0.25f, 0.5f}},
      {BlendFactor::DstColor, {1, 2, 0.5f, 0.25f}},
      {BlendFactor::OneMinusDstColor, {0, -1, 0.5f, 0.75f}},
      {BlendFactor::SrcAlpha, {0.5f, 0.5f, 0.5f, 0.5f}},
      {BlendFactor::OneMinusSrcAlpha, {0.5f, 0.5f, 0.5f, 0.5f}},
      {BlendFactor::DstAlpha, {0.25f, 0.25f, 0.25f, 0.25f}},
      {BlendFactor::OneMinusDstAlpha, {0.75f, 0.75f, 0.75f, 0.75f}},
      {BlendFactor::ConstantColor, {0.5f, 0.25f, 2, 0.75f}},
      {BlendFactor::OneMinusConstantColor, {0.5f, 0.75f, -1, 0.25f}},
      {BlendFactor::ConstantAlpha, {0.75f, 0.75f, 0.75f, 0.75f}},
      {BlendFactor::OneMinusConstantAlpha, {0.25f, 0.25f, 0.25f, 0.25f}},
      {BlendFactor::SrcAlphaSaturate, {0.5f, 0.5f, 0.5f, 1}}, // min(0.5, 1 - 0.25)
      {BlendFactor::Src1Color, {0.125f, 1, 0.5f, 0.25f}},
      {BlendFactor::OneMinusSrc1Color, {0.875f, 0, 0.5f, 0.75f}},
      {BlendFactor::Src1Alpha, {0.25f, 0.25f, 0.25f, 0.25f}},
      {BlendFactor::OneMinusSrc1Alpha, {0.75f, 0.75f, 0.75f, 0.75f}},
  };
  static_assert(std::size(rows) == size_t(BlendFactor::Count));
  for (const Row& r : rows) {
    Framebuffer fb = make(1, ColorFormat::RGBA16_SFLOAT);
    fb.clearColor(0, D);
    blend1(fb, blendOf(r.f, BlendFactor::Zero), S, S1, C);
    EXPECT_EQ(fb.load(0, 1, 0, 0), S * r.v) << gfx::name(r.f) << " src";
    fb.clearColor(0, D);
    blend1(fb, blendOf(BlendFactor::Zero, r.f), S, S1, C);
    EXPECT_EQ(fb.load(0, 1, 0, 0), D * r.v) << gfx::name(r.f) << " dst";
  }
}

TEST(Merger, EachTargetHasItsOwnStateAndFormat) {
  Framebuffer fb = make(1, ColorFormat::RGBA8_UNORM, gfx::DepthFormat::None, 2);
  FramebufferDesc d = fb.desc();
  d.color[1] = ColorFormat::RGBA16_SFLOAT;
  fb = std::move(Framebuffer::create(d)).value();
  fb.clearColor(0, {0, 0, 0, 0});
  fb.clearColor(1, {1, 1, 1, 1});
  gfx::BlendState bs;
  bs.targets[1] = blendOf(BlendFactor::One, BlendFactor::One);
  gfx::TargetFormats tf;
  tf.colorCount = 2;
  tf.color[1] = ColorFormat::RGBA16_SFLOAT;
  FragmentColors fc;
  fc.color[0] = {1, 0, 0, 1};
  fc.color[1] = {0.5f, 2.0f, 0.0f, -1.0f};
  blendAndWrite(fb, bs, tf, 1, 0, 1, fc);
  EXPECT_EQ(bytes(fb, 0)[0], 255);
  EXPECT_EQ(fb.load(1, 1, 0, 0), glm::vec4(1.5f, 3.0f, 1.0f, 0.0f));
  tf.colorCount = 1; // the pipeline writes one target: the second keeps its value
  fc.color[1] = {9, 9, 9, 9};
  blendAndWrite(fb, bs, tf, 1, 0, 1, fc);
  EXPECT_EQ(fb.load(1, 1, 0, 0), glm::vec4(1.5f, 3.0f, 1.0f, 0.0f));
}

} // namespace
} // namespace rtr::ref
