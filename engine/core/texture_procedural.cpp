// Procedural textures (see texture_procedural.h for every formula).
#include "core/texture_procedural.h"

#include "core/image_convert.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/packing.hpp>
#include <glm/vec2.hpp>
#include <string>

namespace rtr::procedural {

namespace {

Result<void> checkSize(const char* what, int width, int height) {
  if (width < 1 || height < 1 || width > kMaxProceduralSize || height > kMaxProceduralSize)
    return Error{std::string(what) + ": size " + std::to_string(width) + "x" + std::to_string(height) +
                 " outside 1.." + std::to_string(kMaxProceduralSize)};
  return {};
}

TextureImage blank(int width, int height, TexelFormat format) {
  TextureImage t;
  t.width = width;
  t.height = height;
  t.format = format;
  t.levels.resize(1);
  t.levels[0].width = width;
  t.levels[0].height = height;
  t.levels[0].bytes.assign(size_t(width) * size_t(height) * size_t(texelBytes(format)), 0);
  return t;
}

uint8_t* texelAt(MipLevel& level, TexelFormat format, int x, int y) {
  return level.bytes.data() + (size_t(y) * size_t(level.width) + size_t(x)) * size_t(texelBytes(format));
}

// Stores 8-bit codes as they are (RGBA8 formats) or as code / 255 (float formats).
void storeCodes(const Rgba8& c, TexelFormat format, uint8_t* out) {
  if (format == TexelFormat::RGBA8_SRGB || format == TexelFormat::RGBA8_UNORM) {
    out[0] = c.r, out[1] = c.g, out[2] = c.b, out[3] = c.a;
    return;
  }
  const glm::vec4 v(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f);
  encodeTexel(v, format, out); // float formats store the value as given
}

} // namespace

void encodeTexel(const glm::vec4& c, TexelFormat format, uint8_t* out) {
  switch (format) {
  case TexelFormat::RGBA8_SRGB:
    for (int i = 0; i < 3; ++i) out[i] = quantizeUnorm8(linearToSrgb(std::clamp(c[i], 0.0f, 1.0f)));
    out[3] = quantizeUnorm8(c[3]);
    return;
  case TexelFormat::RGBA8_UNORM:
    for (int i = 0; i < 4; ++i) out[i] = quantizeUnorm8(c[i]);
    return;
  case TexelFormat::RGBA16_SFLOAT:
    for (int i = 0; i < 4; ++i) {
      const uint16_t h = glm::packHalf1x16(c[i]);
      std::memcpy(out + 2 * i, &h, 2);
    }
    return;
  case TexelFormat::RGBA32_SFLOAT:
    std::memcpy(out, &c[0], 16);
    return;
  }
}

glm::vec4 decodeTexel(const uint8_t* in, TexelFormat format) {
  glm::vec4 c(0.0f);
  switch (format) {
  case TexelFormat::RGBA8_SRGB:
    for (int i = 0; i < 3; ++i) c[i] = srgbToLinear(in[i] / 255.0f);
    c[3] = in[3] / 255.0f;
    break;
  case TexelFormat::RGBA8_UNORM:
    for (int i = 0; i < 4; ++i) c[i] = in[i] / 255.0f;
    break;
  case TexelFormat::RGBA16_SFLOAT:
    for (int i = 0; i < 4; ++i) {
      uint16_t h = 0;
      std::memcpy(&h, in + 2 * i, 2);
      c[i] = glm::unpackHalf1x16(h);
    }
    break;
  case TexelFormat::RGBA32_SFLOAT:
    std::memcpy(&c[0], in, 16);
    break;
  }
  return c;
}

Result<TextureImage> checker(int width, int height, int squaresX, int squaresY, const glm::vec4& colorA,
                             const glm::vec4& colorB, TexelFormat format) {
  RTR_TRY(checkSize("checker", width, height));
  if (squaresX < 1 || squaresY < 1 || squaresX > width || squaresY > height)
    return Error{"checker: square counts must be 1..size per axis"};
  TextureImage t = blank(width, height, format);
  const int bytes = texelBytes(format);
  uint8_t a[16], b[16];
  encodeTexel(colorA, format, a);
  encodeTexel(colorB, format, b);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int sx = int(int64_t(x) * squaresX / width), sy = int(int64_t(y) * squaresY / height);
      std::memcpy(texelAt(t.levels[0], format, x, y), (sx + sy) % 2 == 0 ? a : b, size_t(bytes));
    }
  return t;
}

