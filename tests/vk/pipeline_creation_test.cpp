// PipelineDesc -> VkPipeline on the real device (lavapipe) under validation: one pipeline per value of every
// enum PipelineDesc exposes, plus the boolean and numeric state the device offers. Each creation must
// succeed AND leave zero validation messages (the threshold is exactly zero). The shaders are the built-in
// lit effect (vertex, flat-shading geometry, pixel) with the engine's pipeline layout.
#include "shader/compiler.h"
#include "shaders/builtin.h"
#include "support/paths.h"
#include "vk/check.h"
#include "vk/engine_layout.h"
#include "vk/pipeline.h"
#include "support/vk_fixture.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace rtr::vk {
namespace {

using gfx::PipelineDesc;

enum class Shaders {
  Lit,       // lit.vert + lit.frag: any topology but point-list
  LitPoints, // lit.vert with gl_PointSize written (compiled here from shaders/lit.vert.glsl) + lit.frag
  LitFlat,   // lit.vert + lit_flat.geom + lit.frag: triangle topologies only (the geometry shader takes
             // triangles)
  DualSource // lit.vert + lit_flat.geom + a pixel shader with a second output at location 0, index 1
};

// A pixel shader for dual-source blending (note §5.7 "dual-color blending"): output index 0 is the colour,
// index 1 the per-channel factor the Src1* blend factors read. It consumes the geometry shader's outputs.
constexpr const char* kDualSourceFrag = R"(#version 450
layout(location = 0) in vec3 vWorldPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec4 vColor;
layout(location = 0, index = 0) out vec4 outColor;
layout(location = 0, index = 1) out vec4 outFactor;
void main() {
  outColor = vColor;
  outFactor = vec4(abs(vNormal), 0.5);
}
)";

class PipelineCreation : public test::VkTest {
protected:
  static void SetUpTestSuite() {
    VkTest::SetUpTestSuite();
    if (!haveContext()) return;
    // The engine interface (shaders/lib/interface.glsl, textures.glsl), as the renderer builds it.
    auto layout = createEngineLayout(ctx());
    ASSERT_TRUE(layout) << layout.error().message;
    layout_ = std::move(*layout);

    shader::CompileOptions o;
    o.stage = shader::Stage::Fragment;
    o.fileName = "dual_source.frag";
    auto spv = shader::compileGlsl(kDualSourceFrag, o);
    if (spv)
      dualSourceFrag_ = spv->words;
    else
      dualSourceError_ = spv.error().message;
    compileLitVertWithPointSize();
  }

  // Point-list pipelines without a geometry shader must write PointSize (VUID-VkGraphicsPipelineCreateInfo-
  // Vertex-07722). The built-in lit.vert does; this runtime-compiled copy (one more write) also exercises
  // the runtime compiler on the real source.
  static void compileLitVertWithPointSize() {
    const auto dir = test::sourceDir() / "shaders";
    std::ifstream in(dir / "lit.vert.glsl");
    std::stringstream text;
    text << in.rdbuf();
    std::string src = text.str();
    const std::string anchor = "void main() {";
    const size_t at = src.find(anchor);
    if (at == std::string::npos) {
      pointsVertError_ = "'" + anchor + "' not found in " + (dir / "lit.vert.glsl").string();
      return;
    }
    src.insert(at + anchor.size(), "\n  gl_PointSize = 1.0;");
    shader::CompileOptions o;
    o.stage = shader::Stage::Vertex;
    o.fileName = "lit.vert.glsl (+ gl_PointSize)";
    o.sourceDir = dir;
    auto spv = shader::compileGlsl(src, o);
    if (spv)
      pointsVert_ = spv->words;
    else
      pointsVertError_ = spv.error().message;
  }
  static void TearDownTestSuite() {
    layout_ = {};
    VkTest::TearDownTestSuite();
  }

