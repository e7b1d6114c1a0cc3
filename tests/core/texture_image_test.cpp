// TextureImage: Vulkan's mip chain sizes, mean preservation and gamma-correct minification of the CPU mip
// generator (note §6.2.2, §5.8), loading of 1-4 channel files written here with OpenImageIO, and one-line
// errors for bad files. Expected values are computed in this file (the exact sRGB curve is written out
// here, not taken from the code under test).
#include "core/texture_image.h"
#include "support/paths.h"

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using rtr::MipFilter;
using rtr::TexelFormat;
using rtr::TextureImage;

namespace {

// IEC 61966-2-1, written out independently of core/image_convert.
double decodeSrgb(double e) {
  return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}
double encodeSrgb(double l) {
  return l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = rtr::test::testOutputDir() / "core-texture-image" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TextureImage makeRgba8(int w, int h, TexelFormat f, const std::vector<uint8_t>& bytes) {
  TextureImage t;
  t.width = w;
  t.height = h;
  t.format = f;
  t.levels.push_back({w, h, bytes});
  return t;
}

std::vector<uint8_t> noise(size_t n, uint32_t seed) {
  std::vector<uint8_t> v(n);
  for (auto& b : v) {
    seed = seed * 1664525u + 1013904223u;
    b = uint8_t(seed >> 24);
  }
  return v;
}

// Mean of channel c of an 8-bit level, in linear light when srgb (alpha is always linear).
double meanLinear(const rtr::MipLevel& l, int c, bool srgb) {
  double sum = 0;
  const size_t n = size_t(l.width) * size_t(l.height);
  for (size_t p = 0; p < n; ++p) {
    const double v = l.bytes[p * 4 + size_t(c)] / 255.0;
    sum += (srgb && c != 3) ? decodeSrgb(v) : v;
  }
  return sum / double(n);
}

// Writes a w x h 8-bit file with `channels` channels; pixel p, channel c holds (p*40 + c*60 + 10) & 255.
void writeOiio(const fs::path& file, int w, int h, int channels,
               OIIO::TypeDesc type = OIIO::TypeDesc::UINT8) {
  auto out = OIIO::ImageOutput::create(file.string());
  ASSERT_TRUE(out) << OIIO::geterror();
  OIIO::ImageSpec spec(w, h, channels, type);
  if (channels == 2 || channels == 4) spec.alpha_channel = channels - 1;
  spec.attribute("oiio:UnassociatedAlpha", 1);
  ASSERT_TRUE(out->open(file.string(), spec)) << out->geterror();
  std::vector<float> values(size_t(w) * size_t(h) * size_t(channels));
  for (size_t i = 0; i < values.size(); ++i) {
    const size_t p = i / size_t(channels), c = i % size_t(channels);
    values[i] = float((p * 40 + c * 60 + 10) & 255) / 255.0f;
  }
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data())) << out->geterror();
  ASSERT_TRUE(out->close());
}

uint8_t expectedByte(size_t p, size_t c) {
  return uint8_t((p * 40 + c * 60 + 10) & 255);
}

void expectOneLineNaming(const rtr::Error& e, const fs::path& file) {
  EXPECT_EQ(e.message.find('\n'), std::string::npos) << e.message;
  EXPECT_EQ(e.message.rfind(file.string() + ": ", 0), 0u) << e.message;
}

} // namespace

// ---------------------------------------------------------------------------------------------------
// Mip chain sizes: floor halving down to 1x1 (Vulkan spec, "Image Mip Level Sizing").

TEST(TextureMips, LevelCountsFollowVulkan) {
  EXPECT_EQ(rtr::mipLevelCount(1, 1), 1);
  EXPECT_EQ(rtr::mipLevelCount(13, 7), 4); // 13x7, 6x3, 3x1, 1x1
  EXPECT_EQ(rtr::mipLevelCount(16, 16), 5);
  EXPECT_EQ(rtr::mipLevelCount(17, 3), 5);
  EXPECT_EQ(rtr::mipLevelCount(256, 1), 9);
  EXPECT_EQ(rtr::mipLevelCount(1, 5), 3);
  EXPECT_EQ(rtr::mipLevelCount(0, 5), 0);
}

