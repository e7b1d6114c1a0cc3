// The merger (see merger.h): depth/stencil tests and operations, alpha to coverage, blending and colour
// writes, following Vulkan's fragment-operation rules with lavapipe 22.3.6 (llvmpipe)'s arithmetic.
//
// What llvmpipe does, read in Mesa's source (src/gallium/drivers/llvmpipe/lp_state_fs.c
// generate_unswizzled_blend, lp_bld_blend_aos.c, lp_bld_blend.c, src/gallium/auxiliary/gallivm/
// lp_bld_conv.c, lp_bld_arit.c), and what the reference therefore does:
//
// - RGBA8_UNORM targets blend in 8-bit fixed point. The shader's colour (and the dual-source colour, and
//   the blend constants) are first converted to the target's 8 bits (lp_bld_conv.c, the 4x4x32 -> 16x8
//   special case: v * 255 in float, rounded to nearest even by cvtps2dq, saturated to 0..255 by the pack),
//   so the SOURCE IS QUANTISED before blending. Factors are 8-bit values (one-minus is 255 - x); each
//   term is the normalised product (lp_build_mul_norm: t = a * b; (t + (t >> 8) + 128) >> 8, Blinn's
//   exact rounding of a * b / 255); add and subtract saturate at 255 and 0 (lp_build_add / lp_build_sub).
//   This is why 50 % white over black twice reads 128, then 192 (DESIGN.md).
// - RGBA8_SRGB and RGBA16_SFLOAT targets blend in 32-bit float (format_expands_to_float_soa: sRGB
//   formats use a float blend type; half formats blend as float). For sRGB the source, the dual source
//   and the constants are clamped to [0, 1] (NaN -> 0) but NOT quantised; the destination bytes are
//   decoded to linear float, the result is encoded on store. (llvmpipe decodes / encodes with polynomial
//   approximations, lp_bld_format_srgb.c; the reference uses the exact curves, framebuffer.cpp.) Half
//   targets are not clamped.
// - Float blending takes one shortcut of lp_build_blend (lp_bld_blend.c) that changes rounding: when
//   srcColor == dstColor and srcAlpha == dstAlpha factors and the op is add / subtract / reverse
//   subtract, the result is (src op dst) * factor instead of src*factor op dst*factor. Its other
//   rewrites (lerp for complementary factors) are unreachable for RGBA targets: lp_build_blend_aos only
//   allows them when rgb_src_factor == rgb_dst_factor, which complementary factors never are.
//   Products with a ZERO factor are 0 and with ONE are the value itself (LLVM constant shortcuts).
// - Min and max ignore the factors (Vulkan); SrcAlphaSaturate is min(As, 1 - Ad) for colour, 1 for alpha.
// - The colour write mask keeps the destination's channels where the mask is off.
// - Without blending the colour is converted and stored as is (clamped for UNORM / SRGB).
//
// Alpha to coverage (lp_state_fs.c generate_fs_loop): with a multisampled target sample s stays on iff
// alpha > s / samples (so at 4 samples: s0 iff a > 0, s1 iff a > 0.25, s2 iff a > 0.5, s3 iff a > 0.75;
// lp_build_sample_alpha_to_coverage); single-sampled, the fragment survives iff alpha > 0.5
// (lp_build_alpha_to_coverage, lp_bld_blend.c). No dithering. NaN alpha turns every sample off.
//
// Depth: the fragment's z is clamped to [0, 1] before the test and the write (llvmpipe's
// restrict_depth_values for the Vulkan depth range [0, 1]); D32_SFLOAT compares and stores float.
//
// Not implemented: logic ops, depth bounds, alpha-to-one (the caller replaces alpha), the +-inf -> 0
// quirk of llvmpipe's unorm8 conversion of out-of-range floats (the reference saturates to 255).
#include "reference/merger.h"

#include <algorithm>
#include <cstring>