  static GraphicsPipelineInfo info(const PipelineDesc& d, Shaders s, const std::string& label) {
    GraphicsPipelineInfo i;
    const std::span<const uint32_t> vert = s == Shaders::LitPoints ? std::span<const uint32_t>(pointsVert_)
                                                                   : shaders::builtinSpirv("lit.vert.glsl");
    i.stages.push_back({VK_SHADER_STAGE_VERTEX_BIT, vert, "lit.vert.glsl"});
    if (s != Shaders::Lit && s != Shaders::LitPoints)
      i.stages.push_back(
          {VK_SHADER_STAGE_GEOMETRY_BIT, shaders::builtinSpirv("lit_flat.geom.glsl"), "lit_flat.geom.glsl"});
    if (s == Shaders::DualSource)
      i.stages.push_back({VK_SHADER_STAGE_FRAGMENT_BIT, dualSourceFrag_, "dual_source.frag"});
    else
      i.stages.push_back(
          {VK_SHADER_STAGE_FRAGMENT_BIT, shaders::builtinSpirv("lit.frag.glsl"), "lit.frag.glsl"});
    i.vertexInput = meshVertexInput(vert);
    i.desc = d;
    i.layout = layout_.pipeline.get();
    i.name = label;
    return i;
  }

  // Creates the pipeline; expects the device to accept the state, the creation to succeed and no new
  // validation message. Counts successes so each test can check it really made every pipeline.
  void expectCreates(const PipelineDesc& d, const std::string& label, Shaders s = Shaders::LitFlat) {
    SCOPED_TRACE(label);
    const std::string why = unsupportedState(ctx(), d);
    EXPECT_EQ(why, "") << "state refused by unsupportedState";
    const size_t before = ctx().messages().size();
    auto p = createGraphicsPipeline(ctx(), info(d, s, label));
    EXPECT_TRUE(p.ok()) << (p.ok() ? "" : p.error().message);
    if (p.ok()) {
      EXPECT_NE(p->get(), VkPipeline(VK_NULL_HANDLE));
    }
    auto all = ctx().messages();
    std::vector<std::string> fresh(all.begin() + std::ptrdiff_t(std::min(before, all.size())), all.end());
    EXPECT_TRUE(fresh.empty()) << describe(fresh);
    if (p.ok() && fresh.empty()) ++created_;
  }

  template <class E, class F>
  void forEach(const char* what, F&& f) {
    for (size_t i = 0; i < size_t(E::Count); ++i) f(E(i), std::string(what) + " '" + gfx::name(E(i)) + "'");
  }

  static PipelineDesc withDepth(gfx::DepthFormat f = gfx::DepthFormat::D32_SFLOAT) {
    PipelineDesc d;
    d.targets.depth = f;
    d.depthStencil.depthTest = true;
    d.depthStencil.depthWrite = true;
    return d;
  }
  static PipelineDesc withStencil() {
    PipelineDesc d = withDepth(gfx::DepthFormat::D32_SFLOAT_S8_UINT);
    d.depthStencil.stencilTest = true;
    return d;
  }
  static PipelineDesc withBlend(const gfx::BlendTargetState& b) {
    PipelineDesc d;
    d.blend.targets[0] = b;
    return d;
  }

  int created_ = 0;
  static inline EngineLayout layout_;
  static inline std::vector<uint32_t> dualSourceFrag_;
  static inline std::string dualSourceError_;
  static inline std::vector<uint32_t> pointsVert_;
  static inline std::string pointsVertError_;
};

bool isTriangleTopology(gfx::PrimitiveTopology t) {
  using T = gfx::PrimitiveTopology;
  return t == T::TriangleList || t == T::TriangleStrip || t == T::TriangleFan;
}

TEST_F(PipelineCreation, DefaultDescWithAndWithoutGeometryShader) {
  expectCreates(PipelineDesc{}, "default, lit", Shaders::Lit);
  expectCreates(PipelineDesc{}, "default, lit flat", Shaders::LitFlat);
  EXPECT_EQ(created_, 2);
}