TEST(TextureMips, GeneratedLevelSizesFor13x7) {
  TextureImage t = makeRgba8(13, 7, TexelFormat::RGBA8_UNORM, noise(13 * 7 * 4, 1));
  ASSERT_TRUE(rtr::generateMipsCpu(t, MipFilter::Box).ok());
  const int expected[][2] = {{13, 7}, {6, 3}, {3, 1}, {1, 1}};
  ASSERT_EQ(t.levels.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(t.levels[i].width, expected[i][0]) << "level " << i;
    EXPECT_EQ(t.levels[i].height, expected[i][1]) << "level " << i;
    EXPECT_EQ(t.levels[i].bytes.size(), size_t(expected[i][0] * expected[i][1] * 4)) << "level " << i;
  }
}

TEST(TextureMips, GeneratedLevelSizesForOtherShapes) {
  const int shapes[][2] = {{1, 5}, {64, 1}, {5, 5}, {32, 16}};
  for (const auto& s : shapes) {
    TextureImage t = makeRgba8(s[0], s[1], TexelFormat::RGBA8_SRGB, noise(size_t(s[0] * s[1] * 4), 2));
    ASSERT_TRUE(rtr::generateMipsCpu(t, MipFilter::Triangle).ok());
    ASSERT_EQ(int(t.levels.size()), rtr::mipLevelCount(s[0], s[1]));
    for (size_t i = 0; i < t.levels.size(); ++i) {
      EXPECT_EQ(t.levels[i].width, std::max(1, s[0] >> i));
      EXPECT_EQ(t.levels[i].height, std::max(1, s[1] >> i));
    }
    EXPECT_EQ(t.levels.back().width * t.levels.back().height, 1);
  }
}

TEST(TextureMips, Level0IsKeptByteForByte) {
  const std::vector<uint8_t> bytes = noise(8 * 8 * 4, 3);
  TextureImage t = makeRgba8(8, 8, TexelFormat::RGBA8_SRGB, bytes);
  ASSERT_TRUE(rtr::generateMipsCpu(t, MipFilter::Lanczos3).ok());
  EXPECT_EQ(t.levels[0].bytes, bytes);
}

// Box filter, linear light: each level's mean equals the level above's within 1/255 (issue 5).
TEST(TextureMips, BoxKeepsTheMeanInLinearLight) {
  for (TexelFormat f : {TexelFormat::RGBA8_SRGB, TexelFormat::RGBA8_UNORM}) {
    const bool srgb = f == TexelFormat::RGBA8_SRGB;
    const int shapes[][2] = {{64, 32}, {13, 7}, {17, 9}};
    for (const auto& s : shapes) {
      TextureImage t = makeRgba8(s[0], s[1], f, noise(size_t(s[0] * s[1] * 4), 4));
      ASSERT_TRUE(rtr::generateMipsCpu(t, MipFilter::Box).ok());
      for (size_t i = 1; i < t.levels.size(); ++i)
        for (int c = 0; c < 4; ++c)
          EXPECT_NEAR(meanLinear(t.levels[i], c, srgb), meanLinear(t.levels[i - 1], c, srgb), 1.0 / 255)
              << s[0] << "x" << s[1] << " level " << i << " channel " << c << (srgb ? " srgb" : " unorm");
    }
  }
}

// A 1-texel black/white checker is 50 % coverage: in linear light that is 0.5, whose sRGB byte is
// round(255 * encode(0.5)) = 188 (187.5 before rounding); averaging the encoded bytes would give 128.
TEST(TextureMips, SrgbCheckerMinifiesToSrgbOfLinearHalf) {
  const double exact = 255.0 * encodeSrgb(0.5);
  ASSERT_NEAR(exact, 187.5, 0.1);
  std::vector<uint8_t> bytes(16 * 16 * 4);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      for (int c = 0; c < 4; ++c) bytes[size_t((y * 16 + x) * 4 + c)] = (c == 3 || (x + y) % 2) ? 255 : 0;
  TextureImage t = makeRgba8(16, 16, TexelFormat::RGBA8_SRGB, bytes);
  ASSERT_TRUE(rtr::generateMipsCpu(t, MipFilter::Box).ok());
  for (size_t i = 1; i < t.levels.size(); ++i)
    for (size_t k = 0; k < t.levels[i].bytes.size(); ++k) {
      const int v = t.levels[i].bytes[k];
      if (k % 4 == 3)
        EXPECT_EQ(v, 255);
      else
        EXPECT_NEAR(v, exact, 1.0) << "level " << i << " byte " << k; // 187 or 188, never 128
    }
  // The same bytes declared UNORM (data, not colour) average to 127.5: a different, also correct answer.
  TextureImage u = makeRgba8(16, 16, TexelFormat::RGBA8_UNORM, bytes);
  ASSERT_TRUE(rtr::generateMipsCpu(u, MipFilter::Box).ok());
  EXPECT_NEAR(u.levels[1].bytes[0], 127.5, 0.5);
}

