#pragma once
// ref::Texture: a TextureImage (core/texture_image.h) decoded once into what the reference sampler reads:
// per mip level, per array layer (cube face), linear float RGBA texels, the values lavapipe's sampler
// sees before it filters (the spec orders "sRGB to linear conversion" before filtering):
//   RGBA8_UNORM   v * float(1/255), as lavapipe converts every 8-bit UNORM value it fetches or filters
//                 (lp_build_unsigned_norm_to_float: a multiply by the rounded reciprocal). That is the spec's
//                 v / 255 give or take one ulp; the ulp decides ties (a distance field's 0.5 threshold).
//   RGBA8_SRGB    RGB through the sRGB EOTF, alpha as UNORM. Two decoders:
//                 Lavapipe (default): llvmpipe 22.3's lp_build_srgb_to_linear, which the sampler uses for
//                   every 8-bit sRGB fetch (no table): c <= 15 ? c / (12.6 * 255) : the cubic
//                   0.0023 + 0.0030 x + 0.6935 x^2 + 0.3012 x^3 with x = c / 255. Its error against the
//                   exact curve stays below 0.0012 (0.3/255 in linear, largest at byte 218) and every byte
//                   re-encoded with the exact inverse curve comes back unchanged, so an sRGB texel written
//                   to an sRGB target keeps its byte (an UNORM target may see 1/255).
//                 Exact: the spec's curve, c/255 <= 0.04045 ? x / 12.92 : ((x + 0.055) / 1.055)^2.4.
//   RGBA16_SFLOAT IEEE half to float, RGBA32_SFLOAT as is (no clamping: float textures are unclamped)
// Both decoders are 256-entry tables, so building costs one table look-up per channel: a 1024^2 RGBA8
// texture with its mips builds in a few milliseconds (the CPU backend rebuilds textures per frame).
// Limits: 2D, 2D array and cube images only (no 1D/3D, no compressed or integer formats, no depth formats:
// depth compare reads the red channel of whatever format is bound).
#include "core/result.h"
#include "core/texture_image.h"

#include <cstdint>
#include <glm/vec4.hpp>
#include <memory>
#include <vector>

namespace rtr::ref {

// lavapipe's UNORM8 -> float scale (see the file comment).
inline constexpr float kUnorm8Scale = float(1.0 / 255.0);

enum class SrgbDecode : uint8_t { Lavapipe, Exact };

// Decoders of one 8-bit sRGB-encoded value to linear float (see the file comment).
float srgb8ToLinearExact(uint8_t c);
float srgb8ToLinearLavapipe(uint8_t c);

class Texture {
public:
  Texture() = default;

  // Fails (one line) for an image without levels, a level whose byte count does not match its size and
  // layer count, layers < 1, or a cube that is not 6 square layers.
  static Result<Texture> build(const TextureImage& image, SrgbDecode srgb = SrgbDecode::Lavapipe);

  int levels() const { return int(levels_.size()); }
  int layers() const { return layers_; }
  bool cube() const { return cube_; }
  TexelFormat format() const { return format_; }
  int width(int level) const { return levels_[size_t(level)].width; }
  int height(int level) const { return levels_[size_t(level)].height; }

  // Texel (x, y) of `level` and `layer`, all in range (the sampler wraps and checks before calling).
  glm::vec4 texel(int level, int layer, int x, int y) const {
    const Level& l = levels_[size_t(level)];
    const float* t =
        l.texels.get() + ((size_t(layer) * size_t(l.height) + size_t(y)) * size_t(l.width) + size_t(x)) * 4;
    return glm::vec4(t[0], t[1], t[2], t[3]);
  }

private:
  struct Level {
    int width = 0, height = 0;
    std::shared_ptr<float[]> texels; // layers * height * width * 4, layer-major, rows top to bottom; not
                                     // zero-filled first (it is all written), shared by copies
  };
  std::vector<Level> levels_;
  int layers_ = 1;
  bool cube_ = false;
  TexelFormat format_ = TexelFormat::RGBA8_UNORM;
};

} // namespace rtr::ref
