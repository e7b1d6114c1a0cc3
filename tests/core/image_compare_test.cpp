// compareImages / diffHeatmap / formatDiffStats against statistics worked out by hand.
#include "core/image_compare.h"

#include <cmath>
#include <gtest/gtest.h>

using rtr::Image;

namespace {

Image grey4x4(uint8_t v) {
  Image im = Image::makeU8(4, 4);
  for (size_t i = 0; i < im.u8.size(); ++i) im.u8[i] = i % 4 == 3 ? 255 : v;
  return im;
}

} // namespace

TEST(ImageCompare, IdenticalImagesHaveZeroDifferenceAndInfinitePsnr) {
  const Image a = grey4x4(100);
  auto s = rtr::compareImages(a, a, 0.0);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->maxAbs, 0.0);
  EXPECT_EQ(s->meanAbs, 0.0);
  EXPECT_EQ(s->rmse, 0.0);
  EXPECT_TRUE(std::isinf(s->psnr) && s->psnr > 0);
  EXPECT_EQ(s->pixelsOver, 0);
  EXPECT_TRUE(rtr::passes(*s, 0.0));
}

TEST(ImageCompare, OnePixelOffByThreeLevels) {
  const Image a = grey4x4(100);
  Image b = a;
  b.u8[b.index(2, 1, 1)] = 103; // one channel of one of 16 pixels, +3/255
  auto s = rtr::compareImages(a, b, 2.0 / 255);
  ASSERT_TRUE(s.ok());
  const double d = 3.0 / 255;
  EXPECT_DOUBLE_EQ(s->maxAbs, d);
  EXPECT_DOUBLE_EQ(s->meanAbs, d / 64);                       // 16 pixels x 4 channels
  EXPECT_DOUBLE_EQ(s->rmse, std::sqrt(d * d / 64));           // = d / 8
  EXPECT_NEAR(s->psnr, 20 * std::log10(8 * 255.0 / 3), 1e-9); // 56.65 dB
  EXPECT_EQ(s->pixelsOver, 1);
  EXPECT_DOUBLE_EQ(s->shareOver, 1.0 / 16);
  EXPECT_FALSE(rtr::passes(*s, 0.05));
  EXPECT_TRUE(rtr::passes(*s, 0.0625));
}

TEST(ImageCompare, ThresholdIsStrict) {
  const Image a = grey4x4(100);
  Image b = a;
  b.u8[b.index(0, 0, 0)] = 102; // exactly 2 levels
  b.u8[b.index(3, 3, 2)] = 97;  // exactly 3 levels, other direction
  auto at2 = rtr::compareImages(a, b, 2.0 / 255);
  auto at3 = rtr::compareImages(a, b, 3.0 / 255);
  ASSERT_TRUE(at2.ok() && at3.ok());
  EXPECT_EQ(at2->pixelsOver, 1); // only the 3-level pixel
  EXPECT_EQ(at3->pixelsOver, 0);
}

TEST(ImageCompare, AlphaCountsAndPixelsCountOnce) {
  const Image a = grey4x4(0);
  Image b = a;
  for (int c = 0; c < 4; ++c) b.u8[b.index(1, 1, c)] = uint8_t(c == 3 ? 0 : 255); // all 4 channels differ
  auto s = rtr::compareImages(a, b, 0.5);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->maxAbs, 1.0);
  EXPECT_DOUBLE_EQ(s->meanAbs, 4.0 / 64);
  EXPECT_EQ(s->pixelsOver, 1);
}

TEST(ImageCompare, MixedTypesCompareStoredValues) {
  const Image a = grey4x4(51);
  Image f = Image::makeF32(4, 4);
  for (size_t i = 0; i < f.f32.size(); ++i) f.f32[i] = i % 4 == 3 ? 1.0f : 0.2f; // 51/255 = 0.2
  auto s = rtr::compareImages(a, f, 1e-6);
  ASSERT_TRUE(s.ok());
  EXPECT_LT(s->maxAbs, 1e-7);
  EXPECT_EQ(s->pixelsOver, 0);
  f.f32[f.index(0, 0, 0)] = 0.3f;
  auto t = rtr::compareImages(f, a, 0.05);
  ASSERT_TRUE(t.ok());
  EXPECT_NEAR(t->maxAbs, 0.1, 1e-6);
  EXPECT_EQ(t->pixelsOver, 1);
}

TEST(ImageCompare, NanAgainstANumberNeverPasses) {
  Image a = Image::makeF32(2, 1);
  Image b = a;
  b.f32[0] = std::nanf("");
  auto s = rtr::compareImages(a, b, 0.1);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->pixelsOver, 1);
  a.f32[0] = std::nanf("");
  auto same = rtr::compareImages(a, b, 0.0);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same->pixelsOver, 0);
}

TEST(ImageCompare, SizeMismatchIsAnErrorNamingBothSizes) {
  auto s = rtr::compareImages(Image::makeU8(4, 4), Image::makeU8(5, 4), 0.0);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("4x4 vs 5x4"), std::string::npos) << s.error().message;
  Image broken = Image::makeU8(4, 4);
  broken.u8.resize(3);
  EXPECT_FALSE(rtr::compareImages(broken, Image::makeU8(4, 4), 0.0).ok());
}

TEST(ImageCompare, FormatIsOneLineWithTheNumbers) {
  const Image a = grey4x4(100);
  Image b = a;
  b.u8[b.index(2, 1, 1)] = 103;
  auto s = rtr::compareImages(a, b, 2.0 / 255);
  ASSERT_TRUE(s.ok());
  const std::string line = rtr::formatDiffStats(*s);
  EXPECT_NE(line.find("max=0.0117647 (3.0/255)"), std::string::npos) << line;
  EXPECT_NE(line.find("psnr=56.65 dB"), std::string::npos) << line;
  EXPECT_NE(line.find("over=1 (6.25%)"), std::string::npos) << line;
  EXPECT_EQ(line.find('\n'), std::string::npos);
  auto same = rtr::compareImages(a, a, 0.0);
  EXPECT_NE(rtr::formatDiffStats(*same).find("psnr=inf"), std::string::npos);
}

TEST(ImageCompare, HeatmapIsBlackWhereEqualAndRedWhereOver) {
  const Image a = grey4x4(100);
  Image b = a;
  b.u8[b.index(1, 0, 0)] = 103; // small but over 2/255: at least dark red
  b.u8[b.index(2, 0, 0)] = 255; // 155/255 > scale 0.25: full red
  const Image h = rtr::diffHeatmap(a, b, 2.0 / 255);
  ASSERT_EQ(h.width, 4);
  ASSERT_EQ(h.height, 4);
  EXPECT_EQ(h.u8[h.index(0, 0, 0)], 0);
  EXPECT_EQ(h.u8[h.index(0, 0, 1)], 0);
  EXPECT_EQ(h.u8[h.index(0, 0, 2)], 0);
  EXPECT_GE(h.u8[h.index(1, 0, 0)], 128);
  EXPECT_EQ(h.u8[h.index(2, 0, 0)], 255);
  EXPECT_EQ(h.u8[h.index(2, 0, 1)], 0);
  EXPECT_EQ(h.u8[h.index(2, 0, 2)], 0);
  EXPECT_EQ(h.u8[h.index(3, 3, 3)], 255); // opaque
  EXPECT_TRUE(rtr::diffHeatmap(a, Image::makeU8(2, 2), 0.0).empty());
}
