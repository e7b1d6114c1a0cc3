// Effect files: each state key lands in its PipelineDesc field, presets match gfx's, paths resolve against
// the effect file, and bad input gives one line with the JSON path.
#include "scene/effect.h"
#include "support/paths.h"

#include <fstream>
#include <gtest/gtest.h>

namespace rtr::scene {
namespace {

std::string errorOf(const std::string& text) {
  auto r = parseEffect(text, "fx.json");
  return r.ok() ? "(parsed without error)" : r.error().message;
}

std::string withState(const std::string& state) {
  return R"({"vertex": "a.vert.glsl", "fragment": "a.frag.glsl", "state": )" + state + "}";
}

TEST(EffectJson, MinimalEffectHasPipelineDescDefaults) {
  auto r = parseEffect(R"({"vertex": "v.glsl", "fragment": "f.glsl"})", "/fx/dir/plain.json");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->name, "plain"); // the file stem when there is no "name"
  EXPECT_TRUE(r->state == gfx::PipelineDesc{});
  EXPECT_EQ(r->vertex, std::filesystem::path("/fx/dir/v.glsl"));
  EXPECT_EQ(r->fragment, std::filesystem::path("/fx/dir/f.glsl"));
  EXPECT_TRUE(r->geometry.empty());
  EXPECT_TRUE(r->params.empty());
  EXPECT_EQ(r->file, std::filesystem::path("/fx/dir/plain.json"));
}

TEST(EffectJson, ShaderPathsAreRelativeToTheEffectFile) {
  auto r = parseEffect(R"({"vertex": "../shaders/v.glsl", "geometry": "g.glsl", "fragment": "/abs/f.glsl"})",
                       "/fx/dir/e.json");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->vertex, std::filesystem::path("/fx/shaders/v.glsl"));
  EXPECT_EQ(r->geometry, std::filesystem::path("/fx/dir/g.glsl"));
  EXPECT_EQ(r->fragment, std::filesystem::path("/abs/f.glsl"));
}

