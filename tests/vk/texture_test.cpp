// vk::uploadTexture / readbackTexture on lavapipe, zero validation messages (fixture, sync validation on):
// - round trip: every level and layer reads back byte-identical, for each texel format, NPOT sizes, a 2D
//   array and a cube map with distinct faces;
// - GPU mip chain (vkCmdBlitImage, linear filter): Vulkan's level count and sizes; each blit step against
//   generateMipsCpu(Box) of the same source level and against the spec's blit (a bilinear sample at the
//   destination texel centre, clamp-to-edge, in linear light for sRGB), both computed here:
//     * exact halvings (2n -> n, or 1 -> 1): Box and bilinear weights coincide, so |blit - Box| <= 1/255;
//     * odd sizes: the bilinear footprint (2 texels) differs from the area footprint (2 + 1/n texels). Both
//       are weighted means with weights summing to 1, so |bilinear - Box| <= (sum |w_bil - w_box|) / 2 *
//       (max - min of the source values under either footprint) =: T, computed per texel here; the test
//       asserts blit within [enc(Box - T), enc(Box + T)] widened by 1.5/255 (rounding of both sides).
//     The measured maxima are printed (and recorded as test properties).
// - an sRGB black/white checker minifies to the encoding of linear 0.5 (188), not 128;
// - bad input (too large, wrong level sizes or byte counts, bad cube) is one line, nothing created.
#include "vk/texture.h"
#include "support/vk_fixture.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/packing.hpp>
#include <gtest/gtest.h>
#include <iomanip>
#include <iostream>
#include <random>
#include <string>

