// The OpenEXR header walk (core/exr_check.h) and the texture loader's use of it.
#include "core/exr_check.h"
#include "core/texture_image.h"
#include "support/paths.h"

#include <OpenImageIO/imageio.h>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <vector>

namespace rtr {
namespace {
namespace fs = std::filesystem;
using test::sourceDir;
using test::testOutputDir;

std::vector<uint8_t> readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A 3x2 half-float RGBA EXR written by OpenImageIO (so independently of the walk).
fs::path writeSmallExr() {
  const fs::path path = testOutputDir() / "exr_check_3x2.exr";
  OIIO::ImageSpec spec(3, 2, 4, OIIO::TypeDesc::HALF);
  auto out = OIIO::ImageOutput::create(path.string());
  EXPECT_TRUE(out && out->open(path.string(), spec));
  std::vector<float> px(3 * 2 * 4, 0.5f);
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
  out->close();
  return path;
}

TEST(ExrCheck, AValidFilePassesAndGivesItsDataWindow) {
  const fs::path path = writeSmallExr();
  const auto bytes = readBytes(path);
  auto header = checkExr(bytes.data(), bytes.size());
  ASSERT_TRUE(header.ok()) << header.error().message;
  EXPECT_EQ(header->width, 3);
  EXPECT_EQ(header->height, 2);
  auto file = checkExrFile(path);
  ASSERT_TRUE(file.ok());
  EXPECT_TRUE(file->isExr);
  auto texture = loadTexture(path, ColorSpace::Linear);
  ASSERT_TRUE(texture.ok()) << texture.error().message;
  EXPECT_EQ(texture->width, 3);
}

// Found by the texture fuzz harness: a 256-byte file whose 'capDate' string attribute declares 1919120147
// bytes; OpenEXR 3.1 allocated them (1.9 GB) before finding the file short. Now refused before OpenEXR reads
// it.
TEST(ExrCheck, AnAttributeLargerThanTheFileIsRefusedBeforeOpenExrReadsIt) {
  auto input = readBytes(sourceDir() / "tests/fuzz/corpus/texture/bug-exr-attribute-size");
  ASSERT_GT(input.size(), 1u);
  const std::vector<uint8_t> exr(input.begin() + 1, input.end()); // the harness's first byte picks .exr
  auto header = checkExr(exr.data(), exr.size());
  ASSERT_FALSE(header.ok());
  EXPECT_EQ(header.error().message.rfind("OpenEXR header: attribute 'capDate' declares 1919120147 bytes", 0),
            0u)
      << header.error().message;
  auto memory = loadTextureFromMemory(exr.data(), exr.size(), "fuzz.exr", ColorSpace::Linear);
  ASSERT_FALSE(memory.ok());
  EXPECT_EQ(
      memory.error().message.rfind("fuzz.exr: cannot load texture: OpenEXR header: attribute 'capDate'", 0),
      0u)
      << memory.error().message;
  const fs::path path = testOutputDir() / "exr_check_bug.exr";
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(exr.data()), std::streamsize(exr.size()));
  auto file = loadTexture(path, ColorSpace::Linear);
  ASSERT_FALSE(file.ok());
  EXPECT_NE(file.error().message.find("OpenEXR header: attribute 'capDate' declares"), std::string::npos);
  EXPECT_EQ(file.error().message.find('\n'), std::string::npos);
}

TEST(ExrCheck, ADataWindowOverTheLimitIsRefusedAndTruncationIsNamed) {
  const fs::path path = writeSmallExr();
  auto small = loadTexture(path, ColorSpace::Linear, 2);
  ASSERT_FALSE(small.ok());
  EXPECT_EQ(small.error().message,
            path.string() + ": cannot load texture: 3x2 exceeds the maximum texture size 2");
  auto bytes = readBytes(path);
  bytes.resize(20); // inside the first attribute
  auto cut = checkExr(bytes.data(), bytes.size());
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.error().message.rfind("OpenEXR header: truncated", 0), 0u) << cut.error().message;
}

} // namespace
} // namespace rtr