TEST(EffectJson, EveryStateKeyReachesItsField) {
  auto r = parseEffect(withState(R"({
    "input_assembly": {"topology": "line-strip", "primitive_restart": true},
    "raster": {"polygon": "line", "cull": "front-and-back", "front_face": "cw", "depth_clamp": true,
               "rasterizer_discard": true, "depth_bias": {"constant": 1.5, "clamp": 0.25, "slope": 2},
               "line_width": 3},
    "multisample": {"sample_shading": true, "min_sample_shading": 0.5, "alpha_to_coverage": true,
                    "alpha_to_one": true, "sample_mask": 10},
    "depth": {"test": true, "write": true, "compare": "greater-or-equal", "bounds_test": true,
              "min_bounds": 0.25, "max_bounds": 0.75},
    "stencil": {"test": true,
                "front": {"fail": "zero", "pass": "replace", "depth_fail": "invert", "compare": "equal",
                          "compare_mask": 15, "write_mask": 240, "reference": 7},
                "back": {"pass": "increment-and-wrap", "compare": "never"}},
    "blend": {"constants": [0.1, 0.2, 0.3, 0.4],
              "targets": [{"src_color": "constant-color", "dst_color": "one-minus-src1-alpha", "color_op": "max",
                           "src_alpha": "dst-alpha", "dst_alpha": "zero", "alpha_op": "reverse-subtract",
                           "write_mask": "rb"},
                          "additive"]}})"),
                       "fx.json");
  ASSERT_TRUE(r.ok()) << r.error().message;
  // Built field by field from the JSON above, independently of the parser.
  gfx::PipelineDesc d;
  d.inputAssembly.topology = gfx::PrimitiveTopology::LineStrip;
  d.inputAssembly.primitiveRestart = true;
  d.raster.polygon = gfx::PolygonMode::Line;
  d.raster.cull = gfx::CullMode::FrontAndBack;
  d.raster.front = gfx::FrontFace::Clockwise;
  d.raster.depthClamp = true;
  d.raster.rasterizerDiscard = true;
  d.raster.depthBias = true;
  d.raster.depthBiasConstant = 1.5f;
  d.raster.depthBiasClamp = 0.25f;
  d.raster.depthBiasSlope = 2.0f;
  d.raster.lineWidth = 3.0f;
  d.multisample.sampleShading = true;
  d.multisample.minSampleShading = 0.5f;
  d.multisample.alphaToCoverage = true;
  d.multisample.alphaToOne = true;
  d.multisample.sampleMask = 10;
  d.depthStencil.depthTest = true;
  d.depthStencil.depthWrite = true;
  d.depthStencil.depthCompare = gfx::CompareOp::GreaterOrEqual;
  d.depthStencil.depthBoundsTest = true;
  d.depthStencil.minDepthBounds = 0.25f;
  d.depthStencil.maxDepthBounds = 0.75f;
  d.depthStencil.stencilTest = true;
  d.depthStencil.front.fail = gfx::StencilOp::Zero;
  d.depthStencil.front.pass = gfx::StencilOp::Replace;
  d.depthStencil.front.depthFail = gfx::StencilOp::Invert;
  d.depthStencil.front.compare = gfx::CompareOp::Equal;
  d.depthStencil.front.compareMask = 15;
  d.depthStencil.front.writeMask = 240;
  d.depthStencil.front.reference = 7;
  d.depthStencil.back.pass = gfx::StencilOp::IncrementAndWrap;
  d.depthStencil.back.compare = gfx::CompareOp::Never;
  d.blend.constants[0] = 0.1f;
  d.blend.constants[1] = 0.2f;
  d.blend.constants[2] = 0.3f;
  d.blend.constants[3] = 0.4f;
  gfx::BlendTargetState& t = d.blend.targets[0];
  t.enable = true; // implied by naming factors
  t.srcColor = gfx::BlendFactor::ConstantColor;
  t.dstColor = gfx::BlendFactor::OneMinusSrc1Alpha;
  t.colorOp = gfx::BlendOp::Max;
  t.srcAlpha = gfx::BlendFactor::DstAlpha;
  t.dstAlpha = gfx::BlendFactor::Zero;
  t.alphaOp = gfx::BlendOp::ReverseSubtract;
  t.writeMask = gfx::ColorWrite::R | gfx::ColorWrite::B;
  d.blend.targets[1].enable = true; // additive: a_s c_s + c_d
  d.blend.targets[1].srcColor = gfx::BlendFactor::SrcAlpha;
  d.blend.targets[1].dstColor = gfx::BlendFactor::One;
  d.blend.targets[1].srcAlpha = gfx::BlendFactor::Zero;
  d.blend.targets[1].dstAlpha = gfx::BlendFactor::One;
  EXPECT_TRUE(r->state.inputAssembly == d.inputAssembly);
  EXPECT_TRUE(r->state.raster == d.raster);
  EXPECT_TRUE(r->state.multisample == d.multisample);
  EXPECT_TRUE(r->state.depthStencil == d.depthStencil);
  EXPECT_TRUE(r->state.blend == d.blend);
  EXPECT_TRUE(r->state.targets == gfx::TargetFormats{}); // not part of an effect
  EXPECT_TRUE(r->state == d);
}

TEST(EffectJson, BlendPresetsAndOverrides) {
  auto r = parseEffect(withState(R"({"blend": {"targets": ["over", "premultiplied-over", "opaque",
    {"preset": "over", "write_mask": "rgb"}]}})"),
                       "fx.json");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->state.blend.targets[0] == gfx::blendOver());
  EXPECT_TRUE(r->state.blend.targets[1] == gfx::blendPremultipliedOver());
  EXPECT_TRUE(r->state.blend.targets[2] == gfx::BlendTargetState{});
  gfx::BlendTargetState rgbOver = gfx::blendOver();
  rgbOver.writeMask = gfx::ColorWrite::R | gfx::ColorWrite::G | gfx::ColorWrite::B;
  EXPECT_TRUE(r->state.blend.targets[3] == rgbOver);
  // "enable": false keeps the factors but turns blending off.
  auto off = parseEffect(withState(R"({"blend": {"targets": [{"src_color": "zero", "enable": false}]}})"),
                         "fx.json");
  ASSERT_TRUE(off.ok()) << off.error().message;
  EXPECT_FALSE(off->state.blend.targets[0].enable);
  EXPECT_EQ(off->state.blend.targets[0].srcColor, gfx::BlendFactor::Zero);
}

