// Image files: round trips, the stored encodings, channel expansion, and failure without residue.
#include "core/image_io.h"
#include "support/paths.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace fs = std::filesystem;
using rtr::Image;

namespace {

// A fresh, empty folder for one test.
fs::path freshDir(const std::string& name) {
  const fs::path dir = rtr::test::testOutputDir() / "core-image-io" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

Image patternU8(int w, int h) {
  Image im = Image::makeU8(w, h);
  for (size_t i = 0; i < im.u8.size(); ++i) im.u8[i] = uint8_t((i * 37 + i / 7) & 0xff);
  return im;
}

// Incompressible content, so a PNG of it is large enough to cut in half meaningfully.
Image noiseU8(int w, int h) {
  Image im = Image::makeU8(w, h);
  uint32_t state = 12345;
  for (auto& b : im.u8) {
    state = state * 1664525u + 1013904223u;
    b = uint8_t(state >> 24);
  }
  return im;
}

void writeBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

} // namespace

TEST(ImageIo, PngRoundTripKeepsEveryByte) {
  const fs::path file = freshDir("png") / "pattern.png";
  const Image src = patternU8(7, 5);
  ASSERT_TRUE(rtr::writeImage(file, src).ok());
  auto back = rtr::readImage(file);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->type, rtr::PixelType::U8);
  EXPECT_EQ(back->width, 7);
  EXPECT_EQ(back->height, 5);
  EXPECT_EQ(back->u8, src.u8); // includes alpha and row order (row 0 = top)
  EXPECT_EQ(listing(file.parent_path()), std::vector<std::string>{"pattern.png"}); // no temp left
}

TEST(ImageIo, ExrRoundTripKeepsFloatsExactly) {
  const fs::path file = freshDir("exr") / "hdr.exr";
  Image src = Image::makeF32(3, 2);
  const float values[] = {0.0f, 1.0f, -0.25f, 7.5f, 1e-6f, 0.333333f, 1234.5f, 0.5f};
  for (size_t i = 0; i < src.f32.size(); ++i) src.f32[i] = values[i % 8];
  ASSERT_TRUE(rtr::writeImage(file, src).ok());
  auto back = rtr::readImage(file);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->type, rtr::PixelType::F32);
  EXPECT_EQ(back->f32, src.f32);
}

TEST(ImageIo, FloatToPngIsSrgbEncoded) {
  const fs::path file = freshDir("encode") / "encoded.png";
  Image src = Image::makeF32(1, 1);
  src.f32 = {0.5f, 0.0f, 1.0f, 0.25f};
  ASSERT_TRUE(rtr::writeImage(file, src).ok());
  auto back = rtr::readImage(file);
  ASSERT_TRUE(back.ok()) << back.error().message;
  // sRGB(0.5) = 1.055 * 0.5^(1/2.4) - 0.055 = 0.73536 -> 187.5 -> 188; alpha stays linear: 0.25 -> 64.
  EXPECT_EQ(back->u8, (std::vector<uint8_t>{188, 0, 255, 64}));
}

TEST(ImageIo, SrgbBytesToExrAreDecodedUnormBytesAreNot) {
  const fs::path dir = freshDir("decode");
  Image srgb = Image::makeU8(1, 1, true);
  srgb.u8 = {188, 0, 255, 128};
  Image unorm = srgb;
  unorm.srgb = false;
  ASSERT_TRUE(rtr::writeImage(dir / "srgb.exr", srgb).ok());
  ASSERT_TRUE(rtr::writeImage(dir / "unorm.exr", unorm).ok());
  auto a = rtr::readImage(dir / "srgb.exr");
  auto b = rtr::readImage(dir / "unorm.exr");
  ASSERT_TRUE(a.ok() && b.ok());
  // 188/255 = 0.73725 decodes to ((0.73725 + 0.055) / 1.055)^2.4 = 0.50289.
  EXPECT_NEAR(a->f32[0], 0.50289f, 1e-4);
  EXPECT_EQ(a->f32[1], 0.0f);
  EXPECT_EQ(a->f32[2], 1.0f);
  EXPECT_NEAR(a->f32[3], 128.0f / 255.0f, 1e-6); // alpha is never decoded
  EXPECT_NEAR(b->f32[0], 188.0f / 255.0f, 1e-6);
}

TEST(ImageIo, GreyAndRgbFilesBecomeRgba) {
  const fs::path dir = freshDir("channels");
  // Binary PGM/PPM written by hand, so the test does not depend on our writer.
  writeBytes(dir / "grey.pgm", std::string("P5\n2 1\n255\n") + char(10) + char(200));
  writeBytes(dir / "rgb.ppm", std::string("P6\n1 1\n255\n") + char(1) + char(2) + char(3));
  auto grey = rtr::readImage(dir / "grey.pgm");
  ASSERT_TRUE(grey.ok()) << grey.error().message;
  EXPECT_EQ(grey->u8, (std::vector<uint8_t>{10, 10, 10, 255, 200, 200, 200, 255}));
  auto rgb = rtr::readImage(dir / "rgb.ppm");
  ASSERT_TRUE(rgb.ok()) << rgb.error().message;
  EXPECT_EQ(rgb->u8, (std::vector<uint8_t>{1, 2, 3, 255}));
}