// Every filter is normalised: a constant texture stays constant, every level, every format.
TEST(TextureMips, ConstantStaysConstantWithEveryFilter) {
  for (MipFilter filter : {MipFilter::Box, MipFilter::Triangle, MipFilter::Lanczos3, MipFilter::Kaiser}) {
    std::vector<uint8_t> bytes(13 * 7 * 4);
    for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = uint8_t(40 + 50 * (i % 4));
    TextureImage t = makeRgba8(13, 7, TexelFormat::RGBA8_SRGB, bytes);
    ASSERT_TRUE(rtr::generateMipsCpu(t, filter).ok());
    for (size_t i = 1; i < t.levels.size(); ++i)
      for (size_t k = 0; k < t.levels[i].bytes.size(); ++k)
        EXPECT_NEAR(t.levels[i].bytes[k], bytes[k % 4], 1) << "filter " << int(filter) << " level " << i;
  }
}

TEST(TextureMips, FloatFormatsKeepTheMean) {
  const int w = 32, h = 32;
  std::vector<float> values(w * h * 4);
  for (size_t i = 0; i < values.size(); ++i) values[i] = float(i % 97) / 10.0f; // HDR values up to 9.6
  std::vector<uint8_t> bytes(values.size() * 4);
  std::memcpy(bytes.data(), values.data(), bytes.size());
  TextureImage t = makeRgba8(w, h, TexelFormat::RGBA32_SFLOAT, bytes);
  ASSERT_TRUE(rtr::generateMipsCpu(t, MipFilter::Box).ok());
  ASSERT_EQ(t.levels.size(), 6u);
  double mean0 = 0;
  for (float v : values) mean0 += v;
  mean0 /= double(values.size());
  const rtr::MipLevel& last = t.levels.back();
  ASSERT_EQ(last.bytes.size(), 16u);
  float texel[4];
  std::memcpy(texel, last.bytes.data(), 16);
  EXPECT_NEAR((texel[0] + texel[1] + texel[2] + texel[3]) / 4.0, mean0, 1e-3);
}

TEST(TextureMips, RejectsMissingOrInconsistentLevel0) {
  TextureImage empty;
  EXPECT_FALSE(rtr::generateMipsCpu(empty, MipFilter::Box).ok());
  TextureImage wrong = makeRgba8(4, 4, TexelFormat::RGBA8_UNORM, std::vector<uint8_t>(10));
  auto r = rtr::generateMipsCpu(wrong, MipFilter::Box);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(wrong.levels.size(), 1u); // unchanged
}

// ---------------------------------------------------------------------------------------------------
// Loading.

TEST(TextureLoad, OneToFourChannelPngsExpandToRgba) {
  const fs::path dir = freshDir("channels");
  for (int channels = 1; channels <= 4; ++channels) {
    const fs::path file = dir / ("c" + std::to_string(channels) + ".png");
    writeOiio(file, 5, 3, channels);
    auto t = rtr::loadTexture(file, rtr::ColorSpace::Srgb);
    ASSERT_TRUE(t.ok()) << t.error().message;
    EXPECT_EQ(t->format, TexelFormat::RGBA8_SRGB);
    ASSERT_EQ(t->levels.size(), 1u);
    ASSERT_EQ(t->levels[0].bytes.size(), 5u * 3u * 4u);
    for (size_t p = 0; p < 15; ++p) {
      const uint8_t* px = &t->levels[0].bytes[p * 4];
      const bool grey = channels <= 2;
      const bool alpha = channels == 2 || channels == 4;
      EXPECT_EQ(px[0], expectedByte(p, 0)) << channels << " channels, pixel " << p;
      EXPECT_EQ(px[1], expectedByte(p, grey ? 0 : 1)) << channels << " channels, pixel " << p;
      EXPECT_EQ(px[2], expectedByte(p, grey ? 0 : 2)) << channels << " channels, pixel " << p;
      EXPECT_EQ(px[3], alpha ? expectedByte(p, size_t(channels - 1)) : 255) << channels << " channels";
    }
  }
}