namespace rtr::vk {
namespace {

using Texture_ = test::VkTest;

// --- test-side helpers ------------------------------------------------------------------------------

// The exact sRGB curves (IEC 61966-2-1), written here independently of the engine.
double srgbDecode(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double srgbEncode(double l) {
  l = std::clamp(l, 0.0, 1.0);
  return l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
}

// A level of `layers` layers with valid values of `format`: bytes for the 8-bit formats, finite floats in
// [-8, 8] for the float formats (so a byte compare is meaningful and no NaN payload is involved).
MipLevel randomLevel(int w, int h, int layers, TexelFormat format, std::mt19937& rng) {
  MipLevel l{w, h, {}};
  const size_t values = size_t(w) * size_t(h) * size_t(layers) * 4; // channels
  l.bytes.resize(values * size_t(texelBytes(format) / 4));
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_real_distribution<float> real(-8.0f, 8.0f);
  for (size_t i = 0; i < values; ++i) {
    if (format == TexelFormat::RGBA8_SRGB || format == TexelFormat::RGBA8_UNORM) {
      l.bytes[i] = uint8_t(byte(rng));
    } else if (format == TexelFormat::RGBA16_SFLOAT) {
      const uint16_t half = glm::packHalf1x16(real(rng));
      std::memcpy(&l.bytes[i * 2], &half, 2);
    } else {
      const float f = real(rng);
      std::memcpy(&l.bytes[i * 4], &f, 4);
    }
  }
  return l;
}

// A full (or `count`-level) chain of random levels: CPU-made levels, not filtered (the round trip must
// not care what the levels hold).
TextureImage randomImage(int w, int h, TexelFormat format, int layers = 1, int count = 0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  TextureImage im;
  im.width = w;
  im.height = h;
  im.format = format;
  im.layers = layers;
  if (count == 0) count = mipLevelCount(w, h);
  for (int i = 0; i < count; ++i)
    im.levels.push_back(randomLevel(mipSize(w, i), mipSize(h, i), layers, format, rng));
  return im;
}

void expectRoundTrip(const Context& ctx, const TextureImage& im, const std::string& what) {
  SCOPED_TRACE(what);
  auto t = uploadTexture(ctx, im, {false, what});
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_EQ(t->levels(), im.levels.size());
  EXPECT_EQ(t->layers(), uint32_t(im.layers));
  EXPECT_EQ(t->cube(), im.cube);
  EXPECT_EQ(t->format(), vkFormat(im.format));
  auto back = readbackTexture(ctx, *t);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->width, im.width);
  EXPECT_EQ(back->height, im.height);
  EXPECT_EQ(back->layers, im.layers);
  ASSERT_EQ(back->levels.size(), im.levels.size());
  for (size_t i = 0; i < im.levels.size(); ++i) {
    EXPECT_EQ(back->levels[i].width, im.levels[i].width) << "level " << i;
    EXPECT_EQ(back->levels[i].height, im.levels[i].height) << "level " << i;
    EXPECT_TRUE(back->levels[i].bytes == im.levels[i].bytes) << "level " << i << " differs";
  }
}

// --- round trips ----------------------------------------------------------------------------------------

TEST_F(Texture_, FormatsMapToTheirVulkanFormats) {
  EXPECT_EQ(vkFormat(TexelFormat::RGBA8_SRGB), VK_FORMAT_R8G8B8A8_SRGB);
  EXPECT_EQ(vkFormat(TexelFormat::RGBA8_UNORM), VK_FORMAT_R8G8B8A8_UNORM);
  EXPECT_EQ(vkFormat(TexelFormat::RGBA16_SFLOAT), VK_FORMAT_R16G16B16A16_SFLOAT);
  EXPECT_EQ(vkFormat(TexelFormat::RGBA32_SFLOAT), VK_FORMAT_R32G32B32A32_SFLOAT);
}

TEST_F(Texture_, RoundTripIsByteIdenticalForEveryFormatAndNpotSize) {
  const TexelFormat formats[] = {TexelFormat::RGBA8_SRGB, TexelFormat::RGBA8_UNORM,
                                 TexelFormat::RGBA16_SFLOAT, TexelFormat::RGBA32_SFLOAT};
  const std::pair<int, int> sizes[] = {{37, 19}, {1, 1}, {5, 64}};
  unsigned seed = 1;
  for (TexelFormat f : formats)
    for (auto [w, h] : sizes)
      expectRoundTrip(ctx(), randomImage(w, h, f, 1, 0, seed++),
                      "format " + std::to_string(int(f)) + " " + std::to_string(w) + "x" + std::to_string(h));
}

TEST_F(Texture_, RoundTripOfCpuFilteredChainAndPartialChain) {
  TextureImage im = randomImage(37, 19, TexelFormat::RGBA8_SRGB, 1, 1, 7);
  ASSERT_TRUE(generateMipsCpu(im, MipFilter::Box).ok());
  ASSERT_EQ(im.levels.size(), 6u); // 37x19 18x9 9x4 4x2 2x1 1x1
  expectRoundTrip(ctx(), im, "box chain 37x19");
  expectRoundTrip(ctx(), randomImage(37, 19, TexelFormat::RGBA8_UNORM, 1, 2, 8), "two of six levels");
}

TEST_F(Texture_, RoundTripOf2DArrayWithThreeLayers) {
  TextureImage im = randomImage(16, 9, TexelFormat::RGBA8_UNORM, 3, 0, 11);
  expectRoundTrip(ctx(), im, "2D array 16x9x3");
  // The layers really are distinct (a copy that repeated layer 0 would fail the round trip above).
  const auto& b = im.levels[0].bytes;
  const size_t layerBytes = b.size() / 3;
  EXPECT_FALSE(
      std::equal(b.begin(), b.begin() + std::ptrdiff_t(layerBytes), b.begin() + std::ptrdiff_t(layerBytes)));
}

TEST_F(Texture_, RoundTripOfCubeMapWithDistinctFaces) {
  // Each face: its own constant colour in the top-left texel of every level, random elsewhere.
  TextureImage im = randomImage(8, 8, TexelFormat::RGBA8_SRGB, 6, 0, 13);
  im.cube = true;
  for (auto& l : im.levels)
    for (int face = 0; face < 6; ++face) {
      uint8_t* t = &l.bytes[size_t(face) * size_t(l.width) * size_t(l.height) * 4];
      t[0] = uint8_t(40 * face), t[1] = uint8_t(255 - 40 * face), t[2] = uint8_t(face), t[3] = 255;
    }
  expectRoundTrip(ctx(), im, "cube 8x8");
  auto t = uploadTexture(ctx(), im, {false, "cube"});
  ASSERT_TRUE(t);
  auto back = readbackTexture(ctx(), *t);
  ASSERT_TRUE(back);
  for (int face = 0; face < 6; ++face) // faces come back in their layer order
    EXPECT_EQ(back->levels[0].bytes[size_t(face) * 64 * 4], uint8_t(40 * face)) << "face " << face;
}

// --- GPU mip chain -------------------------------------------------------------------------------------

// "Random-ish": a smooth pattern plus noise, 8-bit. Alpha varies too (the blit filters it linearly).
TextureImage patternImage(int w, int h, TexelFormat format, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> noise(-40, 40);
  TextureImage im;
  im.width = w;
  im.height = h;
  im.format = format;
  MipLevel l{w, h, std::vector<uint8_t>(size_t(w) * size_t(h) * 4)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) {
        const double smooth = 128 + 80 * std::sin(0.3 * x + 1.1 * c) * std::cos(0.23 * y + 0.7 * c);
        l.bytes[(size_t(y) * w + x) * 4 + c] =
            uint8_t(std::clamp(int(std::lround(smooth)) + noise(rng), 0, 255));
      }
  im.levels.push_back(std::move(l));
  return im;
}

struct Weights1D {
  int first = 0;
  std::vector<double> w;
};
// The exact area footprint of destination texel d (what Box averages).
Weights1D boxWeights(int src, int dst, int d) {
  const double s = double(src) / dst, lo = d * s, hi = (d + 1) * s;
  Weights1D out;
  out.first = int(std::floor(lo));
  for (int i = out.first; i < src && i < hi; ++i)
    out.w.push_back((std::min(hi, i + 1.0) - std::max(lo, double(i))) / s);
  return out;
}
// The spec's blit with VK_FILTER_LINEAR: sample at the destination texel centre mapped to the source,
// u = (d + 0.5) * src/dst, linear weights around u - 0.5, clamp-to-edge.
Weights1D bilinearWeights(int src, int dst, int d) {
  const double u = (d + 0.5) * double(src) / dst - 0.5;
  const int i0 = int(std::floor(u));
  const double a = u - i0;
  Weights1D out;
  out.first = std::clamp(i0, 0, src - 1);
  const int last = std::clamp(i0 + 1, 0, src - 1);
  out.w.assign(size_t(last - out.first + 1), 0.0);
  out.w[size_t(std::clamp(i0, 0, src - 1) - out.first)] += 1 - a;
  out.w[size_t(last - out.first)] += a;
  return out;
}
double weightAt(const Weights1D& w, int i) {
  const int k = i - w.first;
  return k >= 0 && k < int(w.w.size()) ? w.w[size_t(k)] : 0.0;
}

struct StepStats {
  int maxBoxDiffExact = 0; // |blit - Box| in bytes, exact-halving steps
  int maxBoxDiffOdd = 0;   // the same, steps with an odd side
  double maxSpecDiff = 0;  // |blit - spec bilinear| in bytes, all steps
  double maxBoundOdd = 0;  // the largest bound T used (bytes, encoded), odd steps
  int violations = 0;
};

// One blit step (src level -> gpu level) against Box and the spec's bilinear blit. `format` is 8-bit.
void checkStep(const MipLevel& src, const MipLevel& gpu, TexelFormat format, StepStats& st) {
  const bool srgb = format == TexelFormat::RGBA8_SRGB;
  auto dec = [&](int byte, int c) { return srgb && c != 3 ? srgbDecode(byte / 255.0) : byte / 255.0; };
  auto enc = [&](double v, int c) {
    return 255.0 * (srgb && c != 3 ? srgbEncode(v) : std::clamp(v, 0.0, 1.0));
  };
  TextureImage one;
  one.width = src.width;
  one.height = src.height;
  one.format = format;
  one.levels = {src};
  ASSERT_TRUE(generateMipsCpu(one, MipFilter::Box).ok());
  const MipLevel& box = one.levels[1];
  ASSERT_EQ(box.width, gpu.width);
  ASSERT_EQ(box.height, gpu.height);
  const bool exact =
      (src.width == 2 * gpu.width || src.width == 1) && (src.height == 2 * gpu.height || src.height == 1);
  for (int y = 0; y < gpu.height; ++y)
    for (int x = 0; x < gpu.width; ++x) {
      const Weights1D bx = boxWeights(src.width, gpu.width, x), by = boxWeights(src.height, gpu.height, y);
      const Weights1D lx = bilinearWeights(src.width, gpu.width, x),
                      ly = bilinearWeights(src.height, gpu.height, y);
      const int x0 = std::min(bx.first, lx.first),
                x1 = std::max(bx.first + int(bx.w.size()), lx.first + int(lx.w.size()));
      const int y0 = std::min(by.first, ly.first),
                y1 = std::max(by.first + int(by.w.size()), ly.first + int(ly.w.size()));
      for (int c = 0; c < 4; ++c) {
        double spec = 0, tv = 0, lo = 1e9, hi = -1e9;
        for (int j = y0; j < y1; ++j)
          for (int i = x0; i < x1; ++i) {
            const double v = dec(src.bytes[(size_t(j) * src.width + i) * 4 + c], c);
            const double wl = weightAt(lx, i) * weightAt(ly, j), wb = weightAt(bx, i) * weightAt(by, j);
            spec += wl * v;
            tv += std::abs(wl - wb);
            if (wl > 0 || wb > 0) lo = std::min(lo, v), hi = std::max(hi, v);
          }
        const size_t at = (size_t(y) * gpu.width + x) * 4 + c;
        const int g = gpu.bytes[at], b = box.bytes[at];
        st.maxSpecDiff = std::max(st.maxSpecDiff, std::abs(g - enc(spec, c)));
        const double t = tv / 2 * (hi - lo), bLin = dec(b, c);
        const double allowLo = enc(bLin - t, c) - 1.5, allowHi = enc(bLin + t, c) + 1.5;
        if (g < allowLo || g > allowHi) ++st.violations;
        if (exact) {
          st.maxBoxDiffExact = std::max(st.maxBoxDiffExact, std::abs(g - b));
        } else {
          st.maxBoxDiffOdd = std::max(st.maxBoxDiffOdd, std::abs(g - b));
          st.maxBoundOdd = std::max(st.maxBoundOdd, std::max(allowHi - b, b - allowLo) - 1.5);
        }
      }
    }
}

void checkGpuChain(const Context& ctx, int w, int h, TexelFormat format, unsigned seed) {
  const std::string what = std::string(format == TexelFormat::RGBA8_SRGB ? "srgb " : "unorm ") +
                           std::to_string(w) + "x" + std::to_string(h);
  SCOPED_TRACE(what);
  const TextureImage im = patternImage(w, h, format, seed);
  auto t = uploadTexture(ctx, im, {true, what});
  ASSERT_TRUE(t) << t.error().message;
  ASSERT_EQ(t->levels(), uint32_t(mipLevelCount(w, h)));
  auto back = readbackTexture(ctx, *t);
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back->levels.size(), size_t(mipLevelCount(w, h)));
  for (size_t i = 0; i < back->levels.size(); ++i) { // the Vulkan floor rule, down to 1x1
    EXPECT_EQ(back->levels[i].width, std::max(1, w >> i)) << "level " << i;
    EXPECT_EQ(back->levels[i].height, std::max(1, h >> i)) << "level " << i;
  }
  EXPECT_EQ(back->levels.back().width * back->levels.back().height, 1);
  EXPECT_TRUE(back->levels[0].bytes == im.levels[0].bytes) << "level 0 is uploaded unchanged";

