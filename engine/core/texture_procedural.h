#pragma once
// Procedural textures for the texturing demos and tests (note §6): every function is deterministic (no
// randomness, no OpenImageIO) and returns a one-level TextureImage unless it says otherwise, so a test can
// compute any texel by hand from the formula stated here.
//
// Colours are linear RGBA (the scene format's convention) unless a function says otherwise; they are stored
// per the target format: RGBA8_SRGB sRGB-encodes R, G, B with the exact IEC 61966-2-1 curve and rounds to
// the nearest code (alpha linear), RGBA8_UNORM rounds value*255, RGBA16_SFLOAT stores IEEE halves,
// RGBA32_SFLOAT floats. Texel (x, y) is column x, row y, row 0 at the top (v = 0), texel centres at
// ((x + 0.5) / width, (y + 0.5) / height).
// Limits: sizes are 1..kMaxProceduralSize per side; all textures are 2D (one layer).
#include "core/result.h"
#include "core/texture_image.h"

#include <glm/vec4.hpp>
#include <vector>

namespace rtr::procedural {

inline constexpr int kMaxProceduralSize = 4096;

// The stored bytes of one texel of `format` for the linear colour `c` (see the file comment); `out` holds
// texelBytes(format) bytes.
void encodeTexel(const glm::vec4& c, TexelFormat format, uint8_t* out);
// The linear colour of the texel stored at `in` (sRGB decoded, UNORM /255, halves and floats as stored).
glm::vec4 decodeTexel(const uint8_t* in, TexelFormat format);

// A checkerboard of squaresX x squaresY squares: texel (x, y) lies in square (sx, sy) = (x * squaresX /
// width, y * squaresY / height) (integer division) and is colorA when sx + sy is even (the top-left
// square), else colorB. Sizes need not be multiples of the square counts (squares then differ by a texel).
Result<TextureImage> checker(int width, int height, int squaresX, int squaresY, const glm::vec4& colorA,
                             const glm::vec4& colorB, TexelFormat format = TexelFormat::RGBA8_SRGB);

// A test grid of cellsX x cellsY cells of cellW = width / cellsX by cellH = height / cellsY texels (width
// and height must be multiples of the cell counts) for the corresponder-function (address mode) scenes:
// each cell has its own colour, and its first column and first row are a 1-texel line in kUvGridLine, so
// every cell is framed on its left and top (the texture's right and bottom edges have no line).
// The cell colour is given as *stored 8-bit codes* so exact-fetch tests need no colour arithmetic:
//   R = (255 * cx) / max(1, cellsX - 1)      (integer division; 0 .. 255 across the grid)
//   G = (255 * cy) / max(1, cellsY - 1)
//   B = (cx + cy) even ? 64 : 192,   A = 255
// uvGridCellCodes() returns these codes. In RGBA8_SRGB and RGBA8_UNORM the bytes are exactly these codes
// (so in an sRGB texture they are sRGB-encoded colours); float formats store code / 255.
// Cell counts are 1..256 per axis, so R (and G) differ between neighbouring cells.
inline constexpr uint8_t kUvGridLine[4] = {255, 255, 255, 255};
struct Rgba8 {
  uint8_t r = 0, g = 0, b = 0, a = 0;
  bool operator==(const Rgba8&) const = default;
};
Rgba8 uvGridCellCodes(int cx, int cy, int cellsX, int cellsY);
Result<TextureImage> uvGrid(int width, int height, int cellsX, int cellsY,
                            TexelFormat format = TexelFormat::RGBA8_SRGB);

// A horizontal ramp from colorA (left) to colorB (right) for the gamma demonstration (note §5.8). Texel x
// takes t = (x + 0.5) / width and is the same in every row. GradientSpace says where the ramp is even:
//   Linear: c = mix(colorA, colorB, t) in linear light (equal steps of light; looks bright-heavy on an sRGB
//           display), then stored per format.
//   Srgb:   the sRGB encodings of colorA and colorB are mixed, e = mix(enc(A), enc(B), t), and the texel's
//           linear colour is dec(e) (equal steps of code value, perceptually even); in an RGBA8_SRGB texture
//           the stored bytes then ramp evenly. Alpha is always mixed linearly.
enum class GradientSpace : uint8_t { Linear, Srgb, Count };
Result<TextureImage> gradient(int width, int height, const glm::vec4& colorA, const glm::vec4& colorB,
                              GradientSpace space, TexelFormat format = TexelFormat::RGBA8_SRGB);

// The mip-level visualisation of note §6.2.2: every level from `firstLevel` on is replaced by a solid
// colour, level i by colours[(i - firstLevel) % colours.size()] (linear RGBA, stored per the image's
// format; all layers of a level alike). firstLevel = 0 tints every level (what the exact-λ tests want);
// 1 keeps the picture at full resolution and tints only the minified levels. Fails (image unchanged) for
// an empty colour list, a negative firstLevel or an image without levels.
Result<void> tintMipLevels(TextureImage& image, const std::vector<glm::vec4>& colours, int firstLevel = 0);
// Twelve distinct, saturated colours (red, green, blue, yellow, magenta, cyan, orange, ...), enough for a
// 2048^2 chain without repeating.
const std::vector<glm::vec4>& mipTintPalette();

// A signed distance field (note §6.2.1, Green's SDF text) of a glyph-like shape, a letter "R" drawn with
// strokes of half-width 0.06 (in units of the texture size): a stem, a bowl (two bars and a half-circle
// arc) and a diagonal leg. d is the signed distance in texels from the texel centre to the outline,
// positive inside: the distance to the union of the strokes' centre lines (segments and the arc, each
// exact) minus the half-width, so |∇d| = 1 except on medial axes and where strokes meet. Stored in
// RGBA8_UNORM, all four channels = clamp(0.5 + d / (2 * spread), 0, 1): 0.5 is the edge, a linear ramp
// of ±spread texels around it, so magnified with a bilinear fetch and a threshold at 0.5 the edge stays
// sharp. signedDistanceGlyphAt() gives d at a point (in texture units, [0,1]^2, v down) for tests.
// Limits: spread in (0, size / 4]; inside strokes the distance is the (exact) distance to the nearest
// centre line minus the half-width, which equals the true distance to the outline except near joints.
Result<TextureImage> signedDistanceGlyph(int size, float spread);
float signedDistanceGlyphAt(float u, float v); // signed distance in texture units (positive inside)

// The summed-area table (Crow; note §6.2.2) of level 0 of `image` (any format, decoded to linear light;
// layer 0 only), as one RGBA32_SFLOAT level of the same size: S(x, y) = Σ_{x' <= x, y' <= y} (c(x', y') -
// offset), inclusive. The sum over texels [x0, x1] x [y0, y1] is S(x1, y1) - S(x0-1, y1) - S(x1, y0-1) +
// S(x0-1, y0-1), with S = 0 left of column 0 and above row 0; the average adds `offset` back.
// Precision: the sums are accumulated in double and rounded once to float, so each entry is within half
// an ulp of the exact sum; an entry of magnitude M carries an error <= M * 2^-24, and the box average over
// an area of A texels from four entries an error <= 4 * M_max * 2^-24 / A. For a 256 x 256 texture of
// values in [0, 1] (M_max = 65536) that is <= 2^-6 / A: below 1/255 for A >= 4 texels. Pass the image's
// mean as `offset` (imageMean) to make the entries small (zero-mean partial sums), which for most images
// improves that bound by orders of magnitude; the consumer must then add it back.
// Fails for an image without level 0 or with inconsistent byte counts.
Result<TextureImage> summedAreaTable(const TextureImage& image, const glm::vec4& offset = glm::vec4(0.0f));
glm::vec4 imageMean(const TextureImage& image); // linear mean of level 0, layer 0 (0 for an empty image)

} // namespace rtr::procedural
