// The draw driver's optional and multisample paths with tiny C++ stages, against hand-worked values:
// the geometry stage (0..n triangles per input, order preserved, note §3.5), alpha to coverage at 4
// samples (the merger's rule "sample s on iff alpha > s/4", applied by the driver), per-sample depth under
// MSAA, discard, and the early/late test choice (a discarded fragment must not write depth).
#include "reference/pipeline.h"
#include "reference/raster.h"

#include <gtest/gtest.h>
#include <vector>

namespace rtr::ref {
namespace {

// A clip-space triangle list straight from an array.
class Positions final : public VertexStage {
public:
  std::vector<glm::vec4> pos;
  void run(uint32_t vi, uint32_t, ClipVertex& out) const override { out.position = pos[vi]; }
};

// A constant colour; optionally discards every pixel.
class Constant final : public FragmentStage {
public:
  glm::vec4 color{1.0f};
  bool discardAll = false;
  bool mayDiscard() const override { return discardAll; }
  void run(const FragmentQuad&, FragmentQuadOutput& out) const override {
    for (int i = 0; i < 4; ++i) out.pixel[i].color[0] = color;
    if (discardAll) out.discardMask = 0xf;
  }
};

// Emits `copies` copies of each input triangle, copy k moved right by k * shift (clip units), and writes
// varying 0 = k so a fragment stage can tell them apart.
class Copies final : public GeometryStage {
public:
  int copies = 1;
  float shift = 0.0f;
  void run(const std::array<ClipVertex, 3>& in, std::vector<std::array<ClipVertex, 3>>& out) const override {
    for (int k = 0; k < copies; ++k) {
      std::array<ClipVertex, 3>& t = out.emplace_back(in);
      for (ClipVertex& v : t) {
        v.position.x += shift * float(k) * v.position.w;
        v.varyings[0] = float(k);
      }
    }
  }
};

// Colour from varying 0: copy 0 red, copy 1 green (flat, so no interpolation question).
class ByCopy final : public FragmentStage {
public:
  bool mayDiscard() const override { return false; }
  void run(const FragmentQuad& q, FragmentQuadOutput& out) const override {
    for (int i = 0; i < 4; ++i)
      out.pixel[i].color[0] = q.varyings[i][0] < 0.5f ? glm::vec4(1, 0, 0, 1) : glm::vec4(0, 1, 0, 1);
  }
};

Framebuffer makeFb(uint32_t w, uint32_t h, uint32_t samples, gfx::DepthFormat d = gfx::DepthFormat::None) {
  FramebufferDesc fd;
  fd.width = w, fd.height = h, fd.samples = samples, fd.color[0] = gfx::ColorFormat::RGBA8_UNORM,
  fd.depth = d;
  Result<Framebuffer> fb = Framebuffer::create(fd);
  EXPECT_TRUE(fb.ok());
  fb->clearColor(0, glm::vec4(0.0f));
  if (d != gfx::DepthFormat::None) fb->clearDepthStencil(1.0f, 0);
  return std::move(fb.value());
}

gfx::PipelineDesc descFor(const Framebuffer& fb) {
  gfx::PipelineDesc d;
  d.multisample.samples = uint8_t(fb.samples());
  d.targets.color[0] = fb.desc().color[0];
  d.targets.depth = fb.desc().depth;
  return d;
}

// Two triangles covering the whole target (clip space [-1, 1]^2) at depth z.
std::vector<glm::vec4> fullScreen(float z) {
  return {{-1, -1, z, 1}, {1, -1, z, 1}, {1, 1, z, 1}, {-1, -1, z, 1}, {1, 1, z, 1}, {-1, 1, z, 1}};
}

// The left half of the target ([-1, 0] in x), as one triangle pair.
std::vector<glm::vec4> leftHalf(float z) {
  return {{-1, -1, z, 1}, {0, -1, z, 1}, {0, 1, z, 1}, {-1, -1, z, 1}, {0, 1, z, 1}, {-1, 1, z, 1}};
}

Result<void> drawOnce(Device& dev, Framebuffer& fb, const gfx::PipelineDesc& desc, const Positions& vs,
                      const FragmentStage& fs, const GeometryStage* gs = nullptr, int varyings = 0) {
  DrawCall c;
  c.desc = &desc;
  c.vertex = &vs;
  c.geometry = gs;
  c.fragment = &fs;
  c.varyings.count = uint8_t(varyings);
  for (auto& m : c.varyings.mode) m = Interpolation::Flat;
  c.count = uint32_t(vs.pos.size());
  return dev.draw(fb, c);
}

TEST(PipelineStages, GeometryStageEmittingNothingDrawsNothing) {
  Device dev(2);
  Framebuffer fb = makeFb(16, 16, 1);
  Positions vs;
  vs.pos = fullScreen(0.5f);
  Constant fs;
  Copies none;
  none.copies = 0;
  ASSERT_TRUE(drawOnce(dev, fb, descFor(fb), vs, fs, &none).ok());
  for (uint32_t y = 0; y < 16; ++y)
    for (uint32_t x = 0; x < 16; ++x) ASSERT_EQ(fb.colorBytes(0, x, y, 0)[0], 0) << x << "," << y;
}

// Two copies of the left half, the second shifted by one clip unit onto the right half: every pixel is
// covered once, the left by copy 0 (red) and the right by copy 1 (green).
TEST(PipelineStages, GeometryStageCopiesLandWhereTheyWereSent) {
  Device dev(2);
  Framebuffer fb = makeFb(16, 16, 1);
  Positions vs;
  vs.pos = leftHalf(0.5f);
  ByCopy fs;
  Copies two;
  two.copies = 2;
  two.shift = 1.0f;
  ASSERT_TRUE(drawOnce(dev, fb, descFor(fb), vs, fs, &two, 1).ok());
  for (uint32_t y = 0; y < 16; ++y)
    for (uint32_t x = 0; x < 16; ++x) {
      const uint8_t* p = fb.colorBytes(0, x, y, 0);
      ASSERT_EQ(p[0], x < 8 ? 255 : 0) << x << "," << y;
      ASSERT_EQ(p[1], x < 8 ? 0 : 255) << x << "," << y;
    }
}

// The geometry stage's output order is the primitive order: two copies in the same place, no depth test,
// no blending: the last one (copy 1, green) must win everywhere, for any thread count.
TEST(PipelineStages, GeometryStageOrderIsKept) {
  for (unsigned threads : {1u, 2u, 3u}) {
    Device dev(threads);
    Framebuffer fb = makeFb(32, 24, 1);
    Positions vs;
    vs.pos = fullScreen(0.5f);
    ByCopy fs;
    Copies two;
    two.copies = 2;
    ASSERT_TRUE(drawOnce(dev, fb, descFor(fb), vs, fs, &two, 1).ok());
    for (uint32_t y = 0; y < 24; ++y)
      for (uint32_t x = 0; x < 32; ++x)
        ASSERT_EQ(fb.colorBytes(0, x, y, 0)[1], 255) << threads << ": " << x << "," << y;
  }
}

// Alpha to coverage at 4 samples with alpha 0.6: samples 0, 1, 2 on (0.6 > 0, 0.25, 0.5), sample 3 off
// (0.6 <= 0.75). Resolve of UNORM = mean of the bytes, halves up: red (255*3 + 0 + 2) >> 2 = 191; alpha is
// stored as round(0.6 * 255) = 153 on the covered samples: (153*3 + 2) >> 2 = 115.
TEST(PipelineStages, AlphaToCoverageKeepsTheSamplesBelowAlpha) {
  Device dev(2);
  Framebuffer fb = makeFb(8, 8, 4);
  gfx::PipelineDesc desc = descFor(fb);
  desc.multisample.alphaToCoverage = true;
  Positions vs;
  vs.pos = fullScreen(0.5f);
  Constant fs;
  fs.color = glm::vec4(1.0f, 0.0f, 0.0f, 0.6f);
  ASSERT_TRUE(drawOnce(dev, fb, desc, vs, fs).ok());
  for (uint32_t s = 0; s < 4; ++s) EXPECT_EQ(fb.colorBytes(0, 3, 3, s)[0], s < 3 ? 255 : 0) << "sample " << s;
  const Image im = fb.resolve(0);
  EXPECT_EQ(im.u8[im.index(3, 3, 0)], 191);
  EXPECT_EQ(im.u8[im.index(3, 3, 3)], 115);
}

// Per-sample depth: a plane tilted in x (z from 0 at the left edge to 1 at the right) drawn after a flat
// plane at z = 0.5 with depth test Less. Samples left of the screen's centre line are nearer on the tilted
// plane. In the pixel straddling the middle (x = 7 of 16, sample x offsets 3/8, 7/8, 1/8, 5/8 px) the
// tilted plane's z at sample s is (7 + offset_s) / 16 — under 0.5 for every sample (7.875 / 16 < 0.5), and
// in pixel x = 8 over 0.5 for every sample. So pixels 0..7 are fully tilted-colour, 8..15 keep the flat one.
TEST(PipelineStages, MsaaDepthIsPerSample) {
  Device dev(2);
  Framebuffer fb = makeFb(16, 4, 4, gfx::DepthFormat::D32_SFLOAT);
  gfx::PipelineDesc desc = descFor(fb);
  desc.depthStencil.depthTest = true;
  desc.depthStencil.depthWrite = true;
  Positions flat;
  flat.pos = fullScreen(0.5f);
  Constant red;
  red.color = glm::vec4(1, 0, 0, 1);
  ASSERT_TRUE(drawOnce(dev, fb, desc, flat, red).ok());
  Positions tilted;
  tilted.pos = {{-1, -1, 0, 1}, {1, -1, 1, 1}, {1, 1, 1, 1}, {-1, -1, 0, 1}, {1, 1, 1, 1}, {-1, 1, 0, 1}};
  Constant green;
  green.color = glm::vec4(0, 1, 0, 1);
  ASSERT_TRUE(drawOnce(dev, fb, desc, tilted, green).ok());
  for (uint32_t x = 0; x < 16; ++x)
    for (uint32_t s = 0; s < 4; ++s) {
      const uint8_t* p = fb.colorBytes(0, x, 1, s);
      EXPECT_EQ(p[1], x < 8 ? 255 : 0) << x << " sample " << s;
      EXPECT_FLOAT_EQ(fb.depth(x, 1, s), x < 8 ? (float(x) + float(kSamples4x[s].x) / 256.0f) / 16.0f : 0.5f)
          << x << " sample " << s;
    }
}

// A shader that may discard gets late tests: a fully discarded draw must leave depth untouched, so a
// later draw behind it (z = 0.7 against the cleared 1.0) still passes.
TEST(PipelineStages, DiscardedFragmentsWriteNoDepth) {
  Device dev(2);
  Framebuffer fb = makeFb(8, 8, 1, gfx::DepthFormat::D32_SFLOAT);
  gfx::PipelineDesc desc = descFor(fb);
  desc.depthStencil.depthTest = true;
  desc.depthStencil.depthWrite = true;
  Positions near;
  near.pos = fullScreen(0.2f);
  Constant discarding;
  discarding.discardAll = true;
  ASSERT_TRUE(drawOnce(dev, fb, desc, near, discarding).ok());
  EXPECT_EQ(fb.depth(4, 4, 0), 1.0f);
  Positions far;
  far.pos = fullScreen(0.7f);
  Constant white;
  ASSERT_TRUE(drawOnce(dev, fb, desc, far, white).ok());
  EXPECT_EQ(fb.colorBytes(0, 4, 4, 0)[0], 255);
  EXPECT_FLOAT_EQ(fb.depth(4, 4, 0), 0.7f);
}

} // namespace
} // namespace rtr::ref