  StepStats st;
  for (size_t i = 1; i < back->levels.size(); ++i)
    checkStep(back->levels[i - 1], back->levels[i], format, st);
  // Whole chain against generateMipsCpu(Box) of level 0 (the CPU chain keeps unrounded floats between
  // levels, the blit rounds every level, so only level 1 shares its source exactly).
  TextureImage cpu = im;
  ASSERT_TRUE(generateMipsCpu(cpu, MipFilter::Box).ok());
  std::string chain;
  int level1Diff = 0;
  for (size_t i = 1; i < back->levels.size(); ++i) {
    int m = 0;
    for (size_t k = 0; k < cpu.levels[i].bytes.size(); ++k)
      m = std::max(m, std::abs(int(back->levels[i].bytes[k]) - int(cpu.levels[i].bytes[k])));
    if (i == 1) level1Diff = m;
    chain += (i > 1 ? " " : "") + std::to_string(m);
  }
  std::cout << std::setprecision(4) << "[ measured ] " << what << ": per step |blit-Box| exact halving "
            << st.maxBoxDiffExact << "/255, odd " << st.maxBoxDiffOdd << "/255 (largest bound T "
            << st.maxBoundOdd << "/255); |blit-spec bilinear| " << st.maxSpecDiff
            << "/255; whole chain vs generateMipsCpu(Box) per level: " << chain << " (/255)\n";
  ::testing::Test::RecordProperty(what + " exact", st.maxBoxDiffExact);
  ::testing::Test::RecordProperty(what + " odd", st.maxBoxDiffOdd);
  EXPECT_LE(st.maxBoxDiffExact, 1) << "exact 2x2 halving must match Box within 1/255";
  // lavapipe's 8-bit blit is not correctly rounded (its filter weights are fixed point): up to one step
  // off the exact value, never more (1e-9: the double arithmetic of the expectation).
  EXPECT_LE(st.maxSpecDiff, 1.0 + 1e-9) << "the blit must be the spec's bilinear sample within 1/255";
  EXPECT_EQ(st.violations, 0) << "blit outside the footprint bound around Box";
  const bool firstExact = w % 2 == 0 && h % 2 == 0;
  if (firstExact) {
    EXPECT_LE(level1Diff, 1);
  }
}

TEST_F(Texture_, GpuMipsUnormMatchBoxWithinStatedBounds) {
  checkGpuChain(ctx(), 64, 48, TexelFormat::RGBA8_UNORM, 21);
  checkGpuChain(ctx(), 37, 19, TexelFormat::RGBA8_UNORM, 22);
}

TEST_F(Texture_, GpuMipsSrgbMatchBoxWithinStatedBounds) {
  checkGpuChain(ctx(), 64, 48, TexelFormat::RGBA8_SRGB, 23);
  checkGpuChain(ctx(), 37, 19, TexelFormat::RGBA8_SRGB, 24);
}

TEST_F(Texture_, GpuMipsOfSrgbCheckerFilterInLinearLight) {
  // A 1-texel black/white checker: every 2x2 block averages to linear 0.5, whose sRGB encoding is
  // 255 * 0.7354 = 187.5 (-> 187 or 188); filtering the encoded bytes would give 127.5.
  TextureImage im;
  im.width = im.height = 64;
  im.format = TexelFormat::RGBA8_SRGB;
  MipLevel l{64, 64, std::vector<uint8_t>(64 * 64 * 4, 255)};
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      if ((x + y) % 2) std::fill_n(&l.bytes[(size_t(y) * 64 + x) * 4], 3, uint8_t(0));
  im.levels.push_back(l);
  auto t = uploadTexture(ctx(), im, {true, "checker"});
  ASSERT_TRUE(t) << t.error().message;
  auto back = readbackTexture(ctx(), *t);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->levels.size(), 7u);
  for (size_t i = 1; i < back->levels.size(); ++i) {
    int lo = 255, hi = 0;
    for (size_t k = 0; k < back->levels[i].bytes.size(); ++k) {
      if (k % 4 == 3) {
        EXPECT_EQ(back->levels[i].bytes[k], 255);
        continue;
      }
      lo = std::min(lo, int(back->levels[i].bytes[k]));
      hi = std::max(hi, int(back->levels[i].bytes[k]));
    }
    EXPECT_GE(lo, 187) << "level " << i;
    EXPECT_LE(hi, 189) << "level " << i;
    if (i == 1) std::cout << "[ measured ] checker level 1: " << lo << ".." << hi << "\n";
  }
}

