// The draw driver with tiny C++ stages, against expectations worked out by hand: coverage counted with
// additive blending, Vulkan's strip/fan vertex order and facing (area sign computed in the comments),
// perspective-correct vs noperspective values at one pixel, flat from the provoking vertex, instancing,
// vertex shading once per unique vertex, and identical bytes for any thread count.
#include "reference/pipeline.h"

#include <atomic>
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <random>
#include <vector>

namespace rtr::ref {
namespace {

// gl_Position and varyings straight from arrays; instance i moves x by i * dx (clip units).
class ArrayVertex final : public VertexStage {
public:
  std::vector<glm::vec4> pos;
  std::vector<std::array<float, 4>> var;
  std::vector<float> sizes; // gl_PointSize per vertex (empty: 1)
  float dx = 0.0f;
  bool instanceVarying = false; // varying 3 := gl_InstanceIndex
  mutable std::atomic<int> calls{0};
  void run(uint32_t vi, uint32_t ii, ClipVertex& out) const override {
    ++calls;
    out.position = pos[vi];
    out.position.x += dx * float(ii) * out.position.w;
    for (int j = 0; j < 4; ++j) out.varyings[j] = var.empty() ? 0.0f : var[vi][j];
    if (instanceVarying) out.varyings[3] = float(ii);
    out.pointSize = sizes.empty() ? 1.0f : sizes[vi];
  }
};

// Writes the first four varyings as RGBA (optionally scaled), or a constant colour.
class VaryingColor final : public FragmentStage {
public:
  float scale = 1.0f;
  bool constant = false;
  glm::vec4 color{0.0f};
  bool mayDiscard() const override { return false; }
  void run(const FragmentQuad& q, FragmentQuadOutput& out) const override {
    for (int i = 0; i < 4; ++i) {
      const auto& v = q.varyings[i];
      out.pixel[i].color[0] = constant ? color : glm::vec4(v[0], v[1], v[2], v[3]) * scale;
    }
  }
};

Framebuffer makeFb(uint32_t w, uint32_t h, gfx::ColorFormat f = gfx::ColorFormat::RGBA8_UNORM,
                   gfx::DepthFormat d = gfx::DepthFormat::None) {
  FramebufferDesc fd;
  fd.width = w, fd.height = h, fd.color[0] = f, fd.depth = d;
  Result<Framebuffer> fb = Framebuffer::create(fd);
  EXPECT_TRUE(fb.ok());
  fb->clearColor(0, glm::vec4(0.0f));
  if (d != gfx::DepthFormat::None) fb->clearDepthStencil(1.0f, 0);
  return std::move(fb.value());
}

gfx::PipelineDesc descFor(const Framebuffer& fb,
                          gfx::PrimitiveTopology t = gfx::PrimitiveTopology::TriangleList) {
  gfx::PipelineDesc d;
  d.inputAssembly.topology = t;
  d.targets.color[0] = fb.desc().color[0];
  d.targets.depth = fb.desc().depth;
  return d;
}

VaryingLayout layout(int n, Interpolation m = Interpolation::Perspective) {
  VaryingLayout l;
  l.count = uint8_t(n);
  for (int j = 0; j < n; ++j) l.mode[j] = m;
  return l;
}

uint8_t red(const Framebuffer& fb, uint32_t x, uint32_t y) {
  return fb.colorBytes(0, x, y, 0)[0];
}

// Two triangles sharing the diagonal cover a 37 x 29 target (odd sizes: helper pixels outside). Additive
// blending of 0.25 (stored as 64 in UNORM) shows a pixel drawn once as 64, twice as 128.
TEST(Pipeline, FullScreenPairCoversEveryPixelOnce) {
  for (unsigned threads : {1u, 2u}) {
    Framebuffer fb = makeFb(37, 29);
    gfx::PipelineDesc d = descFor(fb);
    d.blend.targets[0] = gfx::blendAdditive();
    d.blend.targets[0].srcColor = gfx::BlendFactor::One;
    ArrayVertex vs;
    vs.pos = {{-1, -1, 0.5f, 1}, {1, -1, 0.5f, 1}, {1, 1, 0.5f, 1}, {-1, 1, 0.5f, 1}};
    const uint32_t idx[6] = {0, 1, 2, 0, 2, 3};
    VaryingColor fs;
    fs.constant = true, fs.color = {0.25f, 0, 0, 1};
    Device dev(threads);
    DrawCall call;
    call.desc = &d, call.vertex = &vs, call.fragment = &fs, call.indices = idx, call.count = 6;
    ASSERT_TRUE(dev.draw(fb, call).ok());
    int wrong = 0;
    for (uint32_t y = 0; y < 29; ++y)
      for (uint32_t x = 0; x < 37; ++x) wrong += red(fb, x, y) != 64;
    EXPECT_EQ(wrong, 0) << threads << " threads";
    EXPECT_EQ(vs.calls.load(), 4); // once per unique vertex
  }
}

// Strip v0 = (-1,-1), v1 = (-1,1), v2 = (1,-1), v3 = (1,1) on W x H: framebuffer v0 = (0,0), v1 = (0,H),
// v2 = (W,0), v3 = (W,H). Vulkan order: t0 = (v0,v1,v2), t1 = (v1,v3,v2). Vulkan area
// a = -1/2 sum(x_i y_{i+1} - x_{i+1} y_i): t0: sum = -WH, a > 0 (CCW); t1: sum = -WH, a > 0 (CCW).
// Flat colour = the provoking (first) vertex's value: t0 -> v0 = 10, t1 -> v1 = 20 (the OpenGL-style
// order (i+1, i, i+2) would give t1 -> v2 = 30).
TEST(Pipeline, StripOrderFacingAndProvokingVertex) {
  Framebuffer fb = makeFb(16, 16);
  gfx::PipelineDesc d = descFor(fb, gfx::PrimitiveTopology::TriangleStrip);
  ArrayVertex vs;
  vs.pos = {{-1, -1, 0.5f, 1}, {-1, 1, 0.5f, 1}, {1, -1, 0.5f, 1}, {1, 1, 0.5f, 1}};
  vs.var = {{10, 0, 0, 1}, {20, 0, 0, 1}, {30, 0, 0, 1}, {40, 0, 0, 1}};
  VaryingColor fs;
  fs.scale = 1.0f / 255;
  Device dev(2);
  DrawCall call;
  call.desc = &d, call.vertex = &vs, call.fragment = &fs, call.count = 4;
  call.varyings = layout(4, Interpolation::Flat);
  d.raster.cull = gfx::CullMode::Front; // both CCW = front with the default front face: nothing drawn
  ASSERT_TRUE(dev.draw(fb, call).ok());
  EXPECT_EQ(red(fb, 1, 1), 0);
  EXPECT_EQ(red(fb, 14, 14), 0);
  d.raster.cull = gfx::CullMode::Back;
  ASSERT_TRUE(dev.draw(fb, call).ok());
  EXPECT_EQ(red(fb, 1, 1), 10);   // in t0 (x/W + y/H < 1)
  EXPECT_EQ(red(fb, 14, 14), 20); // in t1
}

// Fan v0 = (-1,-1), v1 = (1,-1), v2 = (1,1), v3 = (-1,1): framebuffer (0,0), (W,0), (W,H), (0,H). Vulkan
// order t_i = (v_{i+1}, v_{i+2}, v0): t0 = (v1,v2,v0): sum = WH, a < 0 (CW); t1 = (v2,v3,v0): sum = WH,
// CW. Provoking: t0 -> v1 = 20 (upper right half), t1 -> v2 = 30.
TEST(Pipeline, FanOrderFacingAndProvokingVertex) {
  Framebuffer fb = makeFb(16, 16);
  gfx::PipelineDesc d = descFor(fb, gfx::PrimitiveTopology::TriangleFan);
  ArrayVertex vs;
  vs.pos = {{-1, -1, 0.5f, 1}, {1, -1, 0.5f, 1}, {1, 1, 0.5f, 1}, {-1, 1, 0.5f, 1}};
  vs.var = {{10, 0, 0, 1}, {20, 0, 0, 1}, {30, 0, 0, 1}, {40, 0, 0, 1}};
  VaryingColor fs;
  fs.scale = 1.0f / 255;
  Device dev(2);
  DrawCall call;
  call.desc = &d, call.vertex = &vs, call.fragment = &fs, call.count = 4;
  call.varyings = layout(4, Interpolation::Flat);
  d.raster.cull = gfx::CullMode::Back; // CW is back with the default front face
  ASSERT_TRUE(dev.draw(fb, call).ok());
  EXPECT_EQ(red(fb, 14, 1), 0);
  d.raster.cull = gfx::CullMode::Front;
  ASSERT_TRUE(dev.draw(fb, call).ok());
  EXPECT_EQ(red(fb, 14, 1), 20);
  EXPECT_EQ(red(fb, 1, 14), 30);
}

// Triangle A = NDC (-1,-1) w 1, B = NDC (1,-1) w 4, C = NDC (-1,1) w 1 on 16 x 16: framebuffer A = (0,0),
// B = (16,0), C = (0,16). At pixel (3,5), centre (3.5,5.5): b_B = 3.5/16, b_C = 5.5/16, b_A = 7/16.
// u = (0 at A, 1 at B, 0 at C): noperspective u = b_B = 0.21875; perspective
// u = (b_B/4) / (b_A + b_B/4 + b_C) = 0.0546875 / 0.8359375 = 0.0654206.
TEST(Pipeline, PerspectiveCorrectVersusNoPerspective) {
  Framebuffer fb = makeFb(16, 16, gfx::ColorFormat::RGBA16_SFLOAT);
  gfx::PipelineDesc d = descFor(fb);
  ArrayVertex vs;
  vs.pos = {{-1, -1, 0, 1}, {4, -4, 0, 4}, {-1, 1, 0, 1}};
  vs.var = {{0, 0, 0, 1}, {1, 1, 0, 1}, {0, 0, 0, 1}};
  VaryingColor fs;
  Device dev(1);
  DrawCall call;
  call.desc = &d, call.vertex = &vs, call.fragment = &fs, call.count = 3;
  call.varyings = layout(4);
  call.varyings.mode[1] = Interpolation::NoPerspective;
  ASSERT_TRUE(dev.draw(fb, call).ok());
  const glm::vec4 c = fb.load(0, 3, 5, 0);
  EXPECT_NEAR(c.r, 0.0654206f, 1e-4f); // half float: 11-bit mantissa
  EXPECT_NEAR(c.g, 0.21875f, 1e-4f);
}

// Three instances from firstInstance 2 of a small triangle moved by 0.5 clip units (4 px on 16 px) per
// instance; the flat varying 3 carries gl_InstanceIndex into alpha.
TEST(Pipeline, InstancingUsesFirstInstance) {
  Framebuffer fb = makeFb(16, 4);
  gfx::PipelineDesc d = descFor(fb);
  ArrayVertex vs;
  // Covers pixel centres x in [0, 2) of row 1 for instance 0 (framebuffer x 0..3, y 0..4).
  vs.pos = {{-1, -1, 0.5f, 1}, {-1, 1, 0.5f, 1}, {-0.625f, -1, 0.5f, 1}};
  vs.var = {{1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}};
  vs.dx = 0.5f, vs.instanceVarying = true;
  VaryingColor fs;
  fs.scale = 1.0f / 255;
  Device dev(2);
  DrawCall call;
  call.desc = &d, call.vertex = &vs, call.fragment = &fs, call.count = 3;
  call.firstInstance = 2, call.instanceCount = 3;
  call.varyings = layout(4, Interpolation::Flat);
  ASSERT_TRUE(dev.draw(fb, call).ok());
  EXPECT_EQ(vs.calls.load(), 9);
  // Instance i starts at framebuffer x = 4 * i: instances 2, 3, 4 cover x = 8, 12, 16 (off the target).
  for (uint32_t x : {0u, 4u}) EXPECT_EQ(fb.colorBytes(0, x, 1, 0)[3], 0) << x;
  EXPECT_EQ(fb.colorBytes(0, 8, 1, 0)[3], 2);
  EXPECT_EQ(fb.colorBytes(0, 12, 1, 0)[3], 3);
}

// Far-outside vertices (10^4 clip units) are clipped, and the pieces still cover every pixel once.
TEST(Pipeline, HugeTriangleIsClippedAndCoversOnce) {
  Framebuffer fb = makeFb(40, 30);
  gfx::PipelineDesc d = descFor(fb);
  d.blend.targets[0] = gfx::blendAdditive();
  d.blend.targets[0].srcColor = gfx::BlendFactor::One;
  ArrayVertex vs;
  vs.pos = {{-1e4f, -1, 0.5f, 1}, {1e4f, -1, 0.5f, 1}, {0, 1e4f, 0.5f, 1}};
  VaryingColor fs;
  fs.constant = true, fs.color = {0.25f, 0, 0, 1};
  Device dev(2);
  DrawCall call;
  call.desc = &d, call.vertex = &vs, call.fragment = &fs, call.count = 3;
  ASSERT_TRUE(dev.draw(fb, call).ok());
  int wrong = 0;
  for (uint32_t y = 0; y < 30; ++y)
    for (uint32_t x = 0; x < 40; ++x) wrong += red(fb, x, y) != 64;
  EXPECT_EQ(wrong, 0);
}

TEST(Pipeline, BehindTheEyeDrawsNothing) {
  Framebuffer fb = makeFb(8, 8);
  gfx::PipelineDesc d = descFor(fb);
  ArrayVertex vs;
  vs.pos = {{-1, -1, 0.5f, -1}, {1, -1, 0.5f, -1}, {0, 1, 0.5f, -1}};
  VaryingColor fs;
  fs.constant = true, fs.color = {1, 1, 1, 1};
  Device dev(1);
  DrawCall call;
  call.desc = &d, call.vertex = &vs, call.fragment = &fs, call.count = 3;
  ASSERT_TRUE(dev.draw(fb, call).ok());
  int drawn = 0;
  for (uint32_t y = 0; y < 8; ++y)
    for (uint32_t x = 0; x < 8; ++x) drawn += red(fb, x, y) != 0;
  EXPECT_EQ(drawn, 0);
}

// Many overlapping, partly off-screen triangles with depth test and 50 % blending: order-dependent
// output, which must be byte-identical for 1, 2 and 3 threads (tiles and workers never reorder).
TEST(Pipeline, ThreadCountDoesNotChangeTheResult) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.4f, 1.4f), z(0.0f, 1.0f), c(0.0f, 1.0f);
  ArrayVertex vs;
  for (int i = 0; i < 3 * 400; ++i) {
    vs.pos.push_back({u(rng), u(rng), z(rng), 1.0f});
    vs.var.push_back({c(rng), c(rng), c(rng), 0.5f});
  }
  VaryingColor fs;
  std::vector<std::vector<uint8_t>> results;
  for (unsigned threads : {1u, 2u, 3u}) {
    Framebuffer fb = makeFb(203, 157, gfx::ColorFormat::RGBA8_SRGB, gfx::DepthFormat::D32_SFLOAT);
    gfx::PipelineDesc d = descFor(fb);
    d.depthStencil.depthTest = true, d.depthStencil.depthWrite = true;
    d.depthStencil.depthCompare = gfx::CompareOp::LessOrEqual;
    d.blend.targets[0] = gfx::blendOver();
    Device dev(threads);
    ASSERT_EQ(dev.threads(), threads);
    DrawCall call;
    call.desc = &d, call.vertex = &vs, call.fragment = &fs, call.count = uint32_t(vs.pos.size());
    call.varyings = layout(4);
    ASSERT_TRUE(dev.draw(fb, call).ok());
    std::vector<uint8_t> bytes;
    for (uint32_t y = 0; y < 157; ++y)
      for (uint32_t x = 0; x < 203; ++x)
        bytes.insert(bytes.end(), fb.colorBytes(0, x, y, 0), fb.colorBytes(0, x, y, 0) + 4);
    results.push_back(bytes);
  }
  size_t nonClear = 0;
  for (size_t i = 0; i < results[0].size(); i += 4) nonClear += results[0][i + 3] != 0;
  EXPECT_GT(nonClear, results[0].size() / 8); // the scene really draws
  EXPECT_TRUE(results[0] == results[1]);
  EXPECT_TRUE(results[0] == results[2]);
}