TEST(TextureLoad, DeclaredColorSpacePicksTheFormatNotTheBytes) {
  const fs::path file = freshDir("colorspace") / "data.png";
  writeOiio(file, 4, 4, 3);
  auto srgb = rtr::loadTexture(file, rtr::ColorSpace::Srgb);
  auto linear = rtr::loadTexture(file, rtr::ColorSpace::Linear);
  ASSERT_TRUE(srgb.ok() && linear.ok());
  EXPECT_EQ(srgb->format, TexelFormat::RGBA8_SRGB);
  EXPECT_EQ(linear->format, TexelFormat::RGBA8_UNORM);
  EXPECT_EQ(srgb->levels[0].bytes, linear->levels[0].bytes);
}

TEST(TextureLoad, TgaAndFloatFiles) {
  const fs::path dir = freshDir("formats");
  writeOiio(dir / "rgb.tga", 6, 2, 3);
  auto tga = rtr::loadTexture(dir / "rgb.tga", rtr::ColorSpace::Linear);
  ASSERT_TRUE(tga.ok()) << tga.error().message;
  EXPECT_EQ(tga->format, TexelFormat::RGBA8_UNORM);
  EXPECT_EQ(tga->levels[0].bytes[4 * 5 + 2], expectedByte(5, 2));

  writeOiio(dir / "grey.exr", 3, 3, 1, OIIO::TypeDesc::FLOAT);
  auto exr = rtr::loadTexture(dir / "grey.exr", rtr::ColorSpace::Srgb); // float files are linear anyway
  ASSERT_TRUE(exr.ok()) << exr.error().message;
  EXPECT_EQ(exr->format, TexelFormat::RGBA32_SFLOAT);
  ASSERT_EQ(exr->levels[0].bytes.size(), 9u * 16u);
  float px[4];
  std::memcpy(px, &exr->levels[0].bytes[16 * 4], 16);
  const float v = expectedByte(4, 0) / 255.0f;
  EXPECT_FLOAT_EQ(px[0], v);
  EXPECT_FLOAT_EQ(px[1], v);
  EXPECT_FLOAT_EQ(px[2], v);
  EXPECT_FLOAT_EQ(px[3], 1.0f);

  writeOiio(dir / "rgb.hdr", 4, 2, 3, OIIO::TypeDesc::FLOAT);
  auto hdr = rtr::loadTexture(dir / "rgb.hdr", rtr::ColorSpace::Linear);
  ASSERT_TRUE(hdr.ok()) << hdr.error().message;
  EXPECT_EQ(hdr->format, TexelFormat::RGBA32_SFLOAT);
  std::memcpy(px, &hdr->levels[0].bytes[16 * 3], 16);
  EXPECT_NEAR(px[1], expectedByte(3, 1) / 255.0f, 0.01); // RGBE keeps ~8 bits of mantissa
  EXPECT_FLOAT_EQ(px[3], 1.0f);
}

TEST(TextureLoad, JpegLoadsAsEightBit) {
  const fs::path file = freshDir("jpeg") / "grey.jpg";
  writeOiio(file, 8, 8, 1);
  auto t = rtr::loadTexture(file, rtr::ColorSpace::Srgb);
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->format, TexelFormat::RGBA8_SRGB);
  const uint8_t* px = &t->levels[0].bytes[0];
  EXPECT_EQ(px[0], px[1]); // grey expanded
  EXPECT_EQ(px[0], px[2]);
  EXPECT_EQ(px[3], 255);
}