TEST_F(Texture_, GpuMipsOfCubeAndArrayFilterEachLayerOnItsOwn) {
  // Constant faces: every level of face k must stay exactly face k's colour (no bleeding across layers).
  for (bool cube : {true, false}) {
    TextureImage im;
    im.width = im.height = 16;
    im.format = TexelFormat::RGBA8_UNORM;
    im.layers = cube ? 6 : 3;
    im.cube = cube;
    MipLevel l{16, 16, std::vector<uint8_t>(size_t(16 * 16 * 4 * im.layers))};
    for (int face = 0; face < im.layers; ++face)
      for (int k = 0; k < 16 * 16; ++k) {
        uint8_t* p = &l.bytes[(size_t(face) * 256 + size_t(k)) * 4];
        p[0] = uint8_t(30 + 40 * face), p[1] = uint8_t(200 - 30 * face), p[2] = uint8_t(7 * face), p[3] = 255;
      }
    im.levels.push_back(l);
    auto t = uploadTexture(ctx(), im, {true, cube ? "cube mips" : "array mips"});
    ASSERT_TRUE(t) << t.error().message;
    EXPECT_EQ(t->levels(), 5u);
    auto back = readbackTexture(ctx(), *t);
    ASSERT_TRUE(back);
    for (size_t i = 1; i < back->levels.size(); ++i) {
      const MipLevel& m = back->levels[i];
      const size_t faceTexels = size_t(m.width) * size_t(m.height);
      int wrong = 0;
      for (int face = 0; face < im.layers; ++face)
        for (size_t k = 0; k < faceTexels; ++k) {
          const uint8_t* p = &m.bytes[(size_t(face) * faceTexels + k) * 4];
          wrong += p[0] != uint8_t(30 + 40 * face) || p[1] != uint8_t(200 - 30 * face) ||
                   p[2] != uint8_t(7 * face);
        }
      EXPECT_EQ(wrong, 0) << (cube ? "cube" : "array") << " level " << i;
    }
  }
}