TEST(Pipeline, UnsupportedStateFailsWithOneLine) {
  Framebuffer fb = makeFb(8, 8);
  ArrayVertex vs;
  vs.pos = {{0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}};
  VaryingColor fs;
  Device dev(1);
  DrawCall call;
  call.vertex = &vs, call.fragment = &fs, call.count = 3;
  gfx::PipelineDesc lines = descFor(fb, gfx::PrimitiveTopology::LineList);
  lines.raster.lineWidth = 0.0f;
  call.desc = &lines;
  Result<void> r = dev.draw(fb, call);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("line width"), std::string::npos) << r.error().message;
  EXPECT_EQ(r.error().message.find('\n'), std::string::npos);
  gfx::PipelineDesc clamp = descFor(fb);
  clamp.raster.depthClamp = true;
  call.desc = &clamp;
  EXPECT_FALSE(dev.draw(fb, call).ok());
  gfx::PipelineDesc msaa = descFor(fb);
  msaa.multisample.samples = 4;
  call.desc = &msaa;
  EXPECT_FALSE(dev.draw(fb, call).ok());
}

// Lines, line strips, points and polygon mode Line over many tiles, with depth test and 50 % blending
// (order-dependent): byte-identical for 1, 2 and 3 threads.
TEST(Pipeline, ThreadCountDoesNotChangeLinesAndPoints) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-1.3f, 1.3f), z(0.0f, 1.0f), c(0.0f, 1.0f), size(1.0f, 6.0f);
  ArrayVertex vs;
  for (int i = 0; i < 3 * 300; ++i) {
    vs.pos.push_back({u(rng), u(rng), z(rng), 1.0f});
    vs.var.push_back({c(rng), c(rng), c(rng), 0.5f});
    vs.sizes.push_back(size(rng));
  }
  VaryingColor fs;
  struct Case {
    gfx::PrimitiveTopology topology;
    gfx::PolygonMode polygon;
    float width;
  };
  const Case cases[] = {{gfx::PrimitiveTopology::LineList, gfx::PolygonMode::Fill, 1.0f},
                        {gfx::PrimitiveTopology::LineStrip, gfx::PolygonMode::Fill, 2.5f},
                        {gfx::PrimitiveTopology::PointList, gfx::PolygonMode::Fill, 1.0f},
                        {gfx::PrimitiveTopology::TriangleList, gfx::PolygonMode::Line, 1.0f}};
  for (const Case& k : cases) {
    std::vector<std::vector<uint8_t>> results;
    for (unsigned threads : {1u, 2u, 3u}) {
      Framebuffer fb = makeFb(203, 157, gfx::ColorFormat::RGBA8_SRGB, gfx::DepthFormat::D32_SFLOAT);
      gfx::PipelineDesc d = descFor(fb, k.topology);
      d.raster.polygon = k.polygon;
      d.raster.lineWidth = k.width;
      d.depthStencil.depthTest = true, d.depthStencil.depthWrite = true;
      d.depthStencil.depthCompare = gfx::CompareOp::LessOrEqual;
      d.blend.targets[0] = gfx::blendOver();
      Device dev(threads);
      DrawCall call;
      call.desc = &d, call.vertex = &vs, call.fragment = &fs, call.count = uint32_t(vs.pos.size());
      call.varyings = layout(4);
      ASSERT_TRUE(dev.draw(fb, call).ok());
      std::vector<uint8_t> bytes;
      for (uint32_t y = 0; y < 157; ++y)
        for (uint32_t x = 0; x < 203; ++x)
          bytes.insert(bytes.end(), fb.colorBytes(0, x, y, 0), fb.colorBytes(0, x, y, 0) + 4);
      results.push_back(bytes);
    }
    size_t drawn = 0;
    for (size_t i = 0; i < results[0].size(); i += 4) drawn += results[0][i + 3] != 0;
    EXPECT_GT(drawn, size_t(1000)) << gfx::name(k.topology); // the draw really covers pixels
    EXPECT_TRUE(results[0] == results[1]) << gfx::name(k.topology) << " " << gfx::name(k.polygon);
    EXPECT_TRUE(results[0] == results[2]) << gfx::name(k.topology) << " " << gfx::name(k.polygon);
  }
}

} // namespace
} // namespace rtr::ref