TEST_F(PipelineCreation, EveryTopology) {
  ASSERT_FALSE(pointsVert_.empty()) << pointsVertError_;
  forEach<gfx::PrimitiveTopology>("topology", [&](gfx::PrimitiveTopology t, const std::string& label) {
    PipelineDesc d;
    d.inputAssembly.topology = t;
    const bool points = t == gfx::PrimitiveTopology::PointList;
    expectCreates(d, label + " without geometry shader", points ? Shaders::LitPoints : Shaders::Lit);
    if (isTriangleTopology(t)) expectCreates(d, label + " with geometry shader", Shaders::LitFlat);
  });
  EXPECT_EQ(created_, 6 + 3);
}

TEST_F(PipelineCreation, BuiltinLitShadersWithPointListGiveAnErrorOrAValidPipeline) {
  // vk/pipeline.h promises an Error instead of a validation message for state the device (or the shaders)
  // cannot run. A point-list pipeline without a geometry shader needs gl_PointSize written
  // (VUID-VkGraphicsPipelineCreateInfo-Vertex-07722), which the built-in lit.vert does.
  PipelineDesc d;
  d.inputAssembly.topology = gfx::PrimitiveTopology::PointList;
  const size_t before = ctx().messages().size();
  auto p = createGraphicsPipeline(ctx(), info(d, Shaders::Lit, "lit points"));
  auto all = ctx().messages();
  std::vector<std::string> fresh(all.begin() + std::ptrdiff_t(std::min(before, all.size())), all.end());
  EXPECT_TRUE(fresh.empty()) << (p.ok() ? "created, with " : "refused, with ") << describe(fresh);
}

TEST_F(PipelineCreation, PrimitiveRestartOnStrips) {
  // Restart on strips and fans is core; on lists it needs primitiveTopologyListRestart, which rtr does not
  // enable, so only these are valid.
  for (auto t : {gfx::PrimitiveTopology::LineStrip, gfx::PrimitiveTopology::TriangleStrip,
                 gfx::PrimitiveTopology::TriangleFan}) {
    PipelineDesc d;
    d.inputAssembly.topology = t;
    d.inputAssembly.primitiveRestart = true;
    expectCreates(d, std::string("restart on ") + gfx::name(t), Shaders::Lit);
  }
  EXPECT_EQ(created_, 3);
}

TEST_F(PipelineCreation, EveryPolygonModeCullModeAndFrontFace) {
  forEach<gfx::PolygonMode>("polygon mode", [&](gfx::PolygonMode m, const std::string& label) {
    PipelineDesc d;
    d.raster.polygon = m;
    expectCreates(d, label);
  });
  forEach<gfx::CullMode>("cull mode", [&](gfx::CullMode c, const std::string& label) {
    PipelineDesc d;
    d.raster.cull = c;
    expectCreates(d, label);
  });
  forEach<gfx::FrontFace>("front face", [&](gfx::FrontFace f, const std::string& label) {
    PipelineDesc d;
    d.raster.cull = gfx::CullMode::Back;
    d.raster.front = f;
    expectCreates(d, label);
  });
  EXPECT_EQ(created_, 3 + 4 + 2);
}

TEST_F(PipelineCreation, RasterOptions) {
  PipelineDesc bias;
  bias.raster.depthBias = true;
  bias.raster.depthBiasConstant = 2.0f;
  bias.raster.depthBiasSlope = 1.5f;
  bias.targets.depth = gfx::DepthFormat::D32_SFLOAT;
  bias.depthStencil.depthTest = true;
  expectCreates(bias, "depth bias");
  int expected = 1;
  if (ctx().features().depthBiasClamp) {
    bias.raster.depthBiasClamp = 0.01f;
    expectCreates(bias, "depth bias with clamp");
    ++expected;
  }
  if (ctx().features().depthClamp) {
    PipelineDesc clamp = withDepth();
    clamp.raster.depthClamp = true;
    expectCreates(clamp, "depth clamp");
    ++expected;
  }
  PipelineDesc discard;
  discard.raster.rasterizerDiscard = true;
  expectCreates(discard, "rasterizer discard");
  ++expected;
  if (ctx().features().wideLines) {
    PipelineDesc wide;
    wide.inputAssembly.topology = gfx::PrimitiveTopology::LineList;
    wide.raster.lineWidth = 2.5f;
    expectCreates(wide, "line width 2.5", Shaders::Lit);
    PipelineDesc wideTriangles;
    wideTriangles.raster.polygon = gfx::PolygonMode::Line;
    wideTriangles.raster.lineWidth = ctx().properties().limits.lineWidthRange[1];
    expectCreates(wideTriangles, "wireframe at the widest line width");
    expected += 2;
  }
  EXPECT_EQ(created_, expected);
}