Rgba8 uvGridCellCodes(int cx, int cy, int cellsX, int cellsY) {
  Rgba8 c;
  c.r = uint8_t((255 * cx) / std::max(1, cellsX - 1));
  c.g = uint8_t((255 * cy) / std::max(1, cellsY - 1));
  c.b = (cx + cy) % 2 == 0 ? 64 : 192;
  c.a = 255;
  return c;
}

Result<TextureImage> uvGrid(int width, int height, int cellsX, int cellsY, TexelFormat format) {
  RTR_TRY(checkSize("uv-grid", width, height));
  if (cellsX < 1 || cellsY < 1 || cellsX > 256 || cellsY > 256)
    return Error{"uv-grid: cell counts must be 1..256 per axis"};
  if (width % cellsX != 0 || height % cellsY != 0)
    return Error{"uv-grid: size " + std::to_string(width) + "x" + std::to_string(height) +
                 " is not a multiple of the cell counts " + std::to_string(cellsX) + "x" +
                 std::to_string(cellsY)};
  TextureImage t = blank(width, height, format);
  const int cw = width / cellsX, ch = height / cellsY;
  const Rgba8 line{kUvGridLine[0], kUvGridLine[1], kUvGridLine[2], kUvGridLine[3]};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const bool onLine = x % cw == 0 || y % ch == 0;
      storeCodes(onLine ? line : uvGridCellCodes(x / cw, y / ch, cellsX, cellsY), format,
                 texelAt(t.levels[0], format, x, y));
    }
  return t;
}

Result<TextureImage> gradient(int width, int height, const glm::vec4& colorA, const glm::vec4& colorB,
                              GradientSpace space, TexelFormat format) {
  RTR_TRY(checkSize("gradient", width, height));
  TextureImage t = blank(width, height, format);
  const int bytes = texelBytes(format);
  std::vector<uint8_t> row(size_t(width) * size_t(bytes));
  for (int x = 0; x < width; ++x) {
    const float s = (float(x) + 0.5f) / float(width);
    glm::vec4 c = glm::mix(colorA, colorB, s);
    if (space == GradientSpace::Srgb)
      for (int i = 0; i < 3; ++i) {
        const float ea = linearToSrgb(std::clamp(colorA[i], 0.0f, 1.0f));
        const float eb = linearToSrgb(std::clamp(colorB[i], 0.0f, 1.0f));
        c[i] = srgbToLinear(ea + (eb - ea) * s);
      }
    encodeTexel(c, format, row.data() + size_t(x) * size_t(bytes));
  }
  for (int y = 0; y < height; ++y) std::memcpy(texelAt(t.levels[0], format, 0, y), row.data(), row.size());
  return t;
}

Result<void> tintMipLevels(TextureImage& image, const std::vector<glm::vec4>& colours, int firstLevel) {
  if (colours.empty()) return Error{"tint: no colours given"};
  if (firstLevel < 0) return Error{"tint: first level must be >= 0"};
  if (image.levels.empty()) return Error{"tint: the texture has no levels"};
  const int bytes = texelBytes(image.format);
  for (size_t i = size_t(firstLevel); i < image.levels.size(); ++i) {
    uint8_t texel[16];
    encodeTexel(colours[(i - size_t(firstLevel)) % colours.size()], image.format, texel);
    std::vector<uint8_t>& b = image.levels[i].bytes;
    for (size_t o = 0; o + size_t(bytes) <= b.size(); o += size_t(bytes))
      std::memcpy(&b[o], texel, size_t(bytes));
  }
  return {};
}

const std::vector<glm::vec4>& mipTintPalette() {
  static const std::vector<glm::vec4> palette = {
      {1.0f, 0.0f, 0.0f, 1.0f},  {0.0f, 1.0f, 0.0f, 1.0f},    {0.0f, 0.0f, 1.0f, 1.0f},
      {1.0f, 1.0f, 0.0f, 1.0f},  {1.0f, 0.0f, 1.0f, 1.0f},    {0.0f, 1.0f, 1.0f, 1.0f},
      {1.0f, 0.25f, 0.0f, 1.0f}, {0.25f, 0.0f, 1.0f, 1.0f},   {0.0f, 1.0f, 0.25f, 1.0f},
      {1.0f, 1.0f, 1.0f, 1.0f},  {0.25f, 0.25f, 0.25f, 1.0f}, {0.0f, 0.0f, 0.0f, 1.0f}};
  return palette;
}

// --- signed distance glyph -------------------------------------------------------------------------------