TEST(EffectJson, Params) {
  auto r =
      parseEffect(R"({"vertex": "v", "fragment": "f", "params": {"shininess": 32, "tint": [1, 0.5, 0.25, 1],
                           "offset": [2]}})",
                  "fx.json");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->params.size(), 3u);
  EXPECT_EQ(r->params.at("shininess"), std::vector<float>{32.0f});
  EXPECT_EQ(r->params.at("tint"), (std::vector<float>{1.0f, 0.5f, 0.25f, 1.0f}));
  EXPECT_EQ(r->params.at("offset"), std::vector<float>{2.0f});
}

TEST(EffectJson, BadEnumNameListsTheValidNames) {
  EXPECT_EQ(errorOf(withState(R"({"depth": {"compare": "lesss"}})")),
            "fx.json: $.state.depth.compare: unknown value 'lesss' (did you mean 'less'? valid: never, less, "
            "equal, "
            "less-or-equal, greater, not-equal, greater-or-equal, always)");
  EXPECT_EQ(errorOf(withState(R"({"raster": {"cull": "backface"}})")),
            "fx.json: $.state.raster.cull: unknown value 'backface' (did you mean 'back'? valid: none, "
            "front, back, "
            "front-and-back)");
  EXPECT_EQ(
      errorOf(withState(R"({"blend": {"targets": ["alpha"]}})")),
      "fx.json: $.state.blend.targets[0]: unknown value 'alpha' (valid: opaque, over, premultiplied-over, "
      "additive)");
  EXPECT_EQ(errorOf(withState(R"({"blend": {"targets": [{"src_color": "src_alpha"}]}})"))
                .rfind("fx.json: $.state.blend.targets[0].src_color: unknown value 'src_alpha' (did you mean "
                       "'src-alpha'?",
                       0),
            0u);
}

// Found by the effect_json fuzz harness (tests/fuzz/corpus/effect_json/bug-key-cr.json): a key holding an
// escaped control character was quoted raw, so the one-line message broke in two.
TEST(EffectJson, ControlCharactersInKeysAreEscapedInMessages) {
  EXPECT_EQ(
      errorOf(withState(R"({"rast\r": {}})")),
      "fx.json: $.state: unknown key 'rast\\r' (valid: input_assembly, raster, multisample, depth, stencil, "
      "blend)");
  EXPECT_EQ(errorOf(withState(R"({"x\ny\u0001": 1})")).find_first_of("\r\n"), std::string::npos);
  EXPECT_NE(errorOf(withState(R"({"x\ny\u0001": 1})")).find("'x\\ny\\x01'"), std::string::npos);
}