TEST_F(PipelineCreation, EveryDepthCompareOp) {
  forEach<gfx::CompareOp>("depth compare", [&](gfx::CompareOp c, const std::string& label) {
    PipelineDesc d = withDepth();
    d.depthStencil.depthCompare = c;
    expectCreates(d, label);
  });
  EXPECT_EQ(created_, 8);
}

TEST_F(PipelineCreation, BothDepthFormatsAndDepthTestWithoutWrite) {
  forEach<gfx::DepthFormat>("depth format", [&](gfx::DepthFormat f, const std::string& label) {
    if (f == gfx::DepthFormat::None) return;
    expectCreates(withDepth(f), label);
    PipelineDesc readOnly = withDepth(f);
    readOnly.depthStencil.depthWrite = false;
    expectCreates(readOnly, label + ", no depth write");
  });
  EXPECT_EQ(created_, 4);
}

TEST_F(PipelineCreation, EveryStencilOpInEverySlotOfBothFaces) {
  forEach<gfx::StencilOp>("stencil op", [&](gfx::StencilOp op, const std::string& label) {
    for (bool back : {false, true}) {
      for (int slot = 0; slot < 3; ++slot) {
        PipelineDesc d = withStencil();
        gfx::StencilFaceState& face = back ? d.depthStencil.back : d.depthStencil.front;
        (slot == 0 ? face.fail : slot == 1 ? face.pass : face.depthFail) = op;
        face.reference = 3;
        face.compare = gfx::CompareOp::Equal;
        static const char* kSlots[] = {"fail", "pass", "depthFail"};
        expectCreates(d, label + (back ? " back." : " front.") + kSlots[slot]);
      }
    }
  });
  EXPECT_EQ(created_, 8 * 2 * 3);
}

TEST_F(PipelineCreation, EveryStencilCompareOp) {
  forEach<gfx::CompareOp>("stencil compare", [&](gfx::CompareOp c, const std::string& label) {
    PipelineDesc d = withStencil();
    d.depthStencil.front.compare = c;
    d.depthStencil.back.compare = c;
    d.depthStencil.front.compareMask = 0x0f;
    d.depthStencil.back.writeMask = 0xf0;
    expectCreates(d, label);
  });
  EXPECT_EQ(created_, 8);
}

bool isDualSource(gfx::BlendFactor f) {
  using B = gfx::BlendFactor;
  return f == B::Src1Color || f == B::OneMinusSrc1Color || f == B::Src1Alpha || f == B::OneMinusSrc1Alpha;
}

// Each factor once in each of the four factor slots.
void forEachFactorSlot(gfx::BlendFactor f,
                       const std::function<void(const gfx::BlendTargetState&, const std::string&)>& fn) {
  static const char* kSlots[] = {"srcColor", "dstColor", "srcAlpha", "dstAlpha"};
  for (int slot = 0; slot < 4; ++slot) {
    gfx::BlendTargetState b;
    b.enable = true;
    (slot == 0 ? b.srcColor : slot == 1 ? b.dstColor : slot == 2 ? b.srcAlpha : b.dstAlpha) = f;
    fn(b, std::string("blend factor '") + gfx::name(f) + "' as " + kSlots[slot]);
  }
}