TEST_F(Texture_, EmptyTextureReadbackIsAnErrorNotACrash) {
  Texture empty;
  auto back = readbackTexture(ctx(), empty);
  ASSERT_FALSE(back.ok());
  EXPECT_NE(back.error().message.find("empty"), std::string::npos);
  auto t = uploadTexture(ctx(), randomImage(4, 4, TexelFormat::RGBA8_UNORM), {false, "moved"});
  ASSERT_TRUE(t);
  Texture moved = std::move(*t);
  EXPECT_NE(moved.image(), VK_NULL_HANDLE);
  EXPECT_FALSE(readbackTexture(ctx(), *t).ok()); // the moved-from owner holds nothing
  EXPECT_TRUE(readbackTexture(ctx(), moved).ok());
}

TEST_F(Texture_, GpuMipsOfOneTexelIsOneLevel) {
  auto t = uploadTexture(ctx(), randomImage(1, 1, TexelFormat::RGBA32_SFLOAT, 1, 1), {true, "1x1"});
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_EQ(t->levels(), 1u);
}

// --- bad input -------------------------------------------------------------------------------------------

std::string errorOf(const Context& ctx, const TextureImage& im, bool gpuMips = false) {
  auto t = uploadTexture(ctx, im, {gpuMips, "bad"});
  return t ? std::string() : t.error().message;
}

