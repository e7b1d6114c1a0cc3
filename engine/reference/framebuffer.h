#pragma once
// The CPU reference pipeline's framebuffer (note §2.4.4 "color buffer", "z-buffer", stencil buffer, §3.7):
// per-sample colour, depth and stencil storage in the attachments' own formats, so that every value the
// merger reads back is what the Vulkan attachment would hold.
//
// Storage, per sample:
// - RGBA8_SRGB / RGBA8_UNORM: 4 bytes as the attachment stores them (sRGB-encoded or not).
// - RGBA16_SFLOAT: 4 IEEE half floats.
// - D32_SFLOAT: float; D32_SFLOAT_S8_UINT: float + uint8 stencil.
// Sample s of pixel (x, y) is element ((y * width + x) * samples + s).
//
// resolve(): samples == 1 copies; samples == 4 averages the four samples as lavapipe 22.3.6 does (measured
// here): UNORM samples averaged in float as its resolve shader does (byte * float(1/255), summed in
// sample order, * 1/4, stored rounded to nearest even); sRGB colour decoded to linear, averaged and
// encoded (DESIGN.md's "plain mean of the 8-bit values" holds for UNORM only, up to that rounding); half
// floats averaged. Returns the Image a readback of the resolved attachment would give.
#include "core/image.h"
#include "core/result.h"
#include "gfx/pipeline_desc.h"

#include <cstdint>
#include <glm/vec4.hpp>
#include <vector>

namespace rtr::ref {

struct FramebufferDesc {
  uint32_t width = 0, height = 0; // 1..kMaxTargetSize (raster.h)
  uint32_t samples = 1;           // 1 or 4
  uint8_t colorCount = 1;         // 0..gfx::kMaxColorTargets
  gfx::ColorFormat color[gfx::kMaxColorTargets] = {gfx::ColorFormat::RGBA8_SRGB, gfx::ColorFormat::RGBA8_SRGB,
                                                   gfx::ColorFormat::RGBA8_SRGB,
                                                   gfx::ColorFormat::RGBA8_SRGB};
  gfx::DepthFormat depth = gfx::DepthFormat::None;
};

// Format conversions shared with the merger (exact curves and rounding rules: framebuffer.cpp).
double srgbEncodeExact(double linear);  // IEC 61966-2-1 linear -> non-linear, for v in [0, 1]
double srgbDecodeExact(double encoded); // IEC 61966-2-1 non-linear -> linear, for c in [0, 1]
uint8_t encodeSrgb8(float linear);      // == round(srgbEncodeExact(clamp(v, 0, 1)) * 255); NaN -> 0
uint8_t encodeUnorm8(float v);          // round(clamp(v, 0, 1) * 255), ties to even; NaN -> 0
float decodeSrgb8(uint8_t c);           // table of srgbDecodeExact(c / 255)
float decodeUnorm8(uint8_t c);          // c / 255
// One sample's stored bytes (4 for 8-bit formats, 8 for half) from linear RGBA, and back. Alpha is never
// sRGB-encoded.
void encodeColor(gfx::ColorFormat format, const glm::vec4& linear, uint8_t* out);
glm::vec4 decodeColor(gfx::ColorFormat format, const uint8_t* in);
// Copies the channels of `writeMask` (gfx::ColorWrite bits) of encoded bytes `px` to `dst`.
void writeColorBytes(gfx::ColorFormat format, const uint8_t* px, uint8_t writeMask, uint8_t* dst);

class Framebuffer {
public:
  // Fails with one line for a size, sample count or format the reference does not offer.
  static Result<Framebuffer> create(const FramebufferDesc& desc);

  const FramebufferDesc& desc() const { return desc_; }
  uint32_t width() const { return desc_.width; }
  uint32_t height() const { return desc_.height; }
  uint32_t samples() const { return desc_.samples; }

  // vkCmdClearAttachments / load-op CLEAR: `linear` is converted to the format as a store would
  // (sRGB-encoded for SRGB formats, rounded to nearest for 8-bit, to half for SFLOAT).
  void clearColor(int target, const glm::vec4& linear);
  void clearDepthStencil(float depth, uint8_t stencil);

  // One sample's colour as the merger sees it: decoded to linear float (sRGB decode for SRGB formats,
  // /255 for UNORM, half -> float). store() encodes back (clamped to [0,1] for 8-bit formats).
  glm::vec4 load(int target, uint32_t x, uint32_t y, uint32_t sample) const;
  void store(int target, uint32_t x, uint32_t y, uint32_t sample, const glm::vec4& linear, uint8_t writeMask);

  float depth(uint32_t x, uint32_t y, uint32_t sample) const { return depth_[index(x, y, sample)]; }
  void setDepth(uint32_t x, uint32_t y, uint32_t sample, float z) { depth_[index(x, y, sample)] = z; }
  uint8_t stencil(uint32_t x, uint32_t y, uint32_t sample) const { return stencil_[index(x, y, sample)]; }
  void setStencil(uint32_t x, uint32_t y, uint32_t sample, uint8_t s) { stencil_[index(x, y, sample)] = s; }

  // Raw stored bytes of one sample (4 for 8-bit formats, 8 for half): the 8-bit merger path blends these.
  // The samples of one pixel are consecutive: colorBytes(t, x, y, s) = colorBytes(t, x, y, 0) + s * bytes.
  uint8_t* colorBytes(int target, uint32_t x, uint32_t y, uint32_t sample) {
    return color_[target].data() + index(x, y, sample) * colorBytesPerSample(target);
  }
  const uint8_t* colorBytes(int target, uint32_t x, uint32_t y, uint32_t sample) const {
    return color_[target].data() + index(x, y, sample) * colorBytesPerSample(target);
  }
  size_t colorBytesPerSample(int target) const {
    return desc_.color[target] == gfx::ColorFormat::RGBA16_SFLOAT ? 8 : 4;
  }

  // The single-sample image of colour target `target` (see the header comment). U8 for 8-bit formats
  // (Image::srgb set for SRGB), F32 for SFLOAT.
  Image resolve(int target) const;

private:
  size_t index(uint32_t x, uint32_t y, uint32_t s) const {
    return (size_t(y) * desc_.width + x) * desc_.samples + s;
  }
  FramebufferDesc desc_;
  std::vector<uint8_t> color_[gfx::kMaxColorTargets]; // bytes per sample: 4 (8-bit) or 8 (half)
  std::vector<float> depth_;
  std::vector<uint8_t> stencil_;
};

} // namespace rtr::ref
