// The BMP header check (core/bmp_check.h) and the texture loader's use of it.
#include "core/bmp_check.h"
#include "core/texture_image.h"
#include "support/paths.h"

#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <vector>

namespace rtr {
namespace {
namespace fs = std::filesystem;

// A fuzz corpus file without the texture harness's first byte (which picks the extension).
std::vector<uint8_t> corpusImage(const char* name) {
  std::ifstream in(test::sourceDir() / "tests/fuzz/corpus/texture" / name, std::ios::binary);
  std::vector<uint8_t> b{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (!b.empty()) b.erase(b.begin());
  return b;
}

TEST(BmpCheck, AValidBmpPassesAndLoads) {
  const auto bmp = corpusImage("rgb8_bmp"); // 3x2, 24 bits, written by OpenImageIO
  ASSERT_FALSE(bmp.empty());
  auto header = checkBmp(bmp.data(), bmp.size());
  ASSERT_TRUE(header.ok()) << header.error().message;
  EXPECT_EQ(header->width, 3);
  EXPECT_EQ(header->height, 2);
  auto texture = loadTextureFromMemory(bmp.data(), bmp.size(), "ok.bmp", ColorSpace::Srgb);
  ASSERT_TRUE(texture.ok()) << texture.error().message;
  EXPECT_EQ(texture->width, 3);
}

// Found by the texture fuzz harness: a 24-bit BMP declaring RLE4 compression made OpenImageIO 2.4 read out
// of bounds (a segmentation fault). Now refused before OpenImageIO reads it, from a file and from memory.
TEST(BmpCheck, CompressionThatDoesNotFitTheDepthIsRefused) {
  const auto bmp = corpusImage("bug-bmp-rle-depth");
  ASSERT_FALSE(bmp.empty());
  auto header = checkBmp(bmp.data(), bmp.size());
  ASSERT_FALSE(header.ok());
  EXPECT_EQ(header.error().message,
            "BMP header: compression 2 with 24 bits per pixel (RLE8 needs 8, RLE4 4, bit fields 16 or 32)");
  auto memory = loadTextureFromMemory(bmp.data(), bmp.size(), "bad.bmp", ColorSpace::Srgb);
  ASSERT_FALSE(memory.ok());
  EXPECT_EQ(memory.error().message.rfind("bad.bmp: cannot load texture: BMP header: compression 2", 0), 0u);
  const fs::path path = test::testOutputDir() / "bmp_check_bug.bmp";
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bmp.data()), std::streamsize(bmp.size()));
  auto file = loadTexture(path, ColorSpace::Srgb);
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().message,
            path.string() + ": cannot load texture: BMP header: compression 2 with 24 bits per pixel (RLE8 "
                            "needs 8, RLE4 4, bit fields 16 or 32)");
}

} // namespace
} // namespace rtr
