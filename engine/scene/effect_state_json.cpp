// The "state" object of an effect file (note §3.8): PipelineDesc in JSON, one sub-object per stage of the
// note's pipeline (§3.1). Keys and enum names are listed in docs/effect-format.md. Sample counts and target
// formats are not part of an effect: the renderer fills them for the target it draws into.
#include "scene/effect_state_json.h"

namespace rtr::scene::detail {

using json::ObjectReader;
using json::Value;

namespace {

bool readByte(const ObjectReader& o, std::string_view key, uint8_t& out) {
  int v = out;
  if (!o.opt(key, v, json::closed(0, 255))) return false;
  out = uint8_t(v);
  return true;
}

bool readInputAssembly(const Value& v, gfx::InputAssemblyState& s) {
  auto o = ObjectReader::open(v, {"topology", "primitive_restart"});
  return o && o->optEnum("topology", s.topology) && o->opt("primitive_restart", s.primitiveRestart);
}

bool readDepthBias(const Value& v, gfx::RasterState& s) {
  auto o = ObjectReader::open(v, {"enable", "constant", "clamp", "slope"});
  s.depthBias = true; // giving the object turns the bias on unless it says "enable": false
  return o && o->opt("enable", s.depthBias) && o->opt("constant", s.depthBiasConstant) &&
         o->opt("clamp", s.depthBiasClamp) && o->opt("slope", s.depthBiasSlope);
}

bool readRaster(const Value& v, gfx::RasterState& s) {
  auto o = ObjectReader::open(
      v, {"polygon", "cull", "front_face", "depth_clamp", "rasterizer_discard", "depth_bias", "line_width"});
  if (!o) return false;
  if (auto b = o->get("depth_bias"); b && !readDepthBias(*b, s)) return false;
  return o->optEnum("polygon", s.polygon) && o->optEnum("cull", s.cull) &&
         o->optEnum("front_face", s.front) && o->opt("depth_clamp", s.depthClamp) &&
         o->opt("rasterizer_discard", s.rasterizerDiscard) &&
         o->opt("line_width", s.lineWidth, json::positive());
}

bool readMultisample(const Value& v, gfx::MultisampleState& s) {
  auto o = ObjectReader::open(
      v, {"sample_shading", "min_sample_shading", "alpha_to_coverage", "alpha_to_one", "sample_mask"});
  if (!o) return false;
  if (auto m = o->get("sample_mask"); m && !m->read(s.sampleMask)) return false;
  return o->opt("sample_shading", s.sampleShading) &&
         o->opt("min_sample_shading", s.minSampleShading, json::closed(0.0, 1.0)) &&
         o->opt("alpha_to_coverage", s.alphaToCoverage) && o->opt("alpha_to_one", s.alphaToOne);
}

bool readDepth(const Value& v, gfx::DepthStencilState& s) {
  auto o = ObjectReader::open(v, {"test", "write", "compare", "bounds_test", "min_bounds", "max_bounds"});
  if (!o || !o->opt("test", s.depthTest) || !o->opt("write", s.depthWrite) ||
      !o->optEnum("compare", s.depthCompare) || !o->opt("bounds_test", s.depthBoundsTest) ||
      !o->opt("min_bounds", s.minDepthBounds, json::closed(0.0, 1.0)) ||
      !o->opt("max_bounds", s.maxDepthBounds, json::closed(0.0, 1.0)))
    return false;
  if (s.minDepthBounds > s.maxDepthBounds) return o->fail("min_bounds must be <= max_bounds");
  return true;
}

bool readStencilFace(const Value& v, gfx::StencilFaceState& s) {
  auto o = ObjectReader::open(
      v, {"fail", "pass", "depth_fail", "compare", "compare_mask", "write_mask", "reference"});
  return o && o->optEnum("fail", s.fail) && o->optEnum("pass", s.pass) &&
         o->optEnum("depth_fail", s.depthFail) && o->optEnum("compare", s.compare) &&
         readByte(*o, "compare_mask", s.compareMask) && readByte(*o, "write_mask", s.writeMask) &&
         readByte(*o, "reference", s.reference);
}

bool readStencil(const Value& v, gfx::DepthStencilState& s) {
  auto o = ObjectReader::open(v, {"test", "front", "back"});
  if (!o || !o->opt("test", s.stencilTest)) return false;
  if (auto f = o->get("front"); f && !readStencilFace(*f, s.front)) return false;
  if (auto b = o->get("back"); b && !readStencilFace(*b, s.back)) return false;
  return true;
}

// "rgba", "rgb", "" ...: the channels written, each letter at most once.
bool readWriteMask(const Value& v, uint8_t& mask) {
  std::string s;
  if (!v.read(s)) return false;
  uint8_t m = 0;
  for (char c : s) {
    const uint8_t bit = c == 'r'   ? gfx::ColorWrite::R
                        : c == 'g' ? gfx::ColorWrite::G
                        : c == 'b' ? gfx::ColorWrite::B
                        : c == 'a' ? gfx::ColorWrite::A
                                   : 0;
    if (bit == 0 || (m & bit))
      return v.fail("write_mask is a subset of the letters 'rgba', each at most once (got '" + s + "')");
    m |= bit;
  }
  mask = m;
  return true;
}

bool readPreset(const Value& v, gfx::BlendTargetState& t) {
  static const char* const kPresets[] = {"opaque", "over", "premultiplied-over", "additive"};
  size_t preset = 0;
  if (!v.readName(kPresets, std::size(kPresets), preset)) return false;
  t = preset == 0   ? gfx::BlendTargetState{}
      : preset == 1 ? gfx::blendOver()
      : preset == 2 ? gfx::blendPremultipliedOver()
                    : gfx::blendAdditive();
  return true;
}

bool readBlendTarget(const Value& v, gfx::BlendTargetState& t) {
  if (v.isString()) return readPreset(v, t);
  if (!v.isObject()) return v.expected("a preset name or an object");
  auto o = ObjectReader::open(v, {"preset", "enable", "src_color", "dst_color", "color_op", "src_alpha",
                                  "dst_alpha", "alpha_op", "write_mask"});
  if (!o) return false;
  if (auto p = o->get("preset"); p && !readPreset(*p, t)) return false;
  // Naming a factor or an op means blending is wanted; "enable" still has the last word.
  for (const char* key : {"src_color", "dst_color", "color_op", "src_alpha", "dst_alpha", "alpha_op"})
    if (o->has(key)) t.enable = true;
  if (auto m = o->get("write_mask"); m && !readWriteMask(*m, t.writeMask)) return false;
  return o->opt("enable", t.enable) && o->optEnum("src_color", t.srcColor) &&
         o->optEnum("dst_color", t.dstColor) && o->optEnum("color_op", t.colorOp) &&
         o->optEnum("src_alpha", t.srcAlpha) && o->optEnum("dst_alpha", t.dstAlpha) &&
         o->optEnum("alpha_op", t.alphaOp);
}

bool readBlend(const Value& v, gfx::BlendState& s) {
  auto o = ObjectReader::open(v, {"constants", "targets"});
  if (!o || !o->optFloats("constants", s.constants, 4)) return false;
  auto targets = o->get("targets");
  if (!targets) return true;
  if (!targets->isArray()) return targets->expected("an array of blend targets");
  if (targets->size() > size_t(gfx::kMaxColorTargets))
    return targets->fail("at most " + std::to_string(gfx::kMaxColorTargets) + " targets (got " +
                         std::to_string(targets->size()) + ")");
  for (size_t i = 0; i < targets->size(); ++i)
    if (!readBlendTarget(targets->at(i), s.targets[i])) return false;
  return true;
}

} // namespace

bool readPipelineState(const Value& v, gfx::PipelineDesc& d) {
  auto o = ObjectReader::open(v, {"input_assembly", "raster", "multisample", "depth", "stencil", "blend"});
  if (!o) return false;
  if (auto x = o->get("input_assembly"); x && !readInputAssembly(*x, d.inputAssembly)) return false;
  if (auto x = o->get("raster"); x && !readRaster(*x, d.raster)) return false;
  if (auto x = o->get("multisample"); x && !readMultisample(*x, d.multisample)) return false;
  if (auto x = o->get("depth"); x && !readDepth(*x, d.depthStencil)) return false;
  if (auto x = o->get("stencil"); x && !readStencil(*x, d.depthStencil)) return false;
  if (auto x = o->get("blend"); x && !readBlend(*x, d.blend)) return false;
  return true;
}

} // namespace rtr::scene::detail