TEST(EffectJson, ContentErrors) {
  EXPECT_EQ(errorOf(R"({"fragment": "f.glsl"})"), "fx.json: $: missing required key 'vertex'");
  EXPECT_EQ(errorOf(R"({"vertex": "v.glsl"})"), "fx.json: $: missing required key 'fragment'");
  EXPECT_EQ(errorOf(withState(R"({"rastr": {}})")),
            "fx.json: $.state: unknown key 'rastr' (did you mean 'raster'?)");
  EXPECT_EQ(errorOf(withState(R"({"depth": {"tset": true}})")),
            "fx.json: $.state.depth: unknown key 'tset' (did you mean 'test'?)");
  EXPECT_EQ(errorOf(withState(R"({"depth": {"test": "yes"}})")),
            "fx.json: $.state.depth.test: expected true or false, got string");
  EXPECT_EQ(errorOf(withState(R"({"stencil": {"front": {"reference": 256}}})")),
            "fx.json: $.state.stencil.front.reference: must be in [0, 255] (got 256)");
  EXPECT_EQ(errorOf(withState(R"({"raster": {"line_width": 0}})")),
            "fx.json: $.state.raster.line_width: must be > 0 (got 0)");
  EXPECT_EQ(errorOf(withState(R"({"depth": {"min_bounds": 0.8, "max_bounds": 0.2}})")),
            "fx.json: $.state.depth: min_bounds must be <= max_bounds");
  EXPECT_EQ(
      errorOf(withState(R"({"blend": {"targets": [{"write_mask": "rgbx"}]}})")),
      "fx.json: $.state.blend.targets[0].write_mask: write_mask is a subset of the letters 'rgba', each at "
      "most once (got 'rgbx')");
  EXPECT_EQ(errorOf(withState(R"({"blend": {"targets": ["over", "over", "over", "over", "over"]}})")),
            "fx.json: $.state.blend.targets: at most 4 targets (got 5)");
  EXPECT_EQ(errorOf(withState(R"({"blend": {"constants": [1, 1, 1]}})")),
            "fx.json: $.state.blend.constants: expected an array of 4 numbers, got an array of 3");
  EXPECT_EQ(errorOf(withState(R"({"multisample": {"sample_mask": -1}})")),
            "fx.json: $.state.multisample.sample_mask: must be in [0, 4294967295] (got -1)");
  EXPECT_EQ(errorOf(R"({"vertex": "v", "fragment": "f", "params": {"two words": 1}})"),
            "fx.json: $.params[\"two words\"]: parameter names must be identifiers ([A-Za-z_][A-Za-z0-9_]*)");
  EXPECT_EQ(errorOf(R"({"vertex": "v", "fragment": "f", "params": {"v": [1, 2, 3, 4, 5]}})"),
            "fx.json: $.params.v: expected 1 to 4 numbers, got an array of 5");
  EXPECT_EQ(errorOf(R"({"vertex": "", "fragment": "f"})"), "fx.json: $.vertex: must not be empty");
}

TEST(EffectJson, SyntaxError) {
  // The position is the last character read: the end of the unexpected token "state" (columns 2-8).
  EXPECT_EQ(errorOf("{\"vertex\": \"v\",\n \"fragment\": \"f\"\n \"state\": {}}"),
            "fx.json:3:8: syntax error while parsing object - unexpected string literal; expected '}'");
}

TEST(EffectJson, LoadEffectChecksShaderFiles) {
  const auto dir = test::testOutputDir() / "effect_json_load";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "v.glsl") << "// vertex";
  std::ofstream(dir / "ok.json") << R"({"vertex": "v.glsl", "fragment": "v.glsl"})";
  std::ofstream(dir / "bad.json") << R"({"vertex": "v.glsl", "fragment": "missing.glsl"})";
  auto ok = loadEffect(dir / "ok.json");
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->vertex, std::filesystem::absolute(dir / "v.glsl").lexically_normal());
  auto bad = loadEffect(dir / "bad.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message,
            (dir / "bad.json").string() + ": $.fragment: no such file '" +
                std::filesystem::absolute(dir / "missing.glsl").lexically_normal().string() + "'");
  auto missing = loadEffect(dir / "none.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, (dir / "none.json").string() + ": no such file");
}

TEST(EffectJson, BuiltInEffectsParse) {
  // The shipped effects (shaders/effects/*.json) must stay valid effect files. They are parsed the way the
  // renderer parses its embedded copies (parseEffect: shader files are looked up by name, not on disk).
  const auto dir = test::sourceDir() / "shaders" / "effects";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no " << dir;
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto r = parseEffect(text, entry.path());
    EXPECT_TRUE(r.ok()) << r.error().message;
    ++count;
  }
  EXPECT_GT(count, 0);
}

} // namespace
} // namespace rtr::scene
