// Framebuffer storage and the format conversions of the reference pipeline (see framebuffer.h).
//
// Conversions, per format:
// - SRGB8: the exact IEC 61966-2-1 transfer functions (encode: 12.92 v for v <= 0.0031308, else
//   1.055 v^(1/2.4) - 0.055; decode: c / 12.92 for c <= 0.04045, else ((c + 0.055) / 1.055)^2.4), evaluated
//   in double; the byte is round(encode(clamp(v, 0, 1)) * 255). Decoding uses a 256-entry table; encoding
//   uses a table on the float's exponent and top mantissa bits plus one threshold comparison, which gives
//   exactly the byte of the formula (srgbEncodeExact) for every float (tested).
//   lavapipe (llvmpipe lp_bld_format_srgb.c) uses polynomial / rational approximations of these curves in
//   its shaders, so a byte can differ from the exact curve by one in places; the reference keeps the exact
//   curve (the cross-backend tolerance is 2/255).
// - UNORM8: round(clamp(v, 0, 1) * 255) to nearest, ties to even, computed as llvmpipe's shaders do
//   (lp_bld_conv.c, the 4x4x32 -> 16x8 float -> unorm8 case: the float product v * 255.0f, rounded by
//   cvtps2dq in the default round-to-nearest-even mode, saturated by the pack). Clears use the same
//   conversion (lavapipe's clear packs with util_format's float_to_ubyte, which can differ on exact ties
//   of the product only).
// - RGBA16_SFLOAT: glm::packHalf1x16 / unpackHalf1x16 (round to nearest even, no clamping).
#include "reference/framebuffer.h"

#include "reference/raster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <glm/gtc/packing.hpp>
#include <new>
#include <string>