namespace {

constexpr float kHalfWidth = 0.06f;

float segmentDistance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
  return glm::length(p - (a + t * ab));
}

// The right half (x >= c.x) of the circle of radius r about c: exact distance to the arc.
float rightArcDistance(glm::vec2 p, glm::vec2 c, float r) {
  if (p.x >= c.x) return std::abs(glm::length(p - c) - r);
  return std::min(glm::length(p - glm::vec2(c.x, c.y - r)), glm::length(p - glm::vec2(c.x, c.y + r)));
}

} // namespace

float signedDistanceGlyphAt(float u, float v) {
  const glm::vec2 p(u, v);
  // "R": stem, top bar, bowl arc (centre (0.5, 0.32), radius 0.17), middle bar, leg.
  float d = segmentDistance(p, {0.3f, 0.15f}, {0.3f, 0.85f});
  d = std::min(d, segmentDistance(p, {0.3f, 0.15f}, {0.5f, 0.15f}));
  d = std::min(d, rightArcDistance(p, {0.5f, 0.32f}, 0.17f));
  d = std::min(d, segmentDistance(p, {0.3f, 0.49f}, {0.5f, 0.49f}));
  d = std::min(d, segmentDistance(p, {0.45f, 0.49f}, {0.7f, 0.85f}));
  return kHalfWidth - d;
}

Result<TextureImage> signedDistanceGlyph(int size, float spread) {
  RTR_TRY(checkSize("sdf-glyph", size, size));
  if (!(spread > 0.0f) || spread > float(size) / 4.0f)
    return Error{"sdf-glyph: spread must be in (0, size/4] texels"};
  TextureImage t = blank(size, size, TexelFormat::RGBA8_UNORM);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float dTexels =
          signedDistanceGlyphAt((float(x) + 0.5f) / float(size), (float(y) + 0.5f) / float(size)) *
          float(size);
      const uint8_t q = quantizeUnorm8(0.5f + dTexels / (2.0f * spread));
      uint8_t* out = texelAt(t.levels[0], t.format, x, y);
      out[0] = out[1] = out[2] = out[3] = q;
    }
  return t;
}

// --- summed-area table -----------------------------------------------------------------------------------

namespace {

Result<void> checkLevel0(const TextureImage& image) {
  if (image.levels.empty()) return Error{"summed-area table: the texture has no levels"};
  const MipLevel& l = image.levels[0];
  if (l.width < 1 || l.height < 1 ||
      l.bytes.size() < size_t(l.width) * size_t(l.height) * size_t(texelBytes(image.format)))
    return Error{"summed-area table: level 0's byte count does not match its size"};
  return {};
}

} // namespace

glm::vec4 imageMean(const TextureImage& image) {
  if (!checkLevel0(image).ok()) return glm::vec4(0.0f);
  const MipLevel& l = image.levels[0];
  const size_t n = size_t(l.width) * size_t(l.height), bytes = size_t(texelBytes(image.format));
  double sum[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < n; ++i) {
    const glm::vec4 c = decodeTexel(l.bytes.data() + i * bytes, image.format);
    for (int k = 0; k < 4; ++k) sum[k] += c[k];
  }
  return glm::vec4(float(sum[0] / double(n)), float(sum[1] / double(n)), float(sum[2] / double(n)),
                   float(sum[3] / double(n)));
}

Result<TextureImage> summedAreaTable(const TextureImage& image, const glm::vec4& offset) {
  RTR_TRY(checkLevel0(image));
  const MipLevel& src = image.levels[0];
  const int w = src.width, h = src.height;
  const size_t bytes = size_t(texelBytes(image.format));
  TextureImage t = blank(w, h, TexelFormat::RGBA32_SFLOAT);
  // Running sums in double: column sums above the current row plus the row's prefix.
  std::vector<double> above(size_t(w) * 4, 0.0);
  for (int y = 0; y < h; ++y) {
    double row[4] = {0, 0, 0, 0};
    for (int x = 0; x < w; ++x) {
      const glm::vec4 c =
          decodeTexel(src.bytes.data() + (size_t(y) * size_t(w) + size_t(x)) * bytes, image.format);
      float out[4];
      for (int k = 0; k < 4; ++k) {
        row[k] += double(c[k]) - double(offset[k]);
        above[size_t(x) * 4 + size_t(k)] += row[k];
        out[k] = float(above[size_t(x) * 4 + size_t(k)]);
      }
      std::memcpy(texelAt(t.levels[0], t.format, x, y), out, 16);
    }
  }
  return t;
}

} // namespace rtr::procedural