namespace rtr::ref {

using gfx::BlendFactor;
using gfx::BlendOp;
using gfx::ColorFormat;
using gfx::CompareOp;
using gfx::StencilOp;

uint8_t alphaToCoverageMask(float alpha, uint32_t samples) {
  if (samples <= 1) return alpha > 0.5f ? 1 : 0;
  uint8_t mask = 0;
  const float step = 1.0f / float(samples);
  for (uint32_t s = 0; s < samples && s < 8; ++s)
    if (alpha > step * float(s)) mask |= uint8_t(1u << s);
  return mask;
}

namespace {

template <class T>
bool compare(CompareOp op, T a, T b) {
  switch (op) {
  case CompareOp::Never:
    return false;
  case CompareOp::Less:
    return a < b;
  case CompareOp::Equal:
    return a == b;
  case CompareOp::LessOrEqual:
    return a <= b;
  case CompareOp::Greater:
    return a > b;
  case CompareOp::NotEqual:
    return a != b;
  case CompareOp::GreaterOrEqual:
    return a >= b;
  default:
    return true; // Always
  }
}

uint8_t stencilOp(StencilOp op, uint8_t s, uint8_t ref) {
  switch (op) {
  case StencilOp::Zero:
    return 0;
  case StencilOp::Replace:
    return ref;
  case StencilOp::IncrementAndClamp:
    return s == 255 ? 255 : uint8_t(s + 1);
  case StencilOp::DecrementAndClamp:
    return s == 0 ? 0 : uint8_t(s - 1);
  case StencilOp::Invert:
    return uint8_t(~s);
  case StencilOp::IncrementAndWrap:
    return uint8_t(s + 1);
  case StencilOp::DecrementAndWrap:
    return uint8_t(s - 1);
  default:
    return s; // Keep
  }
}

// NaN -> 0.
float clampDepth(float z) {
  return z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
}

} // namespace

uint8_t depthStencil(Framebuffer& fb, const gfx::DepthStencilState& ds, uint32_t x, uint32_t y, uint8_t mask,
                     const std::array<float, 4>& depth, bool frontFacing) {
  const gfx::DepthFormat format = fb.desc().depth;
  if (format == gfx::DepthFormat::None || mask == 0) return mask;
  const bool stencil = ds.stencilTest && format == gfx::DepthFormat::D32_SFLOAT_S8_UINT;
  if (!stencil && !ds.depthTest) return mask;
  const gfx::StencilFaceState& face = frontFacing ? ds.front : ds.back;
  const uint8_t maskedRef = face.reference & face.compareMask;

  uint8_t passed = 0;
  const uint32_t samples = std::min<uint32_t>(fb.samples(), 4);
  for (uint32_t s = 0; s < samples; ++s) {
    if (!(mask & (1u << s))) continue;
    bool stencilPass = true;
    uint8_t stored = 0;
    if (stencil) {
      stored = fb.stencil(x, y, s);
      stencilPass = compare(face.compare, maskedRef, uint8_t(stored & face.compareMask));
    }
    bool depthPass = true;
    if (stencilPass && ds.depthTest) {
      const float z = clampDepth(depth[s]);
      depthPass = compare(ds.depthCompare, z, fb.depth(x, y, s));
      if (depthPass && ds.depthWrite) fb.setDepth(x, y, s, z);
    }
    if (stencil) {
      const StencilOp op = !stencilPass ? face.fail : (!depthPass ? face.depthFail : face.pass);
      if (op != StencilOp::Keep) {
        const uint8_t value = stencilOp(op, stored, face.reference);
        fb.setStencil(x, y, s, uint8_t((stored & ~face.writeMask) | (value & face.writeMask)));
      }
    }
    if (stencilPass && depthPass) passed |= uint8_t(1u << s);
  }
  return passed;
}

namespace {

// ---- 8-bit UNORM blending (llvmpipe's fixed-point path) ----

// lp_build_mul_norm for 8-bit values: exact round(a * b / 255).
inline uint32_t mulNorm8(uint32_t a, uint32_t b) {
  const uint32_t t = a * b;
  return (t + (t >> 8) + 128) >> 8;
}

struct Unorm8Inputs {
  uint8_t src[4], src1[4], constant[4];
};

inline uint32_t factor8(BlendFactor f, int c, const Unorm8Inputs& in, const uint8_t* dst) {
  switch (f) {
  case BlendFactor::Zero:
    return 0;
  case BlendFactor::One:
    return 255;
  case BlendFactor::SrcColor:
    return in.src[c];
  case BlendFactor::OneMinusSrcColor:
    return 255u - in.src[c];
  case BlendFactor::DstColor:
    return dst[c];
  case BlendFactor::OneMinusDstColor:
    return 255u - dst[c];
  case BlendFactor::SrcAlpha:
    return in.src[3];
  case BlendFactor::OneMinusSrcAlpha:
    return 255u - in.src[3];
  case BlendFactor::DstAlpha:
    return dst[3];
  case BlendFactor::OneMinusDstAlpha:
    return 255u - dst[3];
  case BlendFactor::ConstantColor:
    return in.constant[c];
  case BlendFactor::OneMinusConstantColor:
    return 255u - in.constant[c];
  case BlendFactor::ConstantAlpha:
    return in.constant[3];
  case BlendFactor::OneMinusConstantAlpha:
    return 255u - in.constant[3];
  case BlendFactor::SrcAlphaSaturate:
    return c == 3 ? 255u : std::min<uint32_t>(in.src[3], 255u - dst[3]);
  case BlendFactor::Src1Color:
    return in.src1[c];
  case BlendFactor::OneMinusSrc1Color:
    return 255u - in.src1[c];
  case BlendFactor::Src1Alpha:
    return in.src1[3];
  case BlendFactor::OneMinusSrc1Alpha:
    return 255u - in.src1[3];
  default:
    return 0;
  }
}

inline uint8_t blendOp8(BlendOp op, uint32_t s, uint32_t d, uint32_t sTerm, uint32_t dTerm) {
  switch (op) {
  case BlendOp::Subtract:
    return uint8_t(sTerm > dTerm ? sTerm - dTerm : 0);
  case BlendOp::ReverseSubtract:
    return uint8_t(dTerm > sTerm ? dTerm - sTerm : 0);
  case BlendOp::Min:
    return uint8_t(std::min(s, d));
  case BlendOp::Max:
    return uint8_t(std::max(s, d));
  default:
    return uint8_t(std::min<uint32_t>(sTerm + dTerm, 255)); // Add
  }
}

void blendUnorm8(const gfx::BlendTargetState& bt, const Unorm8Inputs& in, const uint8_t* dst, uint8_t* out) {
  for (int c = 0; c < 4; ++c) {
    const bool alpha = c == 3;
    const BlendOp op = alpha ? bt.alphaOp : bt.colorOp;
    const uint32_t s = in.src[c], d = dst[c];
    if (op == BlendOp::Min || op == BlendOp::Max) {
      out[c] = blendOp8(op, s, d, 0, 0);
      continue;
    }
    const uint32_t sf = factor8(alpha ? bt.srcAlpha : bt.srcColor, c, in, dst);
    const uint32_t df = factor8(alpha ? bt.dstAlpha : bt.dstColor, c, in, dst);
    out[c] = blendOp8(op, s, d, mulNorm8(s, sf), mulNorm8(d, df));
  }
}

// ---- float blending (sRGB and half targets) ----

struct FloatInputs {
  glm::vec4 src, src1, constant;
};

inline float factorF(BlendFactor f, int c, const FloatInputs& in, const glm::vec4& dst) {
  switch (f) {
  case BlendFactor::Zero:
    return 0.0f;
  case BlendFactor::One:
    return 1.0f;
  case BlendFactor::SrcColor:
    return in.src[c];
  case BlendFactor::OneMinusSrcColor:
    return 1.0f - in.src[c];
  case BlendFactor::DstColor:
    return dst[c];
  case BlendFactor::OneMinusDstColor:
    return 1.0f - dst[c];
  case BlendFactor::SrcAlpha:
    return in.src.a;
  case BlendFactor::OneMinusSrcAlpha:
    return 1.0f - in.src.a;
  case BlendFactor::DstAlpha:
    return dst.a;
  case BlendFactor::OneMinusDstAlpha:
    return 1.0f - dst.a;
  case BlendFactor::ConstantColor:
    return in.constant[c];
  case BlendFactor::OneMinusConstantColor:
    return 1.0f - in.constant[c];
  case BlendFactor::ConstantAlpha:
    return in.constant.a;
  case BlendFactor::OneMinusConstantAlpha:
    return 1.0f - in.constant.a;
  case BlendFactor::SrcAlphaSaturate:
    return c == 3 ? 1.0f : std::min(in.src.a, 1.0f - dst.a);
  case BlendFactor::Src1Color:
    return in.src1[c];
  case BlendFactor::OneMinusSrc1Color:
    return 1.0f - in.src1[c];
  case BlendFactor::Src1Alpha:
    return in.src1.a;
  case BlendFactor::OneMinusSrc1Alpha:
    return 1.0f - in.src1.a;
  default:
    return 0.0f;
  }
}

// value * factor with llvmpipe's constant shortcuts (ZERO gives 0 even for inf / NaN, ONE the value).
inline float termF(BlendFactor f, float value, float factor) {
  if (f == BlendFactor::Zero) return 0.0f;
  if (f == BlendFactor::One) return value;
  return value * factor;
}

inline float opF(BlendOp op, float a, float b) {
  switch (op) {
  case BlendOp::Subtract:
    return a - b;
  case BlendOp::ReverseSubtract:
    return b - a;
  case BlendOp::Min:
    return std::min(a, b);
  case BlendOp::Max:
    return std::max(a, b);
  default:
    return a + b;
  }
}

glm::vec4 blendFloat(const gfx::BlendTargetState& bt, const FloatInputs& in, const glm::vec4& dst) {
  // lp_build_blend's "same factor" rewrite, see the header comment.
  const bool sameFactors = bt.srcColor == bt.dstColor && bt.srcAlpha == bt.dstAlpha;
  glm::vec4 out;
  for (int c = 0; c < 4; ++c) {
    const bool alpha = c == 3;
    const BlendOp op = alpha ? bt.alphaOp : bt.colorOp;
    const float s = in.src[c], d = dst[c];
    if (op == BlendOp::Min || op == BlendOp::Max) {
      out[c] = opF(op, s, d);
      continue;
    }
    const BlendFactor sfEnum = alpha ? bt.srcAlpha : bt.srcColor;
    const BlendFactor dfEnum = alpha ? bt.dstAlpha : bt.dstColor;
    const float sf = factorF(sfEnum, c, in, dst);
    if (sameFactors) {
      out[c] = termF(sfEnum, opF(op, s, d), sf);
      continue;
    }
    const float df = factorF(dfEnum, c, in, dst);
    out[c] = opF(op, termF(sfEnum, s, sf), termF(dfEnum, d, df));
  }
  return out;
}

// NaN -> 0.
float clamp01(float v) {
  return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}
glm::vec4 clamp01(const glm::vec4& v) {
  return {clamp01(v.r), clamp01(v.g), clamp01(v.b), clamp01(v.a)};
}

bool usesSrc1(const gfx::BlendTargetState& bt) {
  auto dual = [](BlendFactor f) {
    return f >= BlendFactor::Src1Color && f <= BlendFactor::OneMinusSrc1Alpha;
  };
  return dual(bt.srcColor) || dual(bt.dstColor) || dual(bt.srcAlpha) || dual(bt.dstAlpha);
}

void writeTarget(Framebuffer& fb, int t, const gfx::BlendTargetState& bt, const float* constants, uint32_t x,
                 uint32_t y, uint8_t mask, const glm::vec4& color, const glm::vec4& src1) {
  const ColorFormat format = fb.desc().color[t];
  const uint8_t writeMask = bt.writeMask & gfx::ColorWrite::All;
  if (writeMask == 0) return;
  const uint32_t samples = std::min<uint32_t>(fb.samples(), 4);

  if (!bt.enable) {
    uint8_t px[8];
    encodeColor(format, color, px); // once per pixel: every sample gets the same value
    uint8_t* base = fb.colorBytes(t, x, y, 0);
    const size_t bytes = fb.colorBytesPerSample(t);
    for (uint32_t s = 0; s < samples; ++s) {
      if (!(mask & (1u << s))) continue;
      if (writeMask != gfx::ColorWrite::All)
        writeColorBytes(format, px, writeMask, base + s * bytes);
      else if (bytes == 4)
        std::memcpy(base + s * 4, px, 4); // the common case: a fixed-size copy
      else
        std::memcpy(base + s * 8, px, 8);
    }
    return;
  }

  const glm::vec4 constant(constants[0], constants[1], constants[2], constants[3]);
  if (format == ColorFormat::RGBA8_UNORM) {
    Unorm8Inputs in;
    encodeColor(format, color, in.src);
    encodeColor(format, usesSrc1(bt) ? src1 : glm::vec4(0.0f), in.src1);
    encodeColor(format, constant, in.constant);
    for (uint32_t s = 0; s < samples; ++s) {
      if (!(mask & (1u << s))) continue;
      uint8_t* dst = fb.colorBytes(t, x, y, s);
      uint8_t px[4];
      blendUnorm8(bt, in, dst, px);
      writeColorBytes(format, px, writeMask, dst);
    }
    return;
  }

  const bool srgb = format == ColorFormat::RGBA8_SRGB;
  const FloatInputs in{srgb ? clamp01(color) : color, srgb ? clamp01(src1) : src1,
                       srgb ? clamp01(constant) : constant};
  for (uint32_t s = 0; s < samples; ++s) {
    if (!(mask & (1u << s))) continue;
    uint8_t* dst = fb.colorBytes(t, x, y, s);
    uint8_t px[8];
    encodeColor(format, blendFloat(bt, in, decodeColor(format, dst)), px);
    writeColorBytes(format, px, writeMask, dst);
  }
}

} // namespace

void blendAndWrite(Framebuffer& fb, const gfx::BlendState& blend, const gfx::TargetFormats& targets,
                   uint32_t x, uint32_t y, uint8_t mask, const FragmentColors& colors) {
  if (mask == 0) return;
  // The framebuffer's formats are the attachments'; `targets` (the pipeline's view of them) must agree,
  // and only its count limits the targets written.
  const int count = std::min<int>(targets.colorCount, fb.desc().colorCount);
  for (int t = 0; t < count; ++t)
    writeTarget(fb, t, blend.targets[t], blend.constants, x, y, mask, colors.color[t], colors.src1);
}

} // namespace rtr::ref
