// The golden-image helper (tests/support) against a throw-away source tree: record, match, mismatch, missing.
#include "core/image_io.h"
#include "support/golden.h"
#include "support/image_checks.h"
#include "support/paths.h"

#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>

namespace fs = std::filesystem;
using rtr::Image;

namespace {

Image gradient(int w, int h) {
  Image im = Image::makeU8(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      im.u8[im.index(x, y, 0)] = uint8_t(x * 255 / (w - 1));
      im.u8[im.index(x, y, 1)] = uint8_t(y * 255 / (h - 1));
      im.u8[im.index(x, y, 2)] = 40;
      im.u8[im.index(x, y, 3)] = 255;
    }
  return im;
}

// Points RTR_SOURCE_DIR at an empty fake checkout and clears RTR_UPDATE_GOLDEN for the test (so it also
// runs under `RTR_UPDATE_GOLDEN=1 tools/dev.sh test`); both are restored afterwards.
class GoldenSupport : public ::testing::Test {
protected:
  void SetUp() override {
    if (const char* v = std::getenv("RTR_SOURCE_DIR")) saved_ = v;
    if (const char* v = std::getenv("RTR_UPDATE_GOLDEN")) savedUpdate_ = v;
    // Each test its own tree and golden name: ctest runs these tests in parallel processes.
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    name_ = "core-golden-" + test + "/g";
    fakeSource_ = rtr::test::testOutputDir() / ("core-golden-" + test) / "src";
    fs::remove_all(rtr::test::testOutputDir() / ("core-golden-" + test));
    fs::create_directories(fakeSource_ / "tests" / "golden");
    ::setenv("RTR_SOURCE_DIR", fakeSource_.c_str(), 1);
    // Deliberate mismatches must not show up as failures in the run's image report.
    if (const char* v = std::getenv("RTR_REPORT_DIR")) savedReport_ = v;
    ::setenv("RTR_REPORT_DIR", (fakeSource_.parent_path() / "report.d").c_str(), 1);
    ::unsetenv("RTR_UPDATE_GOLDEN");
  }
  void TearDown() override {
    if (saved_.empty())
      ::unsetenv("RTR_SOURCE_DIR");
    else
      ::setenv("RTR_SOURCE_DIR", saved_.c_str(), 1);
    if (savedUpdate_.empty())
      ::unsetenv("RTR_UPDATE_GOLDEN");
    else
      ::setenv("RTR_UPDATE_GOLDEN", savedUpdate_.c_str(), 1);
    if (savedReport_.empty())
      ::unsetenv("RTR_REPORT_DIR");
    else
      ::setenv("RTR_REPORT_DIR", savedReport_.c_str(), 1);
    for (const char* suffix : {".actual.png", ".diff.png"}) fs::remove(out(name_) += suffix);
  }
  fs::path golden(const std::string& ext) const { return fakeSource_ / "tests/golden" / (name_ + ext); }
  static fs::path out(const std::string& name) { return rtr::test::testOutputDir() / name; }

  fs::path fakeSource_;
  std::string name_;
  std::string saved_, savedUpdate_, savedReport_;
};

} // namespace

TEST_F(GoldenSupport, MissingGoldenFailsAndWritesTheActualImage) {
  const auto r = rtr::test::matchesGolden(gradient(16, 8), name_);
  EXPECT_FALSE(r);
  EXPECT_NE(
      std::string(r.message()).find("missing golden tests/golden/" + name_ + ".png; run RTR_UPDATE_GOLDEN=1"),
      std::string::npos)
      << r.message();
  auto written = rtr::readImage(out(name_ + ".actual.png"));
  ASSERT_TRUE(written.ok()) << written.error().message;
  EXPECT_EQ(written->u8, gradient(16, 8).u8);
}

TEST_F(GoldenSupport, UpdateRecordsThenMatchWritesNothing) {
  ::setenv("RTR_UPDATE_GOLDEN", "1", 1);
  EXPECT_TRUE(rtr::test::matchesGolden(gradient(16, 8), name_, {}, "device \"lavapipe\""));
  ::unsetenv("RTR_UPDATE_GOLDEN");
  ASSERT_TRUE(fs::exists(golden(".png")));
  std::ifstream json(golden(".json"));
  const std::string text((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"provenance\": \"device \\\"lavapipe\\\"\""), std::string::npos) << text;

  EXPECT_TRUE(rtr::test::matchesGolden(gradient(16, 8), name_));
  EXPECT_FALSE(fs::exists(out(name_ + ".actual.png")));
  EXPECT_FALSE(fs::exists(out(name_ + ".diff.png")));
}

TEST_F(GoldenSupport, MismatchFailsWithStatsAndWritesActualAndDiff) {
  ::setenv("RTR_UPDATE_GOLDEN", "1", 1);
  ASSERT_TRUE(rtr::test::matchesGolden(gradient(16, 8), name_));
  ::unsetenv("RTR_UPDATE_GOLDEN");
  Image changed = gradient(16, 8);
  changed.u8[changed.index(3, 3, 2)] += 3; // one pixel of 128 over 2/255 = 0.78% > 0.1%
  const auto r = rtr::test::matchesGolden(changed, name_);
  EXPECT_FALSE(r);
  EXPECT_NE(std::string(r.message()).find("over=1 (0.7812%)"), std::string::npos) << r.message();
  EXPECT_TRUE(fs::exists(out(name_ + ".actual.png")));
  EXPECT_TRUE(fs::exists(out(name_ + ".diff.png")));
  // The same change passes under a rule that allows one pixel in a hundred.
  EXPECT_TRUE(rtr::test::matchesGolden(changed, name_, {2.0 / 255, 0.01}));
}

TEST_F(GoldenSupport, FloatImagesAreComparedAsThePngStoresThem) {
  Image f = Image::makeF32(4, 4);
  for (size_t i = 0; i < f.f32.size(); ++i) f.f32[i] = float(i % 7) / 6.0f;
  ::setenv("RTR_UPDATE_GOLDEN", "1", 1);
  ASSERT_TRUE(rtr::test::matchesGolden(f, name_));
  ::unsetenv("RTR_UPDATE_GOLDEN");
  EXPECT_TRUE(rtr::test::matchesGolden(f, name_, {0.0, 0.0}));
}

TEST(ImageChecks, FlatImagesLookBlankGradientsDoNot) {
  Image flat = Image::makeU8(8, 8);
  for (auto& b : flat.u8) b = 77;
  EXPECT_TRUE(rtr::test::looksBlank(flat, 0.01));
  EXPECT_TRUE(rtr::test::looksBlank(Image::makeU8(8, 8), 0.01)); // black
  EXPECT_FALSE(rtr::test::looksBlank(gradient(8, 8), 0.01));
  // A half-black, half-white image has luminance std-dev 0.5.
  Image halves = Image::makeU8(2, 1);
  halves.u8 = {0, 0, 0, 255, 255, 255, 255, 255};
  EXPECT_NEAR(rtr::test::luminanceStdDev(halves), 0.5, 1e-9);
}