void expectOneLine(const std::string& message, const std::string& part) {
  EXPECT_FALSE(message.empty()) << "upload succeeded";
  EXPECT_EQ(message.rfind("texture 'bad': ", 0), 0u) << message;
  EXPECT_NE(message.find(part), std::string::npos) << "'" << message << "' lacks '" << part << "'";
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST_F(Texture_, TooLargeTextureIsOneLine) {
  ASSERT_EQ(ctx().properties().limits.maxImageDimension2D, 16384u) << "the message below assumes lavapipe";
  TextureImage im = randomImage(20000, 16, TexelFormat::RGBA8_UNORM, 1, 1);
  EXPECT_EQ(errorOf(ctx(), im), "texture 'bad': 20000x16 exceeds the device's maxImageDimension2D 16384");
  // Too many layers, and a cube over maxImageDimensionCube (no bytes needed: sizes are checked first).
  TextureImage layers = randomImage(1, 1, TexelFormat::RGBA8_UNORM, 1, 1);
  layers.layers = int(ctx().properties().limits.maxImageArrayLayers) + 1;
  expectOneLine(errorOf(ctx(), layers), "maxImageArrayLayers");
  TextureImage cube;
  cube.width = cube.height = int(ctx().properties().limits.maxImageDimensionCube) + 1;
  cube.layers = 6;
  cube.cube = true;
  expectOneLine(errorOf(ctx(), cube), "maxImageDimensionCube");
}

TEST_F(Texture_, MalformedImagesAreOneLine) {
  TextureImage good = randomImage(8, 4, TexelFormat::RGBA8_UNORM);
  TextureImage im = good;
  im.levels[1].bytes.pop_back();
  expectOneLine(errorOf(ctx(), im), "level 1 holds");
  im = good;
  im.levels[2].width = 3;
  expectOneLine(errorOf(ctx(), im), "level 2 is 3x1");
  im = good;
  im.levels.push_back(im.levels.back());
  expectOneLine(errorOf(ctx(), im), "at most 4");
  im = good;
  im.levels.clear();
  expectOneLine(errorOf(ctx(), im), "no levels");
  im = good;
  im.width = 0;
  expectOneLine(errorOf(ctx(), im), "0x4");
  im = good;
  im.cube = true;
  expectOneLine(errorOf(ctx(), im), "6 layers");
  TextureImage cube = randomImage(8, 4, TexelFormat::RGBA8_UNORM, 6);
  cube.cube = true;
  expectOneLine(errorOf(ctx(), cube), "square");
  // gpuMips uploads level 0 only: a wrong level 1 does not matter then, a wrong level 0 does.
  im = good;
  im.levels[1].bytes.clear();
  EXPECT_EQ(errorOf(ctx(), im, true), "");
  im.levels[0].bytes.resize(3);
  expectOneLine(errorOf(ctx(), im, true), "level 0 holds 3 bytes");
}

} // namespace
} // namespace rtr::vk