namespace rtr::ref {

double srgbEncodeExact(double v) {
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

double srgbDecodeExact(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

namespace {

// NaN -> 0.
float clamp01(float v) {
  return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

uint32_t floatBits(float v) {
  uint32_t b;
  std::memcpy(&b, &v, 4);
  return b;
}
float bitsFloat(uint32_t b) {
  float v;
  std::memcpy(&v, &b, 4);
  return v;
}

// The byte the exact formula gives for a float already in [0, 1].
uint8_t srgbByteExact(float v) {
  return uint8_t(std::floor(srgbEncodeExact(double(v)) * 255.0 + 0.5));
}

// Fast exact encoder. Floats below 2^-13 encode to byte 0 (12.92 * 255 * 2^-13 = 0.40 < 0.5). Above, the
// table has one cell per (exponent, top 7 mantissa bits); a cell spans a relative width of 1/128, over
// which the encoded byte grows by less than one (its steepest log-slope, 255 * 1.055 / 2.4 = 112 at
// v = 1, times 1/128 < 1), so the byte at the cell's start plus one comparison with the next byte's
// threshold (the smallest float reaching it) is exact.
struct SrgbEncoder {
  static constexpr int kMantissaBits = 7;
  static constexpr uint32_t kMinBits = (127u - 13u) << 23; // 2^-13
  static constexpr uint32_t kOneBits = 127u << 23;         // 1.0f
  static constexpr int kShift = 23 - kMantissaBits;
  static constexpr size_t kCells = (kOneBits - kMinBits) >> kShift; // 13 octaves * 128

  std::array<uint8_t, kCells> cellStart{};
  std::array<float, 257> threshold{}; // threshold[k]: smallest float in [0,1] with byte >= k; [256] = +inf

  SrgbEncoder() {
    threshold[0] = 0.0f;
    for (int k = 1; k < 256; ++k) {
      // Binary search on the (monotone) float bits in [0, 1].
      uint32_t lo = 0, hi = kOneBits; // byte(lo) < k <= byte(hi)
      while (hi - lo > 1) {
        const uint32_t mid = lo + (hi - lo) / 2;
        if (srgbByteExact(bitsFloat(mid)) >= k)
          hi = mid;
        else
          lo = mid;
      }
      threshold[k] = bitsFloat(hi);
    }
    threshold[256] = INFINITY;
    for (size_t c = 0; c < kCells; ++c)
      cellStart[c] = srgbByteExact(bitsFloat(kMinBits + uint32_t(c << kShift)));
  }

  uint8_t encode(float v) const {
    if (!(v > 0.0f)) return 0; // also NaN
    if (v >= 1.0f) return 255;
    const uint32_t b = floatBits(v);
    if (b < kMinBits) return 0;
    const uint8_t start = cellStart[(b - kMinBits) >> kShift];
    return uint8_t(start + (v >= threshold[start + 1u] ? 1 : 0));
  }
};

const SrgbEncoder& srgbEncoder() {
  static const SrgbEncoder enc;
  return enc;
}

struct DecodeTables {
  std::array<float, 256> srgb{}, unorm{};
  DecodeTables() {
    for (int i = 0; i < 256; ++i) {
      srgb[i] = float(srgbDecodeExact(i / 255.0));
      unorm[i] = float(i / 255.0);
    }
  }
};

const DecodeTables& decodeTables() {
  static const DecodeTables t;
  return t;
}

size_t bytesPerSample(gfx::ColorFormat f) {
  return f == gfx::ColorFormat::RGBA16_SFLOAT ? 8 : 4;
}

} // namespace

uint8_t encodeSrgb8(float linear) {
  return srgbEncoder().encode(linear);
}
uint8_t encodeUnorm8(float v) {
  // llvmpipe's float -> unorm8: the float product v * 255, rounded to nearest even. Adding and removing
  // 2^23 rounds a float in [0, 2^23) to an integer in the default rounding mode (ties to even) without a
  // libm call; the build never enables -ffast-math, so the compiler keeps both operations.
  const float t = clamp01(v) * 255.0f;
  return uint8_t((t + 8388608.0f) - 8388608.0f);
}
float decodeSrgb8(uint8_t c) {
  return decodeTables().srgb[c];
}
float decodeUnorm8(uint8_t c) {
  return decodeTables().unorm[c];
}

void encodeColor(gfx::ColorFormat format, const glm::vec4& linear, uint8_t* out) {
  switch (format) {
  case gfx::ColorFormat::RGBA8_SRGB: {
    const SrgbEncoder& enc = srgbEncoder();
    out[0] = enc.encode(linear.r);
    out[1] = enc.encode(linear.g);
    out[2] = enc.encode(linear.b);
    out[3] = encodeUnorm8(linear.a); // alpha is never sRGB-encoded
    break;
  }
  case gfx::ColorFormat::RGBA8_UNORM:
    for (int c = 0; c < 4; ++c) out[c] = encodeUnorm8(linear[c]);
    break;
  default: {
    uint16_t h[4];
    for (int c = 0; c < 4; ++c) h[c] = glm::packHalf1x16(linear[c]);
    std::memcpy(out, h, 8);
    break;
  }
  }
}

glm::vec4 decodeColor(gfx::ColorFormat format, const uint8_t* in) {
  const DecodeTables& t = decodeTables();
  switch (format) {
  case gfx::ColorFormat::RGBA8_SRGB:
    return {t.srgb[in[0]], t.srgb[in[1]], t.srgb[in[2]], t.unorm[in[3]]};
  case gfx::ColorFormat::RGBA8_UNORM:
    return {t.unorm[in[0]], t.unorm[in[1]], t.unorm[in[2]], t.unorm[in[3]]};
  default: {
    uint16_t h[4];
    std::memcpy(h, in, 8);
    return {glm::unpackHalf1x16(h[0]), glm::unpackHalf1x16(h[1]), glm::unpackHalf1x16(h[2]),
            glm::unpackHalf1x16(h[3])};
  }
  }
}

Result<Framebuffer> Framebuffer::create(const FramebufferDesc& desc) {
  if (desc.width < 1 || desc.width > kMaxTargetSize || desc.height < 1 || desc.height > kMaxTargetSize)
    return makeError("reference framebuffer: size " + std::to_string(desc.width) + "x" +
                     std::to_string(desc.height) + " is out of range: width and height must be 1.." +
                     std::to_string(kMaxTargetSize));
  if (desc.samples != 1 && desc.samples != 4)
    return makeError("reference framebuffer: " + std::to_string(desc.samples) +
                     " samples per pixel are not offered (offered: 1 and 4, as on lavapipe)");
  if (desc.colorCount > gfx::kMaxColorTargets)
    return makeError("reference framebuffer: " + std::to_string(desc.colorCount) +
                     " colour targets; at most " + std::to_string(gfx::kMaxColorTargets));
  for (int t = 0; t < desc.colorCount; ++t)
    if (desc.color[t] >= gfx::ColorFormat::Count)
      return makeError("reference framebuffer: colour target " + std::to_string(t) +
                       " has an unknown format (" + std::to_string(int(desc.color[t])) + ")");
  if (desc.depth >= gfx::DepthFormat::Count)
    return makeError("reference framebuffer: unknown depth format (" + std::to_string(int(desc.depth)) + ")");

  Framebuffer fb;
  fb.desc_ = desc;
  const size_t n = size_t(desc.width) * desc.height * desc.samples;
  try {
    for (int t = 0; t < desc.colorCount; ++t) fb.color_[t].assign(n * bytesPerSample(desc.color[t]), 0);
    if (desc.depth != gfx::DepthFormat::None) fb.depth_.assign(n, 0.0f);
    if (desc.depth == gfx::DepthFormat::D32_SFLOAT_S8_UINT) fb.stencil_.assign(n, 0);
  } catch (const std::bad_alloc&) {
    return makeFailure("out of host memory: reference framebuffer " + std::to_string(desc.width) + "x" +
                       std::to_string(desc.height) + " at " + std::to_string(desc.samples) +
                       " samples (std::bad_alloc)");
  }
  return fb;
}

void Framebuffer::clearColor(int target, const glm::vec4& linear) {
  if (target < 0 || target >= desc_.colorCount) return;
  uint8_t px[8];
  encodeColor(desc_.color[target], linear, px);
  const size_t bpp = bytesPerSample(desc_.color[target]);
  std::vector<uint8_t>& buf = color_[target];
  for (size_t i = 0; i < buf.size(); i += bpp) std::memcpy(&buf[i], px, bpp);
}

void Framebuffer::clearDepthStencil(float depth, uint8_t stencil) {
  std::fill(depth_.begin(), depth_.end(), depth);
  std::fill(stencil_.begin(), stencil_.end(), stencil);
}

glm::vec4 Framebuffer::load(int target, uint32_t x, uint32_t y, uint32_t sample) const {
  return decodeColor(desc_.color[target], colorBytes(target, x, y, sample));
}

void Framebuffer::store(int target, uint32_t x, uint32_t y, uint32_t sample, const glm::vec4& linear,
                        uint8_t writeMask) {
  uint8_t px[8];
  const gfx::ColorFormat f = desc_.color[target];
  encodeColor(f, linear, px);
  writeColorBytes(f, px, writeMask, colorBytes(target, x, y, sample));
}

void writeColorBytes(gfx::ColorFormat format, const uint8_t* px, uint8_t writeMask, uint8_t* dst) {
  if ((writeMask & gfx::ColorWrite::All) == gfx::ColorWrite::All) {
    if (format == gfx::ColorFormat::RGBA16_SFLOAT)
      std::memcpy(dst, px, 8);
    else
      std::memcpy(dst, px, 4);
    return;
  }
  const size_t bpc = bytesPerSample(format) / 4;
  for (int c = 0; c < 4; ++c)
    if (writeMask & (1u << c)) std::memcpy(dst + c * bpc, px + c * bpc, bpc);
}

namespace {
// The mean of four UNORM8 samples as lavapipe's resolve computes it (u_blitter's resolve shader: each
// sample fetched as byte * float(1/255), summed in float in sample order, times 1/4, stored as v * 255
// rounded to nearest even). Where the byte mean is a half (the four bytes sum to 2 mod 4) the float
// rounding of that chain, not an even-odd rule, decides the side: a mean of 0.5 reads 0 and of 127.5 reads
// 128 (measured), of 204.5 (199, 199, 199, 221) reads 205. Found with random smooth-coloured triangles at
// 4x (tests/raster_rules/interpolation_test.cpp), where halves-to-even differed on ~1.5 % of pixels.
uint8_t meanOfFour(uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  constexpr float k = float(1.0 / 255.0); // lavapipe's UNORM8 fetch scale (texture.h kUnorm8Scale)
  const float sum = ((float(a) * k + float(b) * k) + float(c) * k) + float(d) * k;
  return encodeUnorm8(sum * 0.25f);
}
} // namespace

Image Framebuffer::resolve(int target) const {
  const uint32_t w = desc_.width, h = desc_.height, ns = desc_.samples;
  if (target < 0 || target >= desc_.colorCount) return Image{};
  const gfx::ColorFormat f = desc_.color[target];
  const std::vector<uint8_t>& buf = color_[target];
  if (f != gfx::ColorFormat::RGBA16_SFLOAT) {
    Image im = Image::makeU8(int(w), int(h), f == gfx::ColorFormat::RGBA8_SRGB);
    if (ns == 1) {
      std::memcpy(im.u8.data(), buf.data(), buf.size());
      return im;
    }
    const size_t pixels = size_t(w) * h;
    if (f == gfx::ColorFormat::RGBA8_SRGB) {
      // sRGB: lavapipe resolves in linear light (decode, mean, encode; measured: one lit sample of four over
      // a dark background reads 90, where the mean of the stored bytes would be 81). Alpha is linear.
      for (size_t p = 0; p < pixels; ++p) {
        const uint8_t* s = &buf[p * 16];
        for (int c = 0; c < 3; ++c)
          im.u8[p * 4 + c] = encodeSrgb8(0.25f * (decodeSrgb8(s[c]) + decodeSrgb8(s[4 + c]) +
                                                  decodeSrgb8(s[8 + c]) + decodeSrgb8(s[12 + c])));
        im.u8[p * 4 + 3] = meanOfFour(s[3], s[7], s[11], s[15]);
      }
      return im;
    }
    // UNORM: the float mean of the four stored samples (meanOfFour).
    for (size_t p = 0; p < pixels; ++p) {
      const uint8_t* s = &buf[p * 16];
      for (int c = 0; c < 4; ++c) im.u8[p * 4 + c] = meanOfFour(s[c], s[4 + c], s[8 + c], s[12 + c]);
    }
    return im;
  }
  Image im = Image::makeF32(int(w), int(h));
  const size_t pixels = size_t(w) * h;
  for (size_t p = 0; p < pixels; ++p) {
    glm::vec4 sum(0.0f);
    for (uint32_t s = 0; s < ns; ++s) sum += decodeColor(f, &buf[(p * ns + s) * 8]);
    // The mean in float, held by the resolved half-float attachment (so rounded to half).
    const glm::vec4 mean = sum / float(ns);
    for (int c = 0; c < 4; ++c) im.f32[p * 4 + c] = glm::unpackHalf1x16(glm::packHalf1x16(mean[c]));
  }
  return im;
}

} // namespace rtr::ref