TEST(TextureLoad, BadFilesGiveOneLineNamingTheFile) {
  const fs::path dir = freshDir("bad");
  const fs::path missing = dir / "missing.png";
  auto a = rtr::loadTexture(missing, rtr::ColorSpace::Srgb);
  ASSERT_FALSE(a.ok());
  expectOneLineNaming(a.error(), missing);

  const fs::path text = dir / "text.png";
  std::ofstream(text) << "this is not a png\nsecond line\n";
  auto b = rtr::loadTexture(text, rtr::ColorSpace::Srgb);
  ASSERT_FALSE(b.ok());
  expectOneLineNaming(b.error(), text);

  // A real PNG of incompressible content, cut in half.
  const fs::path full = dir / "full.png";
  {
    auto out = OIIO::ImageOutput::create(full.string());
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(64, 64, 4, OIIO::TypeDesc::UINT8);
    ASSERT_TRUE(out->open(full.string(), spec));
    const std::vector<uint8_t> px = noise(64 * 64 * 4, 9);
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
    ASSERT_TRUE(out->close());
  }
  const fs::path cut = dir / "truncated.png";
  {
    std::ifstream in(full, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 8000u);
    std::ofstream(cut, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size() / 2));
  }
  auto c = rtr::loadTexture(cut, rtr::ColorSpace::Srgb);
  ASSERT_FALSE(c.ok());
  expectOneLineNaming(c.error(), cut);

  auto big = rtr::loadTexture(full, rtr::ColorSpace::Srgb, /*maxDimension=*/32);
  ASSERT_FALSE(big.ok());
  expectOneLineNaming(big.error(), full);
  EXPECT_NE(big.error().message.find("32"), std::string::npos) << big.error().message;

  const fs::path five = dir / "five.tif";
  writeOiio(five, 2, 2, 5);
  auto d = rtr::loadTexture(five, rtr::ColorSpace::Linear);
  ASSERT_FALSE(d.ok());
  expectOneLineNaming(d.error(), five);
  EXPECT_NE(d.error().message.find("5 channels"), std::string::npos) << d.error().message;

  auto dirErr = rtr::loadTexture(dir, rtr::ColorSpace::Linear);
  ASSERT_FALSE(dirErr.ok());
  expectOneLineNaming(dirErr.error(), dir);
}

// ---------------------------------------------------------------------------------------------------
// Decoding from memory (glTF data: URIs and buffer views): the same texels as from the file, formats
// recognised from the bytes, one-line errors naming the display name.

namespace {

std::vector<uint8_t> fileBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

} // namespace

TEST(TextureMemory, PngJpegTgaAndExrDecodeToTheFileTexels) {
  const fs::path dir = freshDir("memory");
  struct Case {
    const char* file;
    int channels;
    OIIO::TypeDesc type;
    const char* displayName; // TGA has no signature: its display name's extension selects the reader
  };
  const Case cases[] = {{"a.png", 3, OIIO::TypeDesc::UINT8, "image 0"},
                        {"b.jpg", 1, OIIO::TypeDesc::UINT8, "image 1"},
                        {"c.tga", 4, OIIO::TypeDesc::UINT8, "textures/c.tga"},
                        {"d.exr", 2, OIIO::TypeDesc::HALF, "image 3"}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const fs::path file = dir / c.file;
    writeOiio(file, 5, 3, c.channels, c.type);
    const std::vector<uint8_t> bytes = fileBytes(file);
    ASSERT_FALSE(bytes.empty());
    auto fromFile = rtr::loadTexture(file, rtr::ColorSpace::Srgb);
    auto fromMemory =
        rtr::loadTextureFromMemory(bytes.data(), bytes.size(), c.displayName, rtr::ColorSpace::Srgb);
    ASSERT_TRUE(fromFile.ok()) << fromFile.error().message;
    ASSERT_TRUE(fromMemory.ok()) << fromMemory.error().message;
    EXPECT_EQ(fromMemory->width, 5);
    EXPECT_EQ(fromMemory->height, 3);
    EXPECT_EQ(fromMemory->format, fromFile->format);
    ASSERT_EQ(fromMemory->levels.size(), 1u);
    EXPECT_EQ(fromMemory->levels[0].bytes, fromFile->levels[0].bytes);
  }
  // The expansion rules hold for memory too: the PNG's pixel 2, green = (2*40 + 60 + 10) = 150.
  const std::vector<uint8_t> png = fileBytes(dir / "a.png");
  auto t = rtr::loadTextureFromMemory(png.data(), png.size(), "x", rtr::ColorSpace::Linear);
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->format, TexelFormat::RGBA8_UNORM);
  EXPECT_EQ(t->levels[0].bytes[2 * 4 + 1], expectedByte(2, 1));
  EXPECT_EQ(t->levels[0].bytes[2 * 4 + 3], 255); // no alpha in the file: 1
}

