// gfx::PipelineDesc as a value: neutral defaults, the name vocabulary, the bytewise hash (the pipeline-cache
// key) and the blend presets of note §5.7. Expectations are written out here, never derived from the code
// under test.
#include "gfx/pipeline_desc.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <gtest/gtest.h>
#include <new>
#include <set>
#include <string>
#include <vector>

namespace rtr::gfx {
namespace {

// ---------------------------------------------------------------------------------------------------
// Defaults: the neutral "off" state, field by field.

TEST(PipelineDescDefaults, InputAssemblyIsTriangleListWithoutRestart) {
  const PipelineDesc d;
  EXPECT_EQ(d.inputAssembly.topology, PrimitiveTopology::TriangleList);
  EXPECT_FALSE(d.inputAssembly.primitiveRestart);
}

TEST(PipelineDescDefaults, RasterIsFilledUnculledCcwWithoutBias) {
  const RasterState r = PipelineDesc{}.raster;
  EXPECT_EQ(r.polygon, PolygonMode::Fill);
  EXPECT_EQ(r.cull, CullMode::None);
  EXPECT_EQ(r.front, FrontFace::CounterClockwise);
  EXPECT_FALSE(r.depthClamp);
  EXPECT_FALSE(r.rasterizerDiscard);
  EXPECT_FALSE(r.depthBias);
  EXPECT_EQ(r.depthBiasConstant, 0.0f);
  EXPECT_EQ(r.depthBiasClamp, 0.0f);
  EXPECT_EQ(r.depthBiasSlope, 0.0f);
  EXPECT_EQ(r.lineWidth, 1.0f); // a zeroed Vk struct would say 0, which is invalid
}

TEST(PipelineDescDefaults, MultisampleIsOneSampleAllMaskBitsNoCoverageTricks) {
  const MultisampleState m = PipelineDesc{}.multisample;
  EXPECT_EQ(m.samples, 1); // a zeroed Vk struct would say 0, which is invalid
  EXPECT_FALSE(m.sampleShading);
  EXPECT_FALSE(m.alphaToCoverage);
  EXPECT_FALSE(m.alphaToOne);
  EXPECT_EQ(m.minSampleShading, 1.0f);
  EXPECT_EQ(m.sampleMask, 0xffffffffu);
}

void expectNeutralStencilFace(const StencilFaceState& s, const char* face) {
  SCOPED_TRACE(face);
  EXPECT_EQ(s.fail, StencilOp::Keep);
  EXPECT_EQ(s.pass, StencilOp::Keep);
  EXPECT_EQ(s.depthFail, StencilOp::Keep);
  EXPECT_EQ(s.compare, CompareOp::Always);
  EXPECT_EQ(s.compareMask, 0xff);
  EXPECT_EQ(s.writeMask, 0xff);
  EXPECT_EQ(s.reference, 0);
}

TEST(PipelineDescDefaults, DepthStencilIsOffWithLessCompare) {
  const DepthStencilState ds = PipelineDesc{}.depthStencil;
  EXPECT_FALSE(ds.depthTest);
  EXPECT_FALSE(ds.depthWrite);
  EXPECT_EQ(ds.depthCompare, CompareOp::Less); // used once depthTest is switched on: keep the smaller z
  EXPECT_FALSE(ds.stencilTest);
  EXPECT_FALSE(ds.depthBoundsTest);
  EXPECT_EQ(ds.minDepthBounds, 0.0f);
  EXPECT_EQ(ds.maxDepthBounds, 1.0f);
  expectNeutralStencilFace(ds.front, "front");
  expectNeutralStencilFace(ds.back, "back");
}

TEST(PipelineDescDefaults, BlendIsOffAndWritesRgbaOnEveryTarget) {
  const BlendState b = PipelineDesc{}.blend;
  for (float c : b.constants) EXPECT_EQ(c, 0.0f);
  for (int i = 0; i < kMaxColorTargets; ++i) {
    SCOPED_TRACE("target " + std::to_string(i));
    const BlendTargetState& t = b.targets[i];
    EXPECT_FALSE(t.enable);
    // With blending off these do not matter, but they are the "replace" equation src*1 + dst*0.
    EXPECT_EQ(t.srcColor, BlendFactor::One);
    EXPECT_EQ(t.dstColor, BlendFactor::Zero);
    EXPECT_EQ(t.colorOp, BlendOp::Add);
    EXPECT_EQ(t.srcAlpha, BlendFactor::One);
    EXPECT_EQ(t.dstAlpha, BlendFactor::Zero);
    EXPECT_EQ(t.alphaOp, BlendOp::Add);
    EXPECT_EQ(t.writeMask, 0x0f); // R|G|B|A = 1|2|4|8
  }
  EXPECT_EQ(ColorWrite::All, ColorWrite::R | ColorWrite::G | ColorWrite::B | ColorWrite::A);
}

TEST(PipelineDescDefaults, TargetsAreOneSrgbColourAndNoDepth) {
  const TargetFormats t = PipelineDesc{}.targets;
  EXPECT_EQ(t.colorCount, 1);
  for (ColorFormat c : t.color) EXPECT_EQ(c, ColorFormat::RGBA8_SRGB);
  EXPECT_EQ(t.depth, DepthFormat::None);
}

// ---------------------------------------------------------------------------------------------------
// Name tables.

template <class E>
void expectNamesRoundTrip(const char* enumName) {
  SCOPED_TRACE(enumName);
  std::set<std::string> seen;
  for (size_t i = 0; i < size_t(E::Count); ++i) {
    const E v = E(i);
    const char* n = name(v);
    ASSERT_NE(n, nullptr);
    const std::string s = n;
    EXPECT_FALSE(s.empty()) << "value " << i;
    // Effect files spell names in lower-case kebab style.
    EXPECT_TRUE(std::all_of(s.begin(), s.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
    })) << s;
    EXPECT_TRUE(seen.insert(s).second) << "duplicate name '" << s << "'";
    static_assert(size_t(E::Count) >= 2);
    E parsed = E((i + 1) % size_t(E::Count)); // another value, so a parse that does nothing is caught
    EXPECT_TRUE(parse(s, parsed)) << s;
    EXPECT_EQ(size_t(parsed), i) << s;
  }
  EXPECT_EQ(seen.size(), size_t(E::Count));
}

TEST(PipelineDescNames, EveryEnumRoundTripsAndNamesAreUnique) {
  expectNamesRoundTrip<PrimitiveTopology>("PrimitiveTopology");
  expectNamesRoundTrip<PolygonMode>("PolygonMode");
  expectNamesRoundTrip<CullMode>("CullMode");
  expectNamesRoundTrip<FrontFace>("FrontFace");
  expectNamesRoundTrip<CompareOp>("CompareOp");
  expectNamesRoundTrip<StencilOp>("StencilOp");
  expectNamesRoundTrip<BlendFactor>("BlendFactor");
  expectNamesRoundTrip<BlendOp>("BlendOp");
  expectNamesRoundTrip<ColorFormat>("ColorFormat");
  expectNamesRoundTrip<DepthFormat>("DepthFormat");
}

TEST(PipelineDescNames, SpotChecksOfTheVocabulary) {
  // A few names as effect files write them, so a table shifted by one entry fails here.
  EXPECT_STREQ(name(CompareOp::GreaterOrEqual), "greater-or-equal");
  EXPECT_STREQ(name(CompareOp::Never), "never");
  EXPECT_STREQ(name(BlendFactor::OneMinusSrcAlpha), "one-minus-src-alpha");
  EXPECT_STREQ(name(BlendFactor::OneMinusSrc1Alpha), "one-minus-src1-alpha");
  EXPECT_STREQ(name(StencilOp::DecrementAndWrap), "decrement-and-wrap");
  EXPECT_STREQ(name(PrimitiveTopology::TriangleFan), "triangle-fan");
  EXPECT_STREQ(name(CullMode::FrontAndBack), "front-and-back");
  EXPECT_STREQ(name(FrontFace::Clockwise), "cw");
  EXPECT_STREQ(name(BlendOp::ReverseSubtract), "reverse-subtract");
  EXPECT_STREQ(name(ColorFormat::RGBA16_SFLOAT), "float");
  EXPECT_STREQ(name(DepthFormat::D32_SFLOAT_S8_UINT), "d32s8");
}

template <class E>
void expectRejected(std::string_view s, E sentinel) {
  E out = sentinel;
  EXPECT_FALSE(parse(s, out)) << "'" << std::string(s) << "' was accepted";
  EXPECT_EQ(out, sentinel) << "'" << std::string(s) << "' changed the output";
}

TEST(PipelineDescNames, ParseRejectsUnknownNamesAndLeavesTheOutputAlone) {
  for (std::string_view bad : {"", "bogus", "Less", "LESS", "less ", " less", "less-", "lessequal", "lesss",
                               "greater-or-equal\n", "VK_COMPARE_OP_LESS"})
    expectRejected(bad, CompareOp::Always);
  expectRejected(std::string_view("less\0", 5), CompareOp::Always); // embedded NUL: not a prefix match
  expectRejected("src-alpha-", BlendFactor::Zero);
  expectRejected("src1", BlendFactor::Zero);
  expectRejected("triangle", PrimitiveTopology::PointList);
  expectRejected("count", CullMode::None);
  expectRejected("srgb8", ColorFormat::RGBA16_SFLOAT);
  expectRejected("d24s8", DepthFormat::None);
  expectRejected("keep-all", StencilOp::Zero);
  expectRejected("ccw ", FrontFace::Clockwise);
  expectRejected("subtract-reverse", BlendOp::Max);
  expectRejected("lines", PolygonMode::Fill);
}

// ---------------------------------------------------------------------------------------------------
// The hash: every single-field change changes it. Each mutation names the field it changes, with that
// field's byte range; a separate test proves the listed fields and pad members tile the whole struct, so a
// field added later without a mutation here fails.

struct FieldCase {
  std::string name;
  size_t offset = 0, size = 0;
  std::function<void(PipelineDesc&)> mutate; // empty for pad members
};

template <class Get, class V>
FieldCase field(std::string name, Get get, V value) {
  PipelineDesc probe;
  auto& member = get(probe);
  FieldCase c;
  c.name = std::move(name);
  c.offset = size_t(reinterpret_cast<const char*>(&member) - reinterpret_cast<const char*>(&probe));
  c.size = sizeof(member);
  c.mutate = [get, value](PipelineDesc& d) { get(d) = value; };
  return c;
}

template <class Get>
FieldCase pad(std::string name, Get get) {
  PipelineDesc probe;
  auto& member = get(probe);
  return {std::move(name),
          size_t(reinterpret_cast<const char*>(&member) - reinterpret_cast<const char*>(&probe)),
          sizeof(member),
          {}};
}

#define RTR_FIELD(path, value)                                                                               \
  field(                                                                                                     \
      #path, [](PipelineDesc & d) -> auto& { return d.path; }, value)
#define RTR_PAD(path)                                                                                        \
  pad(                                                                                                       \
      #path, [](PipelineDesc & d) -> auto& { return d.path; })

std::vector<FieldCase> stencilFaceCases(bool back) {
  std::vector<FieldCase> out;
  auto f = [back](PipelineDesc& d) -> StencilFaceState& {
    return back ? d.depthStencil.back : d.depthStencil.front;
  };
  const std::string p = back ? "depthStencil.back." : "depthStencil.front.";
  out.push_back(field(
      p + "fail", [f](PipelineDesc & d) -> auto& { return f(d).fail; }, StencilOp::Replace));
  out.push_back(field(
      p + "pass", [f](PipelineDesc & d) -> auto& { return f(d).pass; }, StencilOp::IncrementAndWrap));
  out.push_back(field(
      p + "depthFail", [f](PipelineDesc & d) -> auto& { return f(d).depthFail; }, StencilOp::Invert));
  out.push_back(field(
      p + "compare", [f](PipelineDesc & d) -> auto& { return f(d).compare; }, CompareOp::Equal));
  out.push_back(field(
      p + "compareMask", [f](PipelineDesc & d) -> auto& { return f(d).compareMask; }, uint8_t(0x0f)));
  out.push_back(field(
      p + "writeMask", [f](PipelineDesc & d) -> auto& { return f(d).writeMask; }, uint8_t(0xf0)));
  out.push_back(field(
      p + "reference", [f](PipelineDesc & d) -> auto& { return f(d).reference; }, uint8_t(1)));
  out.push_back(pad(
      p + "pad", [f](PipelineDesc & d) -> auto& { return f(d).pad; }));
  return out;
}

std::vector<FieldCase> blendTargetCases(int i) {
  std::vector<FieldCase> out;
  auto t = [i](PipelineDesc& d) -> BlendTargetState& { return d.blend.targets[i]; };
  const std::string p = "blend.targets[" + std::to_string(i) + "].";
  out.push_back(field(
      p + "enable", [t](PipelineDesc & d) -> auto& { return t(d).enable; }, true));
  out.push_back(field(
      p + "srcColor", [t](PipelineDesc & d) -> auto& { return t(d).srcColor; }, BlendFactor::SrcAlpha));
  out.push_back(field(
      p + "dstColor", [t](PipelineDesc & d) -> auto& { return t(d).dstColor; }, BlendFactor::One));
  out.push_back(field(
      p + "colorOp", [t](PipelineDesc & d) -> auto& { return t(d).colorOp; }, BlendOp::Max));
  out.push_back(field(
      p + "srcAlpha", [t](PipelineDesc & d) -> auto& { return t(d).srcAlpha; }, BlendFactor::Zero));
  out.push_back(field(
      p + "dstAlpha", [t](PipelineDesc & d) -> auto& { return t(d).dstAlpha; }, BlendFactor::DstAlpha));
  out.push_back(field(
      p + "alphaOp", [t](PipelineDesc & d) -> auto& { return t(d).alphaOp; }, BlendOp::Subtract));
  out.push_back(field(
      p + "writeMask", [t](PipelineDesc & d) -> auto& { return t(d).writeMask; }, uint8_t(ColorWrite::R)));
  return out;
}

std::vector<FieldCase> allFieldCases() {
  std::vector<FieldCase> c = {
      RTR_FIELD(inputAssembly.topology, PrimitiveTopology::LineStrip),
      RTR_FIELD(inputAssembly.primitiveRestart, true),
      RTR_PAD(inputAssembly.pad),
      RTR_FIELD(raster.polygon, PolygonMode::Line),
      RTR_FIELD(raster.cull, CullMode::Back),
      RTR_FIELD(raster.front, FrontFace::Clockwise),
      RTR_FIELD(raster.depthClamp, true),
      RTR_FIELD(raster.rasterizerDiscard, true),
      RTR_FIELD(raster.depthBias, true),
      RTR_PAD(raster.pad),
      RTR_FIELD(raster.depthBiasConstant, 1.0f),
      RTR_FIELD(raster.depthBiasClamp, 0.5f),
      RTR_FIELD(raster.depthBiasSlope, -2.0f),
      RTR_FIELD(raster.lineWidth, 2.0f),
      RTR_FIELD(multisample.samples, uint8_t(4)),
      RTR_FIELD(multisample.sampleShading, true),
      RTR_FIELD(multisample.alphaToCoverage, true),
      RTR_FIELD(multisample.alphaToOne, true),
      RTR_FIELD(multisample.minSampleShading, 0.25f),
      RTR_FIELD(multisample.sampleMask, 0x7fffffffu), // the top bit only: a change in the last byte
      RTR_FIELD(depthStencil.depthTest, true),
      RTR_FIELD(depthStencil.depthWrite, true),
      RTR_FIELD(depthStencil.depthCompare, CompareOp::GreaterOrEqual),
      RTR_FIELD(depthStencil.stencilTest, true),
      RTR_FIELD(depthStencil.depthBoundsTest, true),
      RTR_PAD(depthStencil.pad),
      RTR_FIELD(depthStencil.minDepthBounds, 0.25f),
      RTR_FIELD(depthStencil.maxDepthBounds, 0.75f),
      RTR_FIELD(blend.constants[0], 0.5f),
      RTR_FIELD(blend.constants[1], 0.5f),
      RTR_FIELD(blend.constants[2], 0.5f),
      RTR_FIELD(blend.constants[3], 0.5f),
      RTR_FIELD(targets.color[0], ColorFormat::RGBA8_UNORM),
      RTR_FIELD(targets.color[1], ColorFormat::RGBA16_SFLOAT),
      RTR_FIELD(targets.color[2], ColorFormat::RGBA8_UNORM),
      RTR_FIELD(targets.color[3], ColorFormat::RGBA16_SFLOAT),
      RTR_FIELD(targets.colorCount, uint8_t(2)),
      RTR_FIELD(targets.depth, DepthFormat::D32_SFLOAT_S8_UINT),
      RTR_PAD(targets.pad),
  };
  for (bool back : {false, true})
    for (auto& f : stencilFaceCases(back)) c.push_back(std::move(f));
  for (int i = 0; i < kMaxColorTargets; ++i)
    for (auto& f : blendTargetCases(i)) c.push_back(std::move(f));
  return c;
}

#undef RTR_FIELD
#undef RTR_PAD

TEST(PipelineDescHash, FieldListTilesTheWholeStruct) {
  // Every byte of PipelineDesc belongs to exactly one listed field or pad member. If a field is added to
  // the struct (the size asserts in the header then change too), this fails until it gets a mutation.
  std::vector<int> owner(sizeof(PipelineDesc), -1);
  const auto cases = allFieldCases();
  for (size_t k = 0; k < cases.size(); ++k) {
    ASSERT_LE(cases[k].offset + cases[k].size, sizeof(PipelineDesc)) << cases[k].name;
    for (size_t b = cases[k].offset; b < cases[k].offset + cases[k].size; ++b) {
      EXPECT_EQ(owner[b], -1) << cases[k].name << " overlaps " << (owner[b] >= 0 ? cases[owner[b]].name : "");
      owner[b] = int(k);
    }
  }
  for (size_t b = 0; b < owner.size(); ++b)
    EXPECT_NE(owner[b], -1) << "byte " << b << " belongs to no listed field";
}

TEST(PipelineDescHash, EverySingleFieldChangeChangesTheHash) {
  const PipelineDesc base;
  const uint64_t baseHash = hash(base);
  std::set<uint64_t> hashes = {baseHash};
  int mutated = 0;
  for (const auto& c : allFieldCases()) {
    if (!c.mutate) continue;
    SCOPED_TRACE(c.name);
    PipelineDesc d;
    c.mutate(d);
    ++mutated;
    // The mutation really changed this field and nothing else.
    bool changedInside = false;
    const auto* a = reinterpret_cast<const unsigned char*>(&base);
    const auto* b = reinterpret_cast<const unsigned char*>(&d);
    for (size_t i = 0; i < sizeof(PipelineDesc); ++i) {
      const bool inside = i >= c.offset && i < c.offset + c.size;
      if (a[i] != b[i]) {
        EXPECT_TRUE(inside) << "byte " << i << " outside the field changed";
        changedInside = true;
      }
    }
    EXPECT_TRUE(changedInside) << "mutation left the bytes unchanged";
    EXPECT_FALSE(d == base);
    EXPECT_NE(hash(d), baseHash);
    EXPECT_TRUE(hashes.insert(hash(d)).second) << "hash equals another single-field mutation's";
  }
  // Scalar fields: input assembly 2, raster 10, multisample 6, depth/stencil 7, blend constants 4, targets 6
  // (= 35); stencil faces 2 x 7; blend targets 4 x 8. Total 81.
  EXPECT_EQ(mutated, 81);
}

TEST(PipelineDescHash, EqualDescsHashEqual) {
  PipelineDesc a, b;
  EXPECT_EQ(hash(a), hash(b));
  a.blend.targets[0] = blendOver();
  a.depthStencil.depthTest = true;
  a.targets.depth = DepthFormat::D32_SFLOAT;
  b = a; // copy
  EXPECT_TRUE(a == b);
  EXPECT_EQ(hash(a), hash(b));
  PipelineDesc c; // built in a different order
  c.targets.depth = DepthFormat::D32_SFLOAT;
  c.depthStencil.depthTest = true;
  c.blend.targets[0].enable = true;
  c.blend.targets[0].dstAlpha = BlendFactor::OneMinusSrcAlpha;
  c.blend.targets[0].dstColor = BlendFactor::OneMinusSrcAlpha;
  c.blend.targets[0].srcColor = BlendFactor::SrcAlpha;
  EXPECT_TRUE(a == c);
  EXPECT_EQ(hash(a), hash(c));
}

TEST(PipelineDescHash, HashBytesIsFnv1aGivenTheOffsetBasis) {
  // Published FNV-1a 64-bit test vectors (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
  constexpr uint64_t kBasis = 0xcbf29ce484222325ull;
  EXPECT_EQ(hashBytes("", 0, kBasis), kBasis);
  EXPECT_EQ(hashBytes("a", 1, kBasis), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(hashBytes("foobar", 6, kBasis), 0x85944171f73967e8ull);
}

TEST(PipelineDescHash, DefaultSeedIsTheFnvOffsetBasis) {
  // The header says "FNV-1a over the bytes": the default seed must be the FNV-64 offset basis
  // 14695981039346656037 (= 0xcbf29ce484222325), so hash() agrees with any other FNV-1a implementation.
  EXPECT_EQ(hashBytes("", 0), 0xcbf29ce484222325ull);
  EXPECT_EQ(hashBytes("a", 1), 0xaf63dc4c8601ec8cull);
}

// ---------------------------------------------------------------------------------------------------
// No uninitialised padding: the bytes do not depend on what the storage held before construction.

template <class Construct>
void constructOver(unsigned char fill, unsigned char* storage, Construct construct) {
  std::memset(storage, fill, sizeof(PipelineDesc));
  // Keep the fill: tell the compiler the bytes are observed, so it cannot drop the memset as a dead store
  // before the constructor (GCC's lifetime-dse).
  asm volatile("" : : "r"(storage) : "memory");
  construct(storage);
  asm volatile("" : : "r"(storage) : "memory");
}

TEST(PipelineDescBytes, DefaultAndValueInitialisedAreIdenticalWhateverTheStorageHeld) {
  alignas(PipelineDesc) unsigned char a[sizeof(PipelineDesc)], b[sizeof(PipelineDesc)];
  alignas(PipelineDesc) unsigned char c[sizeof(PipelineDesc)];
  constructOver(0xAB, a, [](unsigned char* p) { new (p) PipelineDesc; });   // default-initialised
  constructOver(0x54, b, [](unsigned char* p) { new (p) PipelineDesc{}; }); // value-initialised
  constructOver(0xFF, c, [](unsigned char* p) { new (p) PipelineDesc(); });
  EXPECT_EQ(std::memcmp(a, b, sizeof a), 0);
  EXPECT_EQ(std::memcmp(a, c, sizeof a), 0);
  const PipelineDesc local;
  EXPECT_EQ(std::memcmp(a, &local, sizeof a), 0);
  EXPECT_EQ(hash(*std::launder(reinterpret_cast<PipelineDesc*>(a))), hash(PipelineDesc{}));
}

TEST(PipelineDescBytes, PadMembersAreZero) {
  const PipelineDesc d;
  const auto* bytes = reinterpret_cast<const unsigned char*>(&d);
  int padBytes = 0;
  for (const auto& c : allFieldCases()) {
    if (c.mutate) continue;
    for (size_t i = c.offset; i < c.offset + c.size; ++i, ++padBytes) EXPECT_EQ(bytes[i], 0) << c.name;
  }
  EXPECT_EQ(padBytes, 2 + 2 + 3 + 2 + 1 + 1); // the explicit pad members of the header
}

// ---------------------------------------------------------------------------------------------------
// Blend presets: the factors, and the equation they give evaluated on sample colours against the note's
// formula (§5.7). The evaluator here is the Vulkan blend equation for the factors the presets use.

struct Rgba {
  float r, g, b, a;
};

float factor(BlendFactor f, const Rgba& s, const Rgba& d, int channel) {
  const float sc = channel == 0 ? s.r : channel == 1 ? s.g : channel == 2 ? s.b : s.a;
  const float dc = channel == 0 ? d.r : channel == 1 ? d.g : channel == 2 ? d.b : d.a;
  switch (f) {
  case BlendFactor::Zero:
    return 0.0f;
  case BlendFactor::One:
    return 1.0f;
  case BlendFactor::SrcColor:
    return sc;
  case BlendFactor::OneMinusSrcColor:
    return 1.0f - sc;
  case BlendFactor::DstColor:
    return dc;
  case BlendFactor::OneMinusDstColor:
    return 1.0f - dc;
  case BlendFactor::SrcAlpha:
    return s.a;
  case BlendFactor::OneMinusSrcAlpha:
    return 1.0f - s.a;
  case BlendFactor::DstAlpha:
    return d.a;
  case BlendFactor::OneMinusDstAlpha:
    return 1.0f - d.a;
  default:
    ADD_FAILURE() << "factor " << name(f) << " not expected in a preset";
    return NAN;
  }
}

// Result = srcFactor*src + dstFactor*dst (op Add), per channel.
Rgba blend(const BlendTargetState& b, const Rgba& s, const Rgba& d) {
  EXPECT_EQ(b.colorOp, BlendOp::Add);
  EXPECT_EQ(b.alphaOp, BlendOp::Add);
  float out[4];
  const float sv[4] = {s.r, s.g, s.b, s.a}, dv[4] = {d.r, d.g, d.b, d.a};
  for (int c = 0; c < 4; ++c) {
    const BlendFactor fs = c < 3 ? b.srcColor : b.srcAlpha, fd = c < 3 ? b.dstColor : b.dstAlpha;
    out[c] = factor(fs, s, d, c) * sv[c] + factor(fd, s, d, c) * dv[c];
  }
  return {out[0], out[1], out[2], out[3]};
}

constexpr float kBlendEps = 1e-6f; // float rounding of a two-term sum of values in [0,1]

void expectRgbaNear(const Rgba& got, const Rgba& want) {
  EXPECT_NEAR(got.r, want.r, kBlendEps);
  EXPECT_NEAR(got.g, want.g, kBlendEps);
  EXPECT_NEAR(got.b, want.b, kBlendEps);
  EXPECT_NEAR(got.a, want.a, kBlendEps);
}

const Rgba kSources[] = {
    {0.9f, 0.2f, 0.4f, 0.25f}, {0.1f, 0.7f, 0.3f, 0.8f}, {1.0f, 1.0f, 1.0f, 1.0f}, {0.5f, 0.0f, 0.5f, 0.0f}};
const Rgba kDests[] = {{0.3f, 0.6f, 0.1f, 1.0f}, {0.0f, 0.5f, 1.0f, 0.5f}};

TEST(BlendPresets, OverFactorsAndFormula) {
  const BlendTargetState b = blendOver();
  EXPECT_TRUE(b.enable);
  EXPECT_EQ(b.srcColor, BlendFactor::SrcAlpha);
  EXPECT_EQ(b.dstColor, BlendFactor::OneMinusSrcAlpha);
  EXPECT_EQ(b.srcAlpha, BlendFactor::One);
  EXPECT_EQ(b.dstAlpha, BlendFactor::OneMinusSrcAlpha);
  EXPECT_EQ(b.colorOp, BlendOp::Add);
  EXPECT_EQ(b.alphaOp, BlendOp::Add);
  EXPECT_EQ(b.writeMask, ColorWrite::All);
  for (const Rgba& s : kSources)
    for (const Rgba& d : kDests) {
      // c_o = a_s c_s + (1 - a_s) c_d; alpha composites the same way: a_o = a_s + (1 - a_s) a_d.
      const float k = 1.0f - s.a;
      expectRgbaNear(blend(b, s, d),
                     {s.a * s.r + k * d.r, s.a * s.g + k * d.g, s.a * s.b + k * d.b, s.a + k * d.a});
    }
}

TEST(BlendPresets, PremultipliedOverFactorsAndFormula) {
  const BlendTargetState b = blendPremultipliedOver();
  EXPECT_TRUE(b.enable);
  EXPECT_EQ(b.srcColor, BlendFactor::One);
  EXPECT_EQ(b.dstColor, BlendFactor::OneMinusSrcAlpha);
  EXPECT_EQ(b.srcAlpha, BlendFactor::One);
  EXPECT_EQ(b.dstAlpha, BlendFactor::OneMinusSrcAlpha);
  EXPECT_EQ(b.colorOp, BlendOp::Add);
  EXPECT_EQ(b.alphaOp, BlendOp::Add);
  EXPECT_EQ(b.writeMask, ColorWrite::All);
  for (const Rgba& s : kSources)
    for (const Rgba& d : kDests) {
      // c_o = c'_s + (1 - a_s) c_d with c'_s = a_s c_s (the source stored premultiplied).
      const Rgba p = {s.r * s.a, s.g * s.a, s.b * s.a, s.a};
      const float k = 1.0f - s.a;
      expectRgbaNear(blend(b, p, d), {p.r + k * d.r, p.g + k * d.g, p.b + k * d.b, s.a + k * d.a});
      // And it agrees with un-premultiplied "over" of the same colour.
      expectRgbaNear(blend(b, p, d), blend(blendOver(), s, d));
    }
}

TEST(BlendPresets, AdditiveFactorsAndFormula) {
  const BlendTargetState b = blendAdditive();
  EXPECT_TRUE(b.enable);
  EXPECT_EQ(b.srcColor, BlendFactor::SrcAlpha);
  EXPECT_EQ(b.dstColor, BlendFactor::One);
  EXPECT_EQ(b.srcAlpha, BlendFactor::Zero);
  EXPECT_EQ(b.dstAlpha, BlendFactor::One);
  EXPECT_EQ(b.colorOp, BlendOp::Add);
  EXPECT_EQ(b.alphaOp, BlendOp::Add);
  EXPECT_EQ(b.writeMask, ColorWrite::All);
  for (const Rgba& s : kSources)
    for (const Rgba& d : kDests) {
      // c_o = a_s c_s + c_d; the destination's alpha (its coverage) is kept: glow only brightens.
      expectRgbaNear(blend(b, s, d), {s.a * s.r + d.r, s.a * s.g + d.g, s.a * s.b + d.b, d.a});
    }
}

} // namespace
} // namespace rtr::gfx
