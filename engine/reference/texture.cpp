// Decoding of TextureImage bytes into the reference sampler's linear float texels (see texture.h).
#include "reference/texture.h"

#include <array>
#include <cmath>
#include <cstring>
#include <string>

namespace rtr::ref {
namespace {

// IEEE 754 binary16 to float, all cases (zero, subnormal, normal, inf, NaN).
float halfToFloat(uint16_t h) {
  const uint32_t sign = uint32_t(h & 0x8000u) << 16;
  const uint32_t exp = (h >> 10) & 0x1fu;
  const uint32_t mant = h & 0x3ffu;
  float f;
  if (exp == 0) {
    f = std::ldexp(float(mant), -24); // subnormal (or zero): mant * 2^-24
    uint32_t bits;
    std::memcpy(&bits, &f, 4);
    bits |= sign;
    std::memcpy(&f, &bits, 4);
    return f;
  }
  const uint32_t bits =
      sign | (exp == 31 ? (0xffu << 23) | (mant << 13) : ((exp + 112u) << 23) | (mant << 13));
  std::memcpy(&f, &bits, 4);
  return f;
}

struct Tables {
  std::array<float, 256> unorm, srgbExact, srgbLavapipe;
  Tables() {
    for (int c = 0; c < 256; ++c) {
      unorm[size_t(c)] = float(c) * kUnorm8Scale; // lavapipe's UNORM8 fetch: times the rounded 1/255
      srgbExact[size_t(c)] = srgb8ToLinearExact(uint8_t(c));
      srgbLavapipe[size_t(c)] = srgb8ToLinearLavapipe(uint8_t(c));
    }
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}

void decodeLevel(const MipLevel& in, TexelFormat format, SrgbDecode srgb, size_t texels, float* out) {
  const uint8_t* b = in.bytes.data();
  switch (format) {
  case TexelFormat::RGBA8_UNORM: {
    const auto& u = tables().unorm;
    for (size_t i = 0; i < texels * 4; ++i) out[i] = u[b[i]];
    return;
  }
  case TexelFormat::RGBA8_SRGB: {
    const auto& u = tables().unorm;
    const auto& s = srgb == SrgbDecode::Exact ? tables().srgbExact : tables().srgbLavapipe;
    for (size_t i = 0; i < texels; ++i, b += 4, out += 4) {
      out[0] = s[b[0]];
      out[1] = s[b[1]];
      out[2] = s[b[2]];
      out[3] = u[b[3]]; // alpha is linear in an sRGB format
    }
    return;
  }
  case TexelFormat::RGBA16_SFLOAT:
    for (size_t i = 0; i < texels * 4; ++i) {
      uint16_t h;
      std::memcpy(&h, b + i * 2, 2);
      out[i] = halfToFloat(h);
    }
    return;
  case TexelFormat::RGBA32_SFLOAT:
    std::memcpy(out, b, texels * 16);
    return;
  }
}

} // namespace

float srgb8ToLinearExact(uint8_t c) {
  const double x = double(c) / 255.0;
  return float(x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4));
}

float srgb8ToLinearLavapipe(uint8_t c) {
  // llvmpipe's lp_build_srgb_to_linear (gallivm/lp_bld_format_srgb.c, Mesa 22.3), in float32 as it runs:
  // the 1/255 scale is folded into the polynomial's coefficients, evaluated by Horner on the integer value.
  const float x = float(c);
  if (x <= 15.0f) return x * (1.0f / (12.6f * 255.0f));
  const float c0 = 0.0023f, c1 = 0.0030f / 255.0f, c2 = 0.6935f / (255.0f * 255.0f),
              c3 = 0.3012f / (255.0f * 255.0f * 255.0f);
  return ((c3 * x + c2) * x + c1) * x + c0;
}

Result<Texture> Texture::build(const TextureImage& image, SrgbDecode srgb) {
  if (image.levels.empty()) return makeError("texture has no levels");
  if (image.layers < 1) return makeError("texture has " + std::to_string(image.layers) + " layers");
  if (image.cube && (image.layers != 6 || image.levels[0].width != image.levels[0].height))
    return makeError("cube texture must have 6 square layers");
  Texture t;
  t.layers_ = image.layers;
  t.cube_ = image.cube;
  t.format_ = image.format;
  t.levels_.resize(image.levels.size());
  const size_t texelSize = size_t(texelBytes(image.format));
  for (size_t l = 0; l < image.levels.size(); ++l) {
    const MipLevel& in = image.levels[l];
    if (in.width <= 0 || in.height <= 0) return makeError("texture level " + std::to_string(l) + " is empty");
    const size_t texels = size_t(in.width) * size_t(in.height) * size_t(image.layers);
    if (in.bytes.size() != texels * texelSize)
      return makeError("texture level " + std::to_string(l) + " has " + std::to_string(in.bytes.size()) +
                       " bytes, expected " + std::to_string(texels * texelSize));
    Level& out = t.levels_[l];
    out.width = in.width;
    out.height = in.height;
    out.texels = std::shared_ptr<float[]>(new float[texels * 4]);
    decodeLevel(in, image.format, srgb, texels, out.texels.get());
  }
  return t;
}

} // namespace rtr::ref
