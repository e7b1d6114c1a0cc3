// `rtr diff`: the figures, the pass rule and its exit codes (0 pass, 1 fail, 2 bad input), the heat map.
#include "core/image_io.h"
#include "support/paths.h"
#include "support/run_cli.h"

#include <gtest/gtest.h>

namespace rtr::test {
namespace {

Image gradient(int w, int h) {
  Image im = Image::makeU8(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      im.u8[im.index(x, y, 0)] = uint8_t(x * 8);
      im.u8[im.index(x, y, 1)] = uint8_t(y * 8);
      im.u8[im.index(x, y, 2)] = 100;
      im.u8[im.index(x, y, 3)] = 255;
    }
  return im;
}

class DiffCli : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = scratchDir("cli",
                      std::string("diff-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    Image a = gradient(16, 16);
    ASSERT_TRUE(writeImage(dir_ / "a.png", a).ok());
    Image b = a;
    b.u8[b.index(3, 4, 0)] += 3; // one pixel, one channel, 3 levels: 1 of 256 pixels = 0.39 %
    ASSERT_TRUE(writeImage(dir_ / "b.png", b).ok());
    ASSERT_TRUE(writeImage(dir_ / "small.png", gradient(8, 8)).ok());
  }
  std::string path(const char* f) const { return (dir_ / f).string(); }
  std::filesystem::path dir_;
};

TEST_F(DiffCli, IdenticalImagesPass) {
  CliRun r = runCli({"diff", path("a.png"), path("a.png")});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("PASS max=0 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("psnr=inf"), std::string::npos) << r.out;
}

TEST_F(DiffCli, ThePassRuleDecidesTheExitCode) {
  // 3/255 > 2/255 on 0.39 % of pixels: fails the default rule (0.1 %), passes with 1 %, passes at 3/255.
  CliRun fail = runCli({"diff", path("a.png"), path("b.png")});
  EXPECT_EQ(fail.exitCode, 1) << fail.out << fail.err;
  EXPECT_NE(fail.out.find("FAIL max=0.0117647 (3.0/255)"), std::string::npos) << fail.out;
  EXPECT_NE(fail.out.find("over=1 (0.3906%)"), std::string::npos) << fail.out;
  EXPECT_EQ(runCli({"diff", path("a.png"), path("b.png"), "--fail-percent", "1"}).exitCode, 0);
  EXPECT_EQ(runCli({"diff", path("a.png"), path("b.png"), "--fail", "3/255", "--fail-percent", "0"}).exitCode,
            0);
  EXPECT_EQ(runCli({"diff", path("a.png"), path("b.png"), "--fail", "0.005", "--fail-percent", "0"}).exitCode,
            1);
}

TEST_F(DiffCli, HeatMapIsWrittenAndShowsTheDifference) {
  CliRun r = runCli({"diff", path("a.png"), path("b.png"), "-o", path("heat.png")});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  auto heat = readImage(dir_ / "heat.png");
  ASSERT_TRUE(heat.ok()) << heat.error().message;
  auto lum = [&](int x, int y) { return heat->u8[heat->index(x, y, 0)] + heat->u8[heat->index(x, y, 1)]; };
  EXPECT_GT(lum(3, 4), 0) << "the differing pixel is not black";
  EXPECT_EQ(lum(10, 10), 0) << "an equal pixel is black";
}

TEST_F(DiffCli, BadInputIsOneLineExitTwo) {
  struct Case {
    std::vector<std::string> args;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {{"diff", path("a.png"), path("missing.png")}, "missing.png"},
      {{"diff", path("a.png"), path("small.png")}, "16x16"},
      {{"diff", path("a.png"), path("b.png"), "--fail", "-1"}, "--fail"},
      {{"diff", path("a.png"), path("b.png"), "--fail-percent", "150"}, "--fail-percent"},
      {{"diff", path("a.png"), path("b.png"), "-o", "/nonexistent-dir/heat.png"}, "/nonexistent-dir"},
  };
  for (const auto& c : cases) {
    CliRun r = runCli(c.args);
    EXPECT_EQ(r.exitCode, 2) << c.expect << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists("/nonexistent-dir/heat.png"));
}

} // namespace
} // namespace rtr::test