TEST(TextureMemory, BadBytesGiveOneLineNamingTheDisplayName) {
  const fs::path dir = freshDir("memory-bad");
  const std::string name = "scene.gltf: $.images[2]";
  auto expectError = [&](const std::vector<uint8_t>& bytes, const std::string& why) {
    SCOPED_TRACE(why);
    auto r = rtr::loadTextureFromMemory(bytes.data(), bytes.size(), name, rtr::ColorSpace::Srgb);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << r.error().message;
    EXPECT_EQ(r.error().message.rfind(name + ": cannot load texture: ", 0), 0u) << r.error().message;
  };
  expectError({}, "empty");
  const std::string text = "not an image\nat all\n";
  expectError(std::vector<uint8_t>(text.begin(), text.end()), "text");
  {
    auto out = OIIO::ImageOutput::create((dir / "full.png").string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open((dir / "full.png").string(), OIIO::ImageSpec(64, 64, 4, OIIO::TypeDesc::UINT8)));
    const std::vector<uint8_t> px = noise(64 * 64 * 4, 5);
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
    ASSERT_TRUE(out->close());
  }
  std::vector<uint8_t> png = fileBytes(dir / "full.png");
  ASSERT_GT(png.size(), 8000u);
  auto big = rtr::loadTextureFromMemory(png.data(), png.size(), name, rtr::ColorSpace::Srgb, 32);
  ASSERT_FALSE(big.ok());
  EXPECT_NE(big.error().message.find("exceeds the maximum texture size 32"), std::string::npos)
      << big.error().message;
  png.resize(png.size() / 2);
  expectError(png, "truncated");
  png.resize(40); // the signature and part of the header only
  expectError(png, "header only");
}

// ---------------------------------------------------------------------------------------------------
// Layers (cube faces, array layers): each layer is filtered on its own.

TEST(TextureMips, EachLayerIsFilteredOnItsOwn) {
  const int w = 12, h = 6, layers = 3;
  const size_t layerBytes = size_t(w) * h * 4;
  std::vector<uint8_t> all;
  std::vector<TextureImage> single;
  for (int l = 0; l < layers; ++l) {
    const std::vector<uint8_t> bytes = noise(layerBytes, 100 + uint32_t(l));
    all.insert(all.end(), bytes.begin(), bytes.end());
    single.push_back(makeRgba8(w, h, TexelFormat::RGBA8_SRGB, bytes));
    ASSERT_TRUE(rtr::generateMipsCpu(single.back(), MipFilter::Box).ok());
  }
  TextureImage stacked = makeRgba8(w, h, TexelFormat::RGBA8_SRGB, all);
  stacked.layers = layers;
  ASSERT_TRUE(rtr::generateMipsCpu(stacked, MipFilter::Box).ok());
  ASSERT_EQ(stacked.levels.size(), 4u); // 12x6, 6x3, 3x1, 1x1
  for (size_t i = 0; i < stacked.levels.size(); ++i) {
    const rtr::MipLevel& level = stacked.levels[i];
    const size_t per = size_t(level.width) * level.height * 4;
    ASSERT_EQ(level.bytes.size(), per * layers) << "level " << i;
    for (int l = 0; l < layers; ++l) {
      const std::vector<uint8_t> part(level.bytes.begin() + std::ptrdiff_t(per * l),
                                      level.bytes.begin() + std::ptrdiff_t(per * (l + 1)));
      EXPECT_EQ(part, single[size_t(l)].levels[i].bytes) << "level " << i << ", layer " << l;
    }
  }
}

TEST(TextureMips, NeighbouringLayersDoNotBleed) {
  // Layer 0 black, layer 1 white: every level of each stays exactly 0 / 255 (no filter reaches across).
  const int n = 8;
  std::vector<uint8_t> bytes(size_t(n) * n * 4 * 2, 255);
  std::fill(bytes.begin(), bytes.begin() + std::ptrdiff_t(n * n * 4), uint8_t(0));
  for (MipFilter f : {MipFilter::Box, MipFilter::Triangle, MipFilter::Lanczos3, MipFilter::Kaiser}) {
    TextureImage t = makeRgba8(n, n, TexelFormat::RGBA8_UNORM, bytes);
    t.layers = 2;
    ASSERT_TRUE(rtr::generateMipsCpu(t, f).ok());
    for (size_t i = 1; i < t.levels.size(); ++i) {
      const size_t per = t.levels[i].bytes.size() / 2;
      for (size_t k = 0; k < per; ++k) {
        ASSERT_EQ(t.levels[i].bytes[k], 0) << "filter " << int(f) << " level " << i;
        ASSERT_EQ(t.levels[i].bytes[per + k], 255) << "filter " << int(f) << " level " << i;
      }
    }
  }
  TextureImage wrong = makeRgba8(n, n, TexelFormat::RGBA8_UNORM, bytes);
  wrong.layers = 3; // bytes for 2 layers only
  EXPECT_FALSE(rtr::generateMipsCpu(wrong, MipFilter::Box).ok());
  EXPECT_EQ(wrong.levels.size(), 1u);
}
