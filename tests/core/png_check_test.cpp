// core/png_check: PNG structure checked before libpng sees the bytes. Files are made here byte by byte
// (the CRC-32 written out bitwise in this file, independent of the code under test) or written by
// OpenImageIO (a real encoder, so a valid file must pass). Each bad file must fail with one line that
// names the fault and its byte offset; through loadTexture / loadTextureFromMemory / readImage nothing may
// reach stderr (libpng printed "libpng error: ..." there before), which is checked by capturing stderr.
#include "core/image_io.h"
#include "core/png_check.h"
#include "core/texture_image.h"
#include "support/paths.h"

#include <OpenImageIO/imageio.h>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using Bytes = std::vector<uint8_t>;

namespace {

uint32_t crc32(const Bytes& b) { // ISO 3309, bitwise
  uint32_t c = 0xFFFFFFFFu;
  for (uint8_t v : b) {
    c ^= v;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}

void put32(Bytes& b, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) b.push_back(uint8_t(v >> s));
}

void chunk(Bytes& png, const std::string& type, const Bytes& data) {
  put32(png, uint32_t(data.size()));
  Bytes typed(type.begin(), type.end());
  typed.insert(typed.end(), data.begin(), data.end());
  png.insert(png.end(), typed.begin(), typed.end());
  put32(png, crc32(typed));
}

Bytes ihdr(uint32_t w, uint32_t h, uint8_t depth = 8, uint8_t colorType = 2, uint8_t interlace = 0) {
  Bytes d;
  put32(d, w);
  put32(d, h);
  d.insert(d.end(), {depth, colorType, 0, 0, interlace});
  return d;
}

const Bytes kSig = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
// A zlib stream of one stored block holding a 1x1 RGB image (filter byte 0, then 3 bytes), with its
// Adler-32; the checker does not inflate, but this keeps the hand-made file a real PNG.
const Bytes kIdat1x1 = {0x78, 0x01, 0x01, 0x04, 0x00, 0xFB, 0xFF, 0x00,
                        0x10, 0x20, 0x30, 0x00, 0xA4, 0x00, 0x61};

// signature, IHDR 1x1 RGB8 at byte 8 (25 bytes), IDAT at byte 33 (27 bytes), IEND at byte 60 (12 bytes).
Bytes validPng() {
  Bytes png = kSig;
  chunk(png, "IHDR", ihdr(1, 1));
  chunk(png, "IDAT", kIdat1x1);
  chunk(png, "IEND", {});
  return png;
}

std::string why(const Bytes& png) {
  auto r = rtr::checkPng(png.data(), png.size());
  return r ? std::string("(passed)") : r.error().message;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

Bytes slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

void writeBytes(const fs::path& p, const Bytes& b) {
  std::ofstream out(p, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = rtr::test::testOutputDir() / "core-png-check" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A 64x48 RGB noise PNG written by OpenImageIO.
fs::path writeOiioPng(const fs::path& dir) {
  const fs::path p = dir / "oiio.png";
  auto out = OIIO::ImageOutput::create(p.string());
  EXPECT_TRUE(out);
  EXPECT_TRUE(out->open(p.string(), OIIO::ImageSpec(64, 48, 3, OIIO::TypeDesc::UINT8)));
  Bytes px(64 * 48 * 3);
  uint32_t seed = 5;
  for (auto& v : px) v = uint8_t((seed = seed * 1664525u + 1013904223u) >> 24);
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
  EXPECT_TRUE(out->close());
  return p;
}

TEST(PngCheck, ValidFilesPass) {
  const Bytes png = validPng();
  auto r = rtr::checkPng(png.data(), png.size());
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->width, 1u);
  EXPECT_EQ(r->height, 1u);
  EXPECT_EQ(r->bitDepth, 8);
  EXPECT_EQ(r->colorType, 2);

  const Bytes oiio = slurp(writeOiioPng(freshDir("valid")));
  auto o = rtr::checkPng(oiio.data(), oiio.size());
  ASSERT_TRUE(o) << o.error().message;
  EXPECT_EQ(o->width, 64u);
  EXPECT_EQ(o->height, 48u);

  Bytes trailing = png; // bytes after IEND are ignored, as libpng ignores them
  trailing.insert(trailing.end(), {'x', 'y', 'z'});
  EXPECT_TRUE(rtr::checkPng(trailing.data(), trailing.size())) << why(trailing);

  Bytes withText = kSig; // ancillary chunks anywhere after IHDR; split IDATs
  chunk(withText, "IHDR", ihdr(1, 1));
  chunk(withText, "tEXt", {'k', 0, 'v'});
  chunk(withText, "IDAT", Bytes(kIdat1x1.begin(), kIdat1x1.begin() + 5));
  chunk(withText, "IDAT", Bytes(kIdat1x1.begin() + 5, kIdat1x1.end()));
  chunk(withText, "tIME", Bytes(7, 1));
  chunk(withText, "IEND", {});
  EXPECT_TRUE(rtr::checkPng(withText.data(), withText.size())) << why(withText);
}

TEST(PngCheck, TruncatedAtSeveralPoints) {
  const Bytes png = validPng(); // chunks at 8 (IHDR), 33 (IDAT), 60 (IEND), 72 bytes in all
  struct Cut {
    size_t at;
    std::string expect;
  };
  const std::vector<Cut> cuts = {
      {4, "not a PNG (no PNG signature)"},
      {8, "truncated PNG (no chunks after the signature)"},
      {12, "truncated PNG (the end of the data at byte 12 cuts the header of the chunk at byte 8)"},
      {20, "truncated PNG (chunk IHDR at byte 8, 13 data bytes, runs past the end of the data at byte 20)"},
      {45, "truncated PNG (chunk IDAT at byte 33, 15 data bytes, runs past the end of the data at byte 45)"},
      {59, "truncated PNG (chunk IDAT at byte 33, 15 data bytes, runs past the end of the data at byte 59)"},
      {60, "truncated PNG (no IEND chunk; the end of the data follows chunk IDAT at byte 33)"},
      {71, "truncated PNG (chunk IEND at byte 60, 0 data bytes, runs past the end of the data at byte 71)"},
  };
  for (const Cut& c : cuts) EXPECT_EQ(why(Bytes(png.begin(), png.begin() + c.at)), c.expect) << c.at;

  // A real file cut in half: the IDAT that holds the cut is named.
  const Bytes oiio = slurp(writeOiioPng(freshDir("truncated")));
  const std::string half = why(Bytes(oiio.begin(), oiio.begin() + oiio.size() / 2));
  EXPECT_EQ(half.rfind("truncated PNG (chunk IDAT at byte ", 0), 0u) << half;
  EXPECT_TRUE(contains(half, "runs past the end of the data at byte " + std::to_string(oiio.size() / 2)))
      << half;
}

TEST(PngCheck, BadIhdr) {
  auto with = [](const Bytes& header, const std::string& firstType = "IHDR") {
    Bytes png = kSig;
    chunk(png, firstType, header);
    chunk(png, "IDAT", kIdat1x1);
    chunk(png, "IEND", {});
    return why(png);
  };
  EXPECT_EQ(with(ihdr(0, 16)), "invalid PNG (IHDR at byte 8: image has zero size, 0x16)");
  EXPECT_EQ(with(ihdr(16, 0)), "invalid PNG (IHDR at byte 8: image has zero size, 16x0)");
  EXPECT_EQ(with(ihdr(0x80000000u, 1)),
            "invalid PNG (IHDR at byte 8: 2147483648x1 exceeds PNG's limit of 2^31-1)");
  EXPECT_EQ(with(ihdr(1000001, 1)),
            "invalid PNG (IHDR at byte 8: 1000001x1 exceeds libpng's limit of 1000000 per side)");
  EXPECT_EQ(with(ihdr(1, 1, 4, 2)),
            "invalid PNG (IHDR at byte 8: bit depth 4 is not allowed for colour type 2 (8 or 16))");
  EXPECT_EQ(with(ihdr(1, 1, 16, 3)),
            "invalid PNG (IHDR at byte 8: bit depth 16 is not allowed for colour type 3 (1, 2, 4 or 8))");
  EXPECT_EQ(with(ihdr(1, 1, 8, 5)), "invalid PNG (IHDR at byte 8: colour type 5 (PNG has 0, 2, 3, 4 and 6))");
  EXPECT_EQ(with(ihdr(1, 1, 8, 2, 2)), "invalid PNG (IHDR at byte 8: interlace method 2, not 0 or 1)");
  Bytes compression = ihdr(1, 1);
  compression[10] = 1;
  EXPECT_EQ(with(compression), "invalid PNG (IHDR at byte 8: compression method 1, not 0)");
  Bytes longer = ihdr(1, 1);
  longer.push_back(0);
  EXPECT_EQ(with(longer), "invalid PNG (IHDR at byte 8: length 14, not 13)");
  EXPECT_EQ(with({'k', 0, 'v'}, "tEXt"), "invalid PNG (the first chunk is tEXt at byte 8, not IHDR)");
  // Valid corner cases: 1-bit grey, 16-bit RGBA, Adam7.
  EXPECT_EQ(with(ihdr(3, 2, 1, 0)), "(passed)");
  EXPECT_EQ(with(ihdr(3, 2, 16, 6)), "(passed)");
  EXPECT_EQ(with(ihdr(3, 2, 8, 2, 1)), "(passed)");
}

TEST(PngCheck, MissingIendAndChunkOrder) {
  Bytes noIend = kSig;
  chunk(noIend, "IHDR", ihdr(1, 1));
  chunk(noIend, "IDAT", kIdat1x1);
  EXPECT_EQ(why(noIend), "truncated PNG (no IEND chunk; the end of the data follows chunk IDAT at byte 33)");

  Bytes noIdat = kSig;
  chunk(noIdat, "IHDR", ihdr(1, 1));
  chunk(noIdat, "IEND", {});
  EXPECT_EQ(why(noIdat), "invalid PNG (no IDAT chunk (image data) before chunk IEND at byte 33)");

  Bytes split = kSig; // IDATs must be consecutive
  chunk(split, "IHDR", ihdr(1, 1));
  chunk(split, "IDAT", Bytes(kIdat1x1.begin(), kIdat1x1.begin() + 5));
  chunk(split, "tEXt", {'k', 0, 'v'});
  chunk(split, "IDAT", Bytes(kIdat1x1.begin() + 5, kIdat1x1.end()));
  chunk(split, "IEND", {});
  EXPECT_EQ(why(split), "invalid PNG (chunk IDAT at byte 65 after other chunks that follow the image data "
                        "(IDAT chunks must be consecutive))");

  Bytes twice = kSig;
  chunk(twice, "IHDR", ihdr(1, 1));
  chunk(twice, "IHDR", ihdr(1, 1));
  chunk(twice, "IDAT", kIdat1x1);
  chunk(twice, "IEND", {});
  EXPECT_EQ(why(twice), "invalid PNG (a second chunk IHDR at byte 33)");

  Bytes unknown = kSig;
  chunk(unknown, "IHDR", ihdr(1, 1));
  chunk(unknown, "ABCD", {1});
  chunk(unknown, "IDAT", kIdat1x1);
  chunk(unknown, "IEND", {});
  EXPECT_EQ(why(unknown),
            "invalid PNG (chunk ABCD at byte 33: unknown critical chunk (decoders must refuse it))");

  Bytes badType = kSig;
  chunk(badType, "IHDR", ihdr(1, 1));
  chunk(badType, std::string("ID\x01T", 4), {1});
  EXPECT_EQ(why(badType), "invalid PNG (the chunk at byte 33 has an invalid type 'ID\\x01T')");

  Bytes hugeLength = kSig;
  chunk(hugeLength, "IHDR", ihdr(1, 1));
  put32(hugeLength, 0x80000000u);
  hugeLength.insert(hugeLength.end(), {'I', 'D', 'A', 'T'});
  EXPECT_EQ(why(hugeLength), "invalid PNG (chunk IDAT at byte 33: length 2147483648 exceeds 2^31-1)");
}

TEST(PngCheck, Palette) {
  auto palette = [](const std::vector<std::pair<std::string, Bytes>>& middle) {
    Bytes png = kSig;
    chunk(png, "IHDR", ihdr(1, 1, 8, 3));
    for (const auto& [type, data] : middle) chunk(png, type, data);
    chunk(png, "IEND", {});
    return why(png);
  };
  const Bytes idat = {0x78, 0x01, 0x01, 0x02, 0x00, 0xFD, 0xFF, 0x00, 0x00, 0x00, 0x02, 0x00, 0x01};
  EXPECT_EQ(palette({{"PLTE", Bytes(6, 9)}, {"IDAT", idat}}), "(passed)");
  EXPECT_EQ(palette({{"IDAT", idat}}),
            "invalid PNG (chunk IDAT at byte 33: colour type 3 (palette) needs a PLTE chunk before the image "
            "data)");
  EXPECT_EQ(palette({{"PLTE", Bytes(7, 9)}, {"IDAT", idat}}),
            "invalid PNG (chunk PLTE at byte 33: 7 bytes (a palette is 1 to 256 entries of 3 bytes))");
  EXPECT_EQ(palette({{"PLTE", Bytes(3 * 257, 9)}, {"IDAT", idat}}),
            "invalid PNG (chunk PLTE at byte 33: 771 bytes (a palette is 1 to 256 entries of 3 bytes))");
  EXPECT_EQ(palette({{"PLTE", Bytes(6, 9)}, {"PLTE", Bytes(6, 9)}, {"IDAT", idat}}),
            "invalid PNG (a second chunk PLTE at byte 51)");
}

TEST(PngCheck, CrcOfCriticalChunksOnly) {
  Bytes flipped = validPng();
  flipped[33 + 8 + 7] ^= 0x10; // a bit of IDAT's data
  const std::string w = why(flipped);
  EXPECT_EQ(w.rfind("corrupt PNG (chunk IDAT at byte 33: CRC mismatch, stored 0x", 0), 0u) << w;
  Bytes header = validPng();
  header[8 + 8 + 3] = 2; // width 1 -> 2: the IHDR's CRC no longer matches
  EXPECT_EQ(why(header).rfind("corrupt PNG (chunk IHDR at byte 8: CRC mismatch", 0), 0u) << why(header);

  Bytes ancillary = kSig; // libpng drops an ancillary chunk with a bad CRC and reads the image; so does rtr
  chunk(ancillary, "IHDR", ihdr(1, 1));
  chunk(ancillary, "tEXt", {'k', 0, 'v'});
  ancillary.back() ^= 1;
  chunk(ancillary, "IDAT", kIdat1x1);
  chunk(ancillary, "IEND", {});
  EXPECT_EQ(why(ancillary), "(passed)");
}

TEST(PngCheck, FilesAreCheckedOtherFormatsPass) {
  const fs::path dir = freshDir("files");
  const fs::path good = writeOiioPng(dir);
  auto ok = rtr::checkPngFile(good);
  ASSERT_TRUE(ok) << ok.error().message;
  EXPECT_TRUE(ok->isPng);
  EXPECT_EQ(ok->header.width, 64u);
  const Bytes whole = slurp(good);
  writeBytes(dir / "cut.png", Bytes(whole.begin(), whole.end() - 3)); // inside IEND's CRC
  auto cut = rtr::checkPngFile(dir / "cut.png");
  ASSERT_FALSE(cut);
  EXPECT_EQ(cut.error().message.rfind("truncated PNG (chunk IEND at byte ", 0), 0u) << cut.error().message;
  EXPECT_TRUE(contains(cut.error().message,
                       "runs past the end of the file at byte " + std::to_string(whole.size() - 3)))
      << cut.error().message;
  writeBytes(dir / "not-png.png", {'G', 'I', 'F', '8', '9', 'a'});
  auto other = rtr::checkPngFile(dir / "not-png.png");
  ASSERT_TRUE(other) << other.error().message;
  EXPECT_FALSE(other->isPng);
  EXPECT_FALSE(rtr::checkPngFile(dir / "missing.png"));
}

// The point of the check: a broken PNG through the loaders gives one error line and nothing on stderr.
TEST(PngCheck, LoadersPrintNothingForABrokenPng) {
  const fs::path dir = freshDir("loaders");
  const Bytes whole = slurp(writeOiioPng(dir));
  const Bytes half(whole.begin(), whole.begin() + whole.size() / 2);
  writeBytes(dir / "half.png", half);

  testing::internal::CaptureStderr();
  auto file = rtr::loadTexture(dir / "half.png", rtr::ColorSpace::Srgb);
  auto memory = rtr::loadTextureFromMemory(half.data(), half.size(), "bufferView 3", rtr::ColorSpace::Srgb);
  auto image = rtr::readImage(dir / "half.png");
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err, "");
  ASSERT_FALSE(file);
  ASSERT_FALSE(memory);
  ASSERT_FALSE(image);
  EXPECT_EQ(file.error().message.rfind((dir / "half.png").string() +
                                           ": cannot load texture: truncated PNG (chunk "
                                           "IDAT at byte ",
                                       0),
            0u)
      << file.error().message;
  EXPECT_TRUE(contains(file.error().message, "the end of the file")) << file.error().message;
  EXPECT_EQ(memory.error().message.rfind("bufferView 3: cannot load texture: truncated PNG (chunk IDAT", 0),
            0u)
      << memory.error().message;
  EXPECT_TRUE(contains(memory.error().message, "the end of the data")) << memory.error().message;
  EXPECT_EQ(image.error().message.rfind((dir / "half.png").string() + ": cannot read: truncated PNG (", 0),
            0u)
      << image.error().message;

  // The size limit is applied from the IHDR, before OpenImageIO (libpng refuses > 1000000 itself, loudly).
  Bytes wide = kSig;
  chunk(wide, "IHDR", ihdr(20000, 1));
  chunk(wide, "IDAT", kIdat1x1);
  chunk(wide, "IEND", {});
  testing::internal::CaptureStderr();
  auto big = rtr::loadTextureFromMemory(wide.data(), wide.size(), "wide", rtr::ColorSpace::Srgb, 16384);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  ASSERT_FALSE(big);
  EXPECT_EQ(big.error().message, "wide: cannot load texture: 20000x1 exceeds the maximum texture size 16384");

  // Control: the whole file loads, also with nothing on stderr.
  testing::internal::CaptureStderr();
  auto good = rtr::loadTextureFromMemory(whole.data(), whole.size(), "good", rtr::ColorSpace::Srgb);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  ASSERT_TRUE(good) << good.error().message;
  EXPECT_EQ(good->width, 64);
}

// The stated limit (png_check.h): compressed data that is corrupt under a correct CRC is not inflated here,
// so libpng still reports it, and prints its own line first. The load must still fail with rtr's one line,
// and stderr must hold no more than that one libpng line.
TEST(PngCheck, CorruptZlibUnderAValidCrcIsTheStatedLimit) {
  Bytes png = kSig;
  chunk(png, "IHDR", ihdr(1, 1));
  chunk(png, "IDAT", {0x00, 0x00, 0x01, 0x02}); // CMF 0 is not deflate: "unknown compression method"
  chunk(png, "IEND", {});
  ASSERT_TRUE(rtr::checkPng(png.data(), png.size())) << why(png);
  testing::internal::CaptureStderr();
  auto r = rtr::loadTextureFromMemory(png.data(), png.size(), "z", rtr::ColorSpace::Srgb);
  const std::string err = testing::internal::GetCapturedStderr();
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message.rfind("z: cannot load texture: ", 0), 0u) << r.error().message;
  EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("unknown compression method"), std::string::npos) << r.error().message;
  EXPECT_TRUE(err.empty() || err == "libpng error: IDAT: unknown compression method\n") << err;
}

} // namespace
