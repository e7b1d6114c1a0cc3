#pragma once
// TextureImage: the texel data of one 2D texture with its mip chain (note §6.2.2 "mipmapping"), each level's
// bytes exactly as the GPU image holds them (tightly packed rows, RGBA, level 0 first). Both backends
// sample these same bytes, every level: the Vulkan backend uploads them, the CPU reference reads them.
//
// Loading (OpenImageIO, any of PNG, JPEG, TGA, EXR, HDR, ...): 1-4 channels are expanded to RGBA (grey ->
// R=G=B, missing alpha = 1). 8-bit files become RGBA8_SRGB or RGBA8_UNORM by the *declared* colour space
// (glTF: base colour and emissive are sRGB, everything else linear), whatever the file itself claims.
// Everything else (float, half, 16-bit integer) becomes RGBA32_SFLOAT holding linear values; a 16-bit
// integer file declared sRGB is decoded to linear on the way.
// Mip chains (CPU option; the GPU path is vkCmdBlitImage in engine/vk): Vulkan's sizes, floor halving
// down to 1x1 for any size. Each level is filtered from the one above (OpenImageIO's resize for Triangle,
// Lanczos3 and Kaiser; an exact area average for Box), in linear light for sRGB images (decode with the
// exact sRGB curve, filter, encode), without premultiplying alpha (the same as vkCmdBlitImage).
// Array layers (cube faces, 2D array layers, core/cube_map.h): each layer is filtered on its own, exactly as
// a 2D image; cube faces too, so a cube's mip levels are not seamless (no filtering across face edges; the
// sampler's seamless cube filtering still joins the faces at sampling time).
// Limits: alpha is treated as straight, not premultiplied.
#include "core/result.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace rtr {

enum class TexelFormat : uint8_t {
  RGBA8_SRGB,    // VK_FORMAT_R8G8B8A8_SRGB: bytes hold sRGB-encoded RGB, linear alpha
  RGBA8_UNORM,   // VK_FORMAT_R8G8B8A8_UNORM: bytes hold value*255
  RGBA16_SFLOAT, // VK_FORMAT_R16G16B16A16_SFLOAT: IEEE half, native byte order
  RGBA32_SFLOAT, // VK_FORMAT_R32G32B32A32_SFLOAT: float, native byte order
};

// Bytes of one RGBA texel of `format` (4, 4, 8, 16).
int texelBytes(TexelFormat format);

// How the colour values of an 8-bit file are to be read: sRGB-encoded (colour textures) or linear (data).
enum class ColorSpace : uint8_t { Srgb, Linear };

// Filters of the CPU mip generator. Box: the area average of each texel's footprint (the 2x2 average for
// even sizes, what a linear-filter blit gives; exact, mean-preserving weights for odd sizes); Triangle: tent
// over 4x4 source texels; Lanczos3: windowed sinc, 3 lobes; Kaiser: sinc with a Kaiser window (radius 3
// destination texels, beta 4), sharper than Box with less ringing than Lanczos.
enum class MipFilter : uint8_t { Box, Triangle, Lanczos3, Kaiser };

struct MipLevel {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> bytes; // width*height*layers*texelBytes(format), rows top to bottom, no row padding
};

struct TextureImage {
  int width = 0;  // of level 0
  int height = 0; // of level 0
  TexelFormat format = TexelFormat::RGBA8_SRGB;
  // Array layers: 1 for a 2D texture, 6 for a cube map (faces +X, -X, +Y, -Y, +Z, -Z as Vulkan orders
  // them), n for a 2D array. Each level's bytes hold its layers one after another (layer-major).
  int layers = 1;
  bool cube = false;            // the layers are the six faces of a cube map (layers == 6)
  std::vector<MipLevel> levels; // levels[0] is the full image
};

// Vulkan's full mip chain length: floor(log2(max(w, h))) + 1 (1 for a 1x1 image; 0 for a bad size).
int mipLevelCount(int width, int height);
// Size of level `level` along one axis: max(1, size >> level).
int mipSize(int size, int level);

// Reads `path` into a one-level TextureImage. Fails with one line starting with the path for a missing,
// unreadable or truncated file, a channel count outside 1..4, a zero size, or a side over `maxDimension`
// (the caller passes the device's maxImageDimension2D).
Result<TextureImage> loadTexture(const std::filesystem::path& path, ColorSpace colorSpace,
                                 int maxDimension = 16384);

// Decodes an encoded image held in memory (a glTF data: URI or buffer view, ...) by the same rules as
// loadTexture, through OpenImageIO's IOMemReader proxy (no file is written). Errors are one line starting
// with `displayName` ("name: cannot load texture: why"). The format is recognised from the bytes' signature
// (PNG, JPEG, OpenEXR, Radiance HDR, BMP, GIF, TIFF); bytes without one (TGA) are tried by displayName's
// extension, then by every OpenImageIO reader that reads from memory.
Result<TextureImage> loadTextureFromMemory(const uint8_t* bytes, size_t size, const std::string& displayName,
                                           ColorSpace colorSpace, int maxDimension = 16384);

// Replaces levels 1.. with the full chain filtered down from level 0 (see the file comment), every layer
// on its own. Fails (image unchanged) when level 0 is missing or its byte count does not match
// width x height x layers.
Result<void> generateMipsCpu(TextureImage& image, MipFilter filter);

// One layer of one level in linear light: float RGBA, row-major (sRGB RGB decoded with the exact curve;
// UNORM bytes / 255; float formats as stored). Empty when level/layer are out of range or the bytes do not
// match the size. For code that filters or resamples texels (cube_map.cpp).
std::vector<float> decodeLinear(const TextureImage& image, int level, int layer);
// Linear float RGBA (width*height*4 values) -> the bytes of one layer in `format` (sRGB-encoded and rounded
// for RGBA8_SRGB, clamped and rounded for UNORM, converted for the float formats).
std::vector<uint8_t> encodeLinear(const std::vector<float>& rgba, int width, int height, TexelFormat format);

} // namespace rtr