TEST(ImageIo, TruncatedAndBogusFilesGiveErrorsNamingThePath) {
  const fs::path dir = freshDir("broken");
  const Image big = noiseU8(64, 64);
  ASSERT_TRUE(rtr::writeImage(dir / "full.png", big).ok());
  std::ifstream in(dir / "full.png", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1000u);
  writeBytes(dir / "half.png", bytes.substr(0, bytes.size() / 2));
  writeBytes(dir / "header-only.png", bytes.substr(0, 40));
  writeBytes(dir / "text.png", "this is not an image\n");
  for (const char* name : {"half.png", "header-only.png", "text.png", "absent.png"}) {
    auto r = rtr::readImage(dir / name);
    ASSERT_FALSE(r.ok()) << name << " was read";
    EXPECT_EQ(r.error().message.rfind((dir / name).string() + ": cannot read: ", 0), 0u) << r.error().message;
    EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << "not one line: " << r.error().message;
  }
}

TEST(ImageIo, EveryWrittenFormatCutInHalfIsAnError) {
  const fs::path dir = freshDir("halves");
  for (const char* ext : {".png", ".exr", ".hdr", ".tif", ".jpg"}) {
    const fs::path full = dir / (std::string("full") + ext), half = dir / (std::string("half") + ext);
    ASSERT_TRUE(rtr::writeImage(full, noiseU8(64, 64)).ok()) << ext;
    std::ifstream in(full, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    writeBytes(half, bytes.substr(0, bytes.size() / 2));
    auto r = rtr::readImage(half);
    EXPECT_FALSE(r.ok()) << ext << ": half a file was read as an image";
  }
}

TEST(ImageIo, UnwritablePathsFailUpFrontAndLeaveNoFile) {
  const fs::path dir = freshDir("unwritable");
  const Image im = patternU8(2, 2);
  auto missing = rtr::writeImage(dir / "no-such-dir" / "x.png", im);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, (dir / "no-such-dir" / "x.png").string() +
                                         ": cannot write: directory '" + (dir / "no-such-dir").string() +
                                         "' does not exist");
  auto ext = rtr::checkWritableImagePath(dir / "x.bmpx");
  ASSERT_FALSE(ext.ok());
  EXPECT_NE(ext.error().message.find("unknown image extension '.bmpx'"), std::string::npos);
  fs::create_directory(dir / "taken.png");
  auto isDir = rtr::writeImage(dir / "taken.png", im);
  EXPECT_FALSE(isDir.ok());
  EXPECT_EQ(listing(dir), std::vector<std::string>{"taken.png"}); // nothing else, no temp file
}

TEST(ImageIo, ReadOnlyDirectoryIsRejected) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: every directory is writable";
  const fs::path dir = freshDir("readonly");
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  auto r = rtr::writeImage(dir / "x.png", patternU8(1, 1));
  fs::permissions(dir, fs::perms::owner_all);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("is not writable"), std::string::npos) << r.error().message;
  EXPECT_TRUE(listing(dir).empty());
}

TEST(ImageIo, OverwriteReplacesTheWholeFile) {
  const fs::path file = freshDir("overwrite") / "img.png";
  ASSERT_TRUE(rtr::writeImage(file, patternU8(32, 32)).ok());
  Image small = Image::makeU8(1, 1);
  small.u8 = {9, 8, 7, 6};
  ASSERT_TRUE(rtr::writeImage(file, small).ok());
  auto back = rtr::readImage(file);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->u8, small.u8);
}

TEST(ImageIo, MalformedImageIsAnErrorNotACrash) {
  const fs::path dir = freshDir("malformed");
  Image bad = Image::makeU8(4, 4);
  bad.u8.resize(10); // buffer does not match 4x4
  EXPECT_FALSE(rtr::writeImage(dir / "bad.png", bad).ok());
  EXPECT_FALSE(rtr::writeImage(dir / "empty.png", Image{}).ok());
  EXPECT_TRUE(listing(dir).empty());
}

TEST(ImageIo, FormatsWithoutAlphaAndOtherExtensionsWrite) {
  const fs::path dir = freshDir("formats");
  Image im = Image::makeF32(4, 4);
  for (size_t i = 0; i < im.f32.size(); ++i) im.f32[i] = float(i % 5) * 0.25f;
  for (const char* name : {"a.jpg", "a.hdr"}) {
    auto w = rtr::writeImage(dir / name, im);
    ASSERT_TRUE(w.ok()) << w.error().message;
    auto r = rtr::readImage(dir / name);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->width, 4);
    EXPECT_EQ(r->channel(0, 0, 3), 1.0f) << name << ": no alpha in the file, so alpha reads as 1";
  }
  // TIFF keeps the image's own type: F32 survives exactly, alpha included; the extension is case-blind.
  for (const char* name : {"a.tif", "b.TIFF"}) {
    auto w = rtr::writeImage(dir / name, im);
    ASSERT_TRUE(w.ok()) << w.error().message;
    auto r = rtr::readImage(dir / name);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->type, rtr::PixelType::F32);
    EXPECT_EQ(r->f32, im.f32) << name;
  }
}