TEST_F(PipelineCreation, EverySingleSourceBlendFactorInEverySlot) {
  int expected = 0;
  for (size_t i = 0; i < size_t(gfx::BlendFactor::Count); ++i) {
    const auto f = gfx::BlendFactor(i);
    if (isDualSource(f)) continue;
    forEachFactorSlot(f, [&](const gfx::BlendTargetState& b, const std::string& label) {
      PipelineDesc d = withBlend(b);
      d.blend.constants[0] = 0.25f; // read by the constant factors
      d.blend.constants[3] = 0.5f;
      expectCreates(d, label);
      ++expected;
    });
  }
  EXPECT_EQ(expected, 15 * 4);
  EXPECT_EQ(created_, expected);
}

TEST_F(PipelineCreation, EveryDualSourceBlendFactorInEverySlot) {
  if (!ctx().features().dualSrcBlend) GTEST_SKIP() << "the device does not offer dualSrcBlend";
  ASSERT_FALSE(dualSourceFrag_.empty()) << "dual-source pixel shader failed to compile: " << dualSourceError_;
  int expected = 0;
  for (size_t i = 0; i < size_t(gfx::BlendFactor::Count); ++i) {
    const auto f = gfx::BlendFactor(i);
    if (!isDualSource(f)) continue;
    forEachFactorSlot(f, [&](const gfx::BlendTargetState& b, const std::string& label) {
      expectCreates(withBlend(b), label, Shaders::DualSource);
      ++expected;
    });
  }
  EXPECT_EQ(expected, 4 * 4);
  EXPECT_EQ(created_, expected);
}

TEST_F(PipelineCreation, EveryBlendOpForColourAndAlpha) {
  forEach<gfx::BlendOp>("blend op", [&](gfx::BlendOp op, const std::string& label) {
    gfx::BlendTargetState b = gfx::blendOver();
    b.colorOp = op;
    expectCreates(withBlend(b), label + " (colour)");
    b = gfx::blendOver();
    b.alphaOp = op;
    expectCreates(withBlend(b), label + " (alpha)");
  });
  EXPECT_EQ(created_, 5 * 2);
}

TEST_F(PipelineCreation, PresetsAndWriteMasks) {
  expectCreates(withBlend(gfx::blendOver()), "over");
  expectCreates(withBlend(gfx::blendPremultipliedOver()), "premultiplied over");
  expectCreates(withBlend(gfx::blendAdditive()), "additive");
  for (uint8_t mask :
       {uint8_t(0), uint8_t(gfx::ColorWrite::R | gfx::ColorWrite::A), uint8_t(gfx::ColorWrite::B)}) {
    PipelineDesc d;
    d.blend.targets[0].writeMask = mask;
    expectCreates(d, "write mask " + std::to_string(mask));
  }
  EXPECT_EQ(created_, 6);
}

TEST_F(PipelineCreation, EveryColourFormatBlendedAndNot) {
  forEach<gfx::ColorFormat>("colour format", [&](gfx::ColorFormat f, const std::string& label) {
    PipelineDesc d;
    d.targets.color[0] = f;
    expectCreates(d, label);
    d.blend.targets[0] = gfx::blendOver();
    expectCreates(d, label + " blended");
  });
  EXPECT_EQ(created_, 3 * 2);
}

TEST_F(PipelineCreation, SampleCountsAndMultisampleOptions) {
  for (uint8_t samples : {uint8_t(1), uint8_t(4)}) {
    PipelineDesc d = withDepth();
    d.multisample.samples = samples;
    expectCreates(d, std::to_string(samples) + " sample(s)");
  }
  int expected = 2;
  PipelineDesc ms = withDepth();
  ms.multisample.samples = 4;
  ms.multisample.alphaToCoverage = true;
  expectCreates(ms, "alpha to coverage, 4 samples");
  ms.multisample.alphaToCoverage = false;
  ms.multisample.sampleMask = 0x5; // samples 0 and 2
  expectCreates(ms, "sample mask 0b0101");
  expected += 2;
  if (ctx().features().sampleRateShading) {
    for (float minShading : {1.0f, 0.5f}) {
      PipelineDesc s = ms;
      s.multisample.sampleShading = true;
      s.multisample.minSampleShading = minShading;
      expectCreates(s, "sample shading, min " + std::to_string(minShading));
      ++expected;
    }
  }
  if (ctx().features().alphaToOne) {
    PipelineDesc a = ms;
    a.multisample.alphaToOne = true;
    expectCreates(a, "alpha to one");
    ++expected;
  }
  EXPECT_EQ(created_, expected);
}

