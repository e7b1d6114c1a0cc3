// Procedural textures (core/texture_procedural.h): exact texels of checker, uv-grid and gradient from the
// formulas in the header, tinted mip levels, the SDF glyph's sign, slope and sharpness under magnification,
// and summed-area tables against brute-force sums. Expected values are computed here (the sRGB curve and
// the glyph's geometry are written out in this file, not taken from the code under test).
#include "core/texture_procedural.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <vector>

namespace {

using rtr::TexelFormat;
using rtr::TextureImage;
namespace proc = rtr::procedural;

double encodeSrgb(double l) {
  return l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
}
double decodeSrgb(double e) {
  return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}
int code(double v) {
  return int(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

std::vector<int> texel8(const TextureImage& t, int x, int y, int level = 0) {
  const auto& l = t.levels[size_t(level)];
  const uint8_t* p = l.bytes.data() + (size_t(y) * size_t(l.width) + size_t(x)) * 4;
  return {p[0], p[1], p[2], p[3]};
}

TEST(ProceduralChecker, ExactTexelsInSrgbAndUnorm) {
  const glm::vec4 red(1, 0, 0, 1), grey(0.5f, 0.5f, 0.5f, 1);
  auto srgb = proc::checker(8, 8, 2, 2, red, grey, TexelFormat::RGBA8_SRGB);
  ASSERT_TRUE(srgb.ok()) << srgb.error().message;
  ASSERT_EQ(srgb->levels.size(), 1u);
  EXPECT_EQ(srgb->format, TexelFormat::RGBA8_SRGB);
  const int g = code(encodeSrgb(0.5)); // 188: linear 0.5 stored sRGB-encoded
  EXPECT_EQ(g, 188);
  EXPECT_EQ(texel8(*srgb, 0, 0), (std::vector<int>{255, 0, 0, 255})); // top-left square is colour A
  EXPECT_EQ(texel8(*srgb, 3, 3), (std::vector<int>{255, 0, 0, 255}));
  EXPECT_EQ(texel8(*srgb, 4, 0), (std::vector<int>{g, g, g, 255}));
  EXPECT_EQ(texel8(*srgb, 3, 7), (std::vector<int>{g, g, g, 255}));
  EXPECT_EQ(texel8(*srgb, 7, 7), (std::vector<int>{255, 0, 0, 255}));
  auto unorm = proc::checker(8, 8, 2, 2, red, grey, TexelFormat::RGBA8_UNORM);
  ASSERT_TRUE(unorm.ok());
  EXPECT_EQ(texel8(*unorm, 4, 0), (std::vector<int>{128, 128, 128, 255})); // 127.5 rounds up
}

TEST(ProceduralChecker, SizesThatAreNotMultiplesSplitByIntegerDivision) {
  // 5 texels, 2 squares: x * 2 / 5 is 0 for x = 0, 1, 2 and 1 for x = 3, 4.
  auto t = proc::checker(5, 3, 2, 1, glm::vec4(1), glm::vec4(0, 0, 0, 1), TexelFormat::RGBA8_UNORM);
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(texel8(*t, 2, 1)[0], 255);
  EXPECT_EQ(texel8(*t, 3, 1)[0], 0);
  EXPECT_FALSE(proc::checker(0, 4, 1, 1, glm::vec4(1), glm::vec4(0), TexelFormat::RGBA8_UNORM).ok());
  EXPECT_FALSE(proc::checker(4, 4, 5, 1, glm::vec4(1), glm::vec4(0), TexelFormat::RGBA8_UNORM).ok());
}

TEST(ProceduralChecker, FloatFormatStoresLinearValues) {
  auto t =
      proc::checker(2, 2, 2, 2, glm::vec4(0.25f, 0.5f, 2.0f, 1.0f), glm::vec4(0), TexelFormat::RGBA32_SFLOAT);
  ASSERT_TRUE(t.ok());
  float v[4];
  std::memcpy(v, t->levels[0].bytes.data(), 16);
  EXPECT_EQ(v[0], 0.25f);
  EXPECT_EQ(v[1], 0.5f);
  EXPECT_EQ(v[2], 2.0f); // not clamped in float formats
}

TEST(ProceduralUvGrid, CellCodesAndLinesAtKnownTexels) {
  // 32 x 16, 4 x 2 cells of 8 x 8 texels. R = 255*cx/3, G = 255*cy/1, B = 64 (cx+cy even) or 192.
  auto t = proc::uvGrid(32, 16, 4, 2, TexelFormat::RGBA8_SRGB);
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(texel8(*t, 9, 9), (std::vector<int>{85, 255, 64, 255}));    // cell (1, 1)
  EXPECT_EQ(texel8(*t, 13, 4), (std::vector<int>{85, 0, 192, 255}));    // cell (1, 0)
  EXPECT_EQ(texel8(*t, 31, 15), (std::vector<int>{255, 255, 64, 255})); // cell (3, 1), no line at the edge
  EXPECT_EQ(texel8(*t, 1, 1), (std::vector<int>{0, 0, 64, 255}));       // cell (0, 0)
  EXPECT_EQ(texel8(*t, 8, 3), (std::vector<int>{255, 255, 255, 255}));  // first column of cell (1, 0)
  EXPECT_EQ(texel8(*t, 20, 8), (std::vector<int>{255, 255, 255, 255})); // first row of cell (2, 1)
  EXPECT_EQ(texel8(*t, 0, 0), (std::vector<int>{255, 255, 255, 255}));
}

TEST(ProceduralUvGrid, EveryCellHasItsOwnColourUpTo256Cells) {
  for (int n : {2, 7, 16, 256}) {
    std::vector<proc::Rgba8> seen;
    for (int cy = 0; cy < n; ++cy)
      for (int cx = 0; cx < n; ++cx) {
        const proc::Rgba8 c = proc::uvGridCellCodes(cx, cy, n, n);
        EXPECT_EQ(c.r, uint8_t((255 * cx) / (n - 1)));
        EXPECT_EQ(c.g, uint8_t((255 * cy) / (n - 1)));
        if (n <= 16) {
          EXPECT_EQ(std::count(seen.begin(), seen.end(), c), 0) << n << " " << cx << "," << cy;
          seen.push_back(c);
        }
      }
    // Neighbouring cells differ in R (and G) for every count up to 256: the step 255/(n-1) is >= 1.
    for (int cx = 1; cx < n; ++cx)
      EXPECT_NE(proc::uvGridCellCodes(cx, 0, n, n).r, proc::uvGridCellCodes(cx - 1, 0, n, n).r);
  }
}

TEST(ProceduralUvGrid, RejectsSizesThatAreNotMultiples) {
  auto t = proc::uvGrid(30, 16, 4, 2);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().message, "uv-grid: size 30x16 is not a multiple of the cell counts 4x2");
  EXPECT_FALSE(proc::uvGrid(512, 512, 512, 1).ok()); // more than 256 cells
}

TEST(ProceduralGradient, LinearAndSrgbRampsAtTexelCentres) {
  const glm::vec4 black(0, 0, 0, 1), white(1);
  const double t[4] = {0.125, 0.375, 0.625, 0.875}; // (x + 0.5) / 4
  auto linUnorm = proc::gradient(4, 2, black, white, proc::GradientSpace::Linear, TexelFormat::RGBA8_UNORM);
  auto linSrgb = proc::gradient(4, 2, black, white, proc::GradientSpace::Linear, TexelFormat::RGBA8_SRGB);
  auto encSrgb = proc::gradient(4, 2, black, white, proc::GradientSpace::Srgb, TexelFormat::RGBA8_SRGB);
  auto encUnorm = proc::gradient(4, 2, black, white, proc::GradientSpace::Srgb, TexelFormat::RGBA8_UNORM);
  ASSERT_TRUE(linUnorm.ok() && linSrgb.ok() && encSrgb.ok() && encUnorm.ok());
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 2; ++y) {
      EXPECT_EQ(texel8(*linUnorm, x, y)[0], code(t[x])) << x;             // 32, 96, 159, 223
      EXPECT_EQ(texel8(*linSrgb, x, y)[0], code(encodeSrgb(t[x]))) << x;  // light even, codes bunched high
      EXPECT_EQ(texel8(*encSrgb, x, y)[0], code(t[x])) << x;              // codes even
      EXPECT_EQ(texel8(*encUnorm, x, y)[0], code(decodeSrgb(t[x]))) << x; // codes even, stored as light
      EXPECT_EQ(texel8(*linUnorm, x, y)[3], 255);
    }
}

TEST(ProceduralTint, ReplacesLevelsFromTheFirstWithCyclingColours) {
  auto t = proc::checker(8, 8, 2, 2, glm::vec4(1), glm::vec4(0, 0, 0, 1), TexelFormat::RGBA8_SRGB);
  ASSERT_TRUE(t.ok());
  ASSERT_TRUE(rtr::generateMipsCpu(*t, rtr::MipFilter::Box).ok());
  ASSERT_EQ(t->levels.size(), 4u);
  const auto level0 = t->levels[0].bytes;
  ASSERT_TRUE(proc::tintMipLevels(*t, {glm::vec4(1, 0, 0, 1), glm::vec4(0, 0.5f, 0, 1)}, 1).ok());
  EXPECT_EQ(t->levels[0].bytes, level0);
  const int half = code(encodeSrgb(0.5));
  const std::vector<int> expected[4] = {{}, {255, 0, 0, 255}, {0, half, 0, 255}, {255, 0, 0, 255}};
  for (int level = 1; level < 4; ++level) {
    const auto& l = t->levels[size_t(level)];
    for (int y = 0; y < l.height; ++y)
      for (int x = 0; x < l.width; ++x) EXPECT_EQ(texel8(*t, x, y, level), expected[level]) << level;
  }
  ASSERT_TRUE(proc::tintMipLevels(*t, proc::mipTintPalette()).ok()); // every level, level 0 too
  EXPECT_EQ(texel8(*t, 5, 2, 0), (std::vector<int>{255, 0, 0, 255}));
  EXPECT_EQ(texel8(*t, 0, 0, 1), (std::vector<int>{0, 255, 0, 255}));
  EXPECT_FALSE(proc::tintMipLevels(*t, {}).ok());
  TextureImage empty;
  EXPECT_FALSE(proc::tintMipLevels(empty, proc::mipTintPalette()).ok());
}

TEST(ProceduralTint, PaletteColoursAreDistinct) {
  const auto& p = proc::mipTintPalette();
  ASSERT_GE(p.size(), 12u); // a 2048^2 chain has 12 levels
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j) EXPECT_NE(p[i], p[j]) << i << " " << j;
}

