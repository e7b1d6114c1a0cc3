#pragma once
// A CPU-side RGBA image: what a backend reads back and what image files become.
// Rows are stored top row first (Vulkan's framebuffer row 0 is the top of the picture).
// Limits: always 4 channels; 8-bit (sRGB- or linear-encoded, as the target stored it) or 32-bit float.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rtr {

enum class PixelType : uint8_t { U8, F32 };

struct Image {
  int width = 0;
  int height = 0;
  PixelType type = PixelType::U8;
  // For U8: true when the bytes are sRGB-encoded (an sRGB target), false for UNORM. Informational:
  // comparisons work on stored values, as goldens are stored values.
  bool srgb = true;
  std::vector<uint8_t> u8; // width*height*4 when type == U8
  std::vector<float> f32;  // width*height*4 when type == F32

  static Image makeU8(int w, int h, bool srgbEncoded = true) {
    Image im;
    im.width = w;
    im.height = h;
    im.type = PixelType::U8;
    im.srgb = srgbEncoded;
    im.u8.assign(size_t(w) * size_t(h) * 4, 0);
    return im;
  }
  static Image makeF32(int w, int h) {
    Image im;
    im.width = w;
    im.height = h;
    im.type = PixelType::F32;
    im.srgb = false;
    im.f32.assign(size_t(w) * size_t(h) * 4, 0.0f);
    return im;
  }

  bool empty() const { return width <= 0 || height <= 0; }
  size_t index(int x, int y, int c = 0) const {
    return (size_t(y) * size_t(width) + size_t(x)) * 4 + size_t(c);
  }
  // Stored channel value as a float: U8 bytes map to [0,1] by /255 (no decoding), floats as they are.
  float channel(int x, int y, int c) const {
    return type == PixelType::U8 ? float(u8[index(x, y, c)]) * (1.0f / 255.0f) : f32[index(x, y, c)];
  }
};

} // namespace rtr