TEST_F(PipelineCreation, DepthBoundsWhenOffered) {
  if (!ctx().features().depthBounds) GTEST_SKIP() << "the device does not offer depthBounds";
  PipelineDesc d = withDepth();
  d.depthStencil.depthBoundsTest = true;
  d.depthStencil.minDepthBounds = 0.1f;
  d.depthStencil.maxDepthBounds = 0.9f;
  expectCreates(d, "depth bounds");
  EXPECT_EQ(created_, 1);
}

// --- refusals: unsupportedState names the reason, and createGraphicsPipeline turns it into an Error
// without touching Vulkan (so no validation message either).

void expectRefused(const Context& ctx, const PipelineDesc& d, const std::string& mustMention) {
  SCOPED_TRACE(mustMention);
  const std::string why = unsupportedState(ctx, d);
  EXPECT_NE(why.find(mustMention), std::string::npos) << "reason was '" << why << "'";
}

TEST_F(PipelineCreation, UnsupportedSampleCountIsRefused) {
  for (int s : ctx().framebufferSampleCounts())
    ASSERT_NE(s, 8) << "this device offers 8 samples; pick another";
  PipelineDesc d;
  d.multisample.samples = 8;
  expectRefused(ctx(), d, "8 samples");
  d.multisample.samples = 3; // not a sample count at all
  expectRefused(ctx(), d, "3 samples");
  d.multisample.samples = 8;
  auto p = createGraphicsPipeline(ctx(), info(d, Shaders::LitFlat, "eight samples"));
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().message.rfind("eight samples: ", 0), 0u)
      << p.error().message; // named after the pipeline
  EXPECT_NE(p.error().message.find("8 samples"), std::string::npos) << p.error().message;
}

TEST_F(PipelineCreation, LineWidthOutsideTheDeviceRangeIsRefused) {
  const float* range = ctx().properties().limits.lineWidthRange;
  PipelineDesc d;
  d.inputAssembly.topology = gfx::PrimitiveTopology::LineList;
  d.raster.lineWidth = range[1] * 2.0f + 1.0f;
  // Without wideLines any width but 1 is refused for that reason; with it, for the range.
  expectRefused(ctx(), d, ctx().features().wideLines ? "outside the device's range" : "wideLines");
  if (range[0] > 0.0f) {
    d.raster.lineWidth = range[0] * 0.5f;
    expectRefused(ctx(), d, ctx().features().wideLines ? "outside the device's range" : "wideLines");
  }
  d.raster.lineWidth = range[1];
  if (ctx().features().wideLines) {
    EXPECT_EQ(unsupportedState(ctx(), d), "");
  }
}

TEST_F(PipelineCreation, MissingFeaturesAreRefused) {
  int checked = 0;
  if (!ctx().features().depthBounds) {
    PipelineDesc d;
    d.depthStencil.depthBoundsTest = true;
    expectRefused(ctx(), d, "depthBounds");
    ++checked;
  }
  if (ctx().features().dualSrcBlend) {
    // Dual-source blending is limited to one colour target.
    PipelineDesc d;
    d.targets.colorCount = 2;
    d.blend.targets[0] = gfx::blendOver();
    d.blend.targets[0].dstColor = gfx::BlendFactor::OneMinusSrc1Color;
    d.blend.targets[1] = d.blend.targets[0];
    expectRefused(ctx(), d, "one colour target");
    ++checked;
  }
  EXPECT_GE(checked, 1) << "lavapipe lacks depthBounds and offers dualSrcBlend; at least one must apply";
}

} // namespace
} // namespace rtr::vk
