#include "core/image_convert.h"

#include <algorithm>
#include <cmath>

namespace rtr {

float srgbToLinear(float e) {
  if (e <= 0.04045f) return e / 12.92f;
  return std::pow((e + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float l) {
  if (l <= 0.0031308f) return l * 12.92f;
  return 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
}

uint8_t quantizeUnorm8(float v) {
  if (!(v > 0.0f)) return 0; // also catches NaN
  if (v >= 1.0f) return 255;
  return uint8_t(std::lround(v * 255.0f));
}

Image toU8(const Image& image) {
  if (image.type == PixelType::U8) return image;
  Image out = Image::makeU8(image.width, image.height, /*srgbEncoded=*/true);
  for (size_t i = 0; i < out.u8.size(); ++i) {
    const float v = image.f32[i];
    // Every 4th value is alpha, which stays linear (coverage, not colour).
    out.u8[i] = quantizeUnorm8(i % 4 == 3 ? v : linearToSrgb(std::clamp(v, 0.0f, 1.0f)));
  }
  return out;
}

Image toLinearF32(const Image& image) {
  if (image.type == PixelType::F32) return image;
  Image out = Image::makeF32(image.width, image.height);
  for (size_t i = 0; i < out.f32.size(); ++i) {
    const float v = float(image.u8[i]) / 255.0f;
    out.f32[i] = (image.srgb && i % 4 != 3) ? srgbToLinear(v) : v;
  }
  return out;
}

bool hasConsistentStorage(const Image& image) {
  if (image.width < 0 || image.height < 0) return false;
  const size_t n = size_t(image.width) * size_t(image.height) * 4;
  return image.type == PixelType::U8 ? image.u8.size() == n : image.f32.size() == n;
}

} // namespace rtr