// --- SDF glyph ---------------------------------------------------------------------------------------------

// The glyph's geometry as the header states it, written out again: an "R" of strokes of half-width 0.06.
double segDist(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay;
  const double t = std::clamp(((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(px - (ax + t * dx), py - (ay + t * dy));
}
double glyphDistance(double x, double y) { // positive inside, texture units
  double d = segDist(x, y, 0.3, 0.15, 0.3, 0.85);
  d = std::min(d, segDist(x, y, 0.3, 0.15, 0.5, 0.15));
  d = std::min(d, segDist(x, y, 0.3, 0.49, 0.5, 0.49));
  d = std::min(d, segDist(x, y, 0.45, 0.49, 0.7, 0.85));
  const double arc = x >= 0.5 ? std::abs(std::hypot(x - 0.5, y - 0.32) - 0.17)
                              : std::min(std::hypot(x - 0.5, y - 0.15), std::hypot(x - 0.5, y - 0.49));
  return 0.06 - std::min(d, arc);
}

double sdfValue(const TextureImage& t, int x, int y) {
  return t.levels[0].bytes[(size_t(y) * size_t(t.width) + size_t(x)) * 4] / 255.0;
}

TEST(ProceduralSdf, SignInsideAndOutsideAtKnownPoints) {
  const int size = 64;
  auto t = proc::signedDistanceGlyph(size, 4.0f);
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->format, TexelFormat::RGBA8_UNORM);
  auto at = [&](double u, double v) { return sdfValue(*t, int(u * size), int(v * size)); };
  EXPECT_GT(at(0.3, 0.7), 0.9);    // on the stem's centre line: d = 3.8 texels -> 0.98
  EXPECT_GT(at(0.575, 0.67), 0.9); // on the leg's centre line
  EXPECT_GT(at(0.67, 0.32), 0.9);  // on the bowl's arc
  EXPECT_LT(at(0.5, 0.32), 0.1);   // the bowl's hole: 0.17 - 0.06 from the arc
  EXPECT_EQ(at(0.05, 0.5), 0.0);   // far outside, clamped
  EXPECT_EQ(at(0.9, 0.1), 0.0);
  for (int c = 1; c < 4; ++c) // R = G = B = A
    EXPECT_EQ(t->levels[0].bytes[(20 * size + 19) * 4 + size_t(c)], t->levels[0].bytes[(20 * size + 19) * 4]);
}

TEST(ProceduralSdf, SlopeIsOneOverTwoSpreadPerTexelAwayFromTheMedialAxis) {
  // Left of the stem (edge at x = 0.24 * 64 = 15.36 texels) on row 44 (v ≈ 0.695), the nearest feature is the
  // stem's straight edge: the value rises by 1 / (2 * spread) = 0.125 per texel, and not at all along y.
  const int size = 64;
  const float spread = 4.0f;
  auto t = proc::signedDistanceGlyph(size, spread);
  ASSERT_TRUE(t.ok());
  const double slope = 1.0 / (2.0 * spread), tol = 1.0 / 255.0; // one code of quantisation per texel
  for (int x = 12; x < 18; ++x) {
    EXPECT_NEAR(sdfValue(*t, x + 1, 44) - sdfValue(*t, x, 44), slope, tol) << x;
    EXPECT_NEAR(sdfValue(*t, x, 45) - sdfValue(*t, x, 44), 0.0, tol) << x;
  }
  // Right of the bowl's arc on its centre row (v = 20.5/64 ≈ 0.32): the outline's normal is horizontal.
  for (int x = 44; x < 49; ++x) EXPECT_NEAR(sdfValue(*t, x, 20) - sdfValue(*t, x + 1, 20), slope, tol) << x;
}

TEST(ProceduralSdf, MagnifiedBilinearThresholdKeepsTheShapeSharp) {
  // Magnify 8x: bilinear interpolation (texel centres at (i + 0.5) / size, clamped at the edges) and a
  // threshold at 0.5 must match the analytic inside test at every sample more than half a texel from the
  // outline: the edge is a sharp curve, not a blurred band.
  const int size = 64, samples = size * 8;
  auto t = proc::signedDistanceGlyph(size, 4.0f);
  ASSERT_TRUE(t.ok());
  int checked = 0, wrong = 0;
  for (int j = 0; j < samples; ++j)
    for (int i = 0; i < samples; ++i) {
      const double u = (i + 0.5) / samples, v = (j + 0.5) / samples;
      const double d = glyphDistance(u, v) * size;
      if (std::abs(d) < 0.5) continue;
      const double fx = std::clamp(u * size - 0.5, 0.0, size - 1.0),
                   fy = std::clamp(v * size - 0.5, 0.0, size - 1.0);
      const int x0 = std::min(int(fx), size - 2), y0 = std::min(int(fy), size - 2);
      const double ax = fx - x0, ay = fy - y0;
      const double s = (1 - ay) * ((1 - ax) * sdfValue(*t, x0, y0) + ax * sdfValue(*t, x0 + 1, y0)) +
                       ay * ((1 - ax) * sdfValue(*t, x0, y0 + 1) + ax * sdfValue(*t, x0 + 1, y0 + 1));
      ++checked;
      wrong += (s > 0.5) != (d > 0);
    }
  EXPECT_GT(checked, samples * samples / 2);
  EXPECT_EQ(wrong, 0);
}

TEST(ProceduralSdf, RejectsBadSpread) {
  EXPECT_FALSE(proc::signedDistanceGlyph(64, 0.0f).ok());
  EXPECT_FALSE(proc::signedDistanceGlyph(64, 17.0f).ok()); // > size / 4
}

// --- summed-area table -------------------------------------------------------------------------------------

TextureImage noiseSrgb(int w, int h) {
  TextureImage t;
  t.width = w, t.height = h, t.format = TexelFormat::RGBA8_SRGB;
  t.levels.push_back({w, h, std::vector<uint8_t>(size_t(w) * size_t(h) * 4)});
  uint32_t seed = 12345;
  for (auto& b : t.levels[0].bytes) {
    seed = seed * 1664525u + 1013904223u;
    b = uint8_t(seed >> 24);
  }
  return t;
}

TEST(ProceduralSat, RectangleSumsMatchBruteForce) {
  const int w = 37, h = 23;
  const TextureImage src = noiseSrgb(w, h);
  for (bool centred : {false, true}) {
    const glm::vec4 offset = centred ? proc::imageMean(src) : glm::vec4(0.0f);
    auto sat = proc::summedAreaTable(src, offset);
    ASSERT_TRUE(sat.ok()) << sat.error().message;
    ASSERT_EQ(sat->format, TexelFormat::RGBA32_SFLOAT);
    ASSERT_EQ(sat->levels.size(), 1u);
    auto S = [&](int x, int y, int c) -> double {
      if (x < 0 || y < 0) return 0.0;
      float v;
      std::memcpy(&v, sat->levels[0].bytes.data() + ((size_t(y) * w + size_t(x)) * 4 + size_t(c)) * 4, 4);
      return v;
    };
    const int rects[][4] = {{0, 0, 36, 22},  {0, 0, 0, 0},     {5, 3, 5, 3},
                            {10, 2, 30, 19}, {36, 22, 36, 22}, {1, 0, 20, 22}};
    for (const auto& r : rects)
      for (int c = 0; c < 4; ++c) {
        double brute = 0.0;
        for (int y = r[1]; y <= r[3]; ++y)
          for (int x = r[0]; x <= r[2]; ++x) {
            const double b = src.levels[0].bytes[(size_t(y) * w + size_t(x)) * 4 + size_t(c)] / 255.0;
            brute += (c == 3 ? b : decodeSrgb(b)) - offset[c];
          }
        const double sum =
            S(r[2], r[3], c) - S(r[0] - 1, r[3], c) - S(r[2], r[1] - 1, c) + S(r[0] - 1, r[1] - 1, c);
        // The header's bound: four entries each within M * 2^-24 (M <= w * h for values in [0, 1]), plus
        // the float sRGB decode of each texel of the rectangle (<= 2e-7 each).
        const double area = double(r[2] - r[0] + 1) * (r[3] - r[1] + 1);
        const double tol = 4.0 * w * h * std::ldexp(1.0, -24) + area * 2e-7;
        EXPECT_NEAR(sum, brute, tol) << centred << " rect " << r[0] << "," << r[1] << " c" << c;
      }
  }
}

TEST(ProceduralSat, LargeConstantTableIsExactAndCentringShrinksEntries) {
  auto ones = proc::checker(256, 256, 1, 1, glm::vec4(1), glm::vec4(1), TexelFormat::RGBA8_UNORM);
  ASSERT_TRUE(ones.ok());
  auto sat = proc::summedAreaTable(*ones);
  ASSERT_TRUE(sat.ok());
  float last[4];
  std::memcpy(last, sat->levels[0].bytes.data() + (size_t(256 * 256) - 1) * 16, 16);
  EXPECT_EQ(last[0], 65536.0f); // integers up to 2^24 are exact in float
  auto centred = proc::summedAreaTable(*ones, proc::imageMean(*ones));
  ASSERT_TRUE(centred.ok());
  std::memcpy(last, centred->levels[0].bytes.data() + (size_t(256 * 256) - 1) * 16, 16);
  EXPECT_EQ(last[0], 0.0f);
  EXPECT_FALSE(proc::summedAreaTable(TextureImage{}).ok());
}

} // namespace
