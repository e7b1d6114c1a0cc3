// The image report (tests/support/report.h): fragments and thumbnails carry the comparison's figures, and
// the page lists failures first. Each test records into its own scratch folder via RTR_REPORT_DIR, so
// these deliberate failures never reach the run's real report.
#include "core/image_io.h"
#include "support/golden.h"
#include "support/paths.h"
#include "support/report.h"

#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using rtr::Image;

namespace {

// 300x10: R alternates 0/200 by column (a 2x box average is 100), G = 50, B = 0, A = 255.
Image stripes() {
  Image im = Image::makeU8(300, 10);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      im.u8[im.index(x, y, 0)] = x % 2 ? 200 : 0;
      im.u8[im.index(x, y, 1)] = 50;
      im.u8[im.index(x, y, 3)] = 255;
    }
  return im;
}

std::vector<nlohmann::json> fragments(const fs::path& dir) {
  std::vector<nlohmann::json> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json") out.push_back(nlohmann::json::parse(std::ifstream(e.path())));
  return out;
}

class Report : public ::testing::Test {
protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    scratch_ = rtr::test::testOutputDir() / ("core-report-" + test);
    fs::remove_all(scratch_);
    setEnv("RTR_REPORT_DIR", (scratch_ / "report.d").string());
  }
  void TearDown() override {
    for (const auto& [name, value] : saved_)
      if (value.empty())
        ::unsetenv(name.c_str());
      else
        ::setenv(name.c_str(), value.c_str(), 1);
  }
  // Sets an environment variable for this test only.
  void setEnv(const std::string& name, const std::string& value) {
    if (!saved_.count(name)) saved_[name] = std::getenv(name.c_str()) ? std::getenv(name.c_str()) : "";
    ::setenv(name.c_str(), value.c_str(), 1);
  }
  fs::path dir() const { return scratch_ / "report.d"; }

  fs::path scratch_;
  std::map<std::string, std::string> saved_;
};

} // namespace

TEST_F(Report, ImagesMatchRecordsFiguresAndThumbnails) {
  const Image expected = stripes();
  Image actual = stripes();
  actual.u8[actual.index(101, 7, 1)] = 90; // one pixel, G off by 40 levels: 1 of 3000 over 2/255
  const auto r = rtr::test::imagesMatch(expected, actual, "stripes/one pixel", {2.0 / 255, 0.0});
  EXPECT_FALSE(r);
  EXPECT_NE(std::string(r.message()).find("over=1 "), std::string::npos) << r.message();

  const auto frags = fragments(dir());
  ASSERT_EQ(frags.size(), 1u);
  const auto& j = frags[0];
  EXPECT_EQ(j["test"], "Report.ImagesMatchRecordsFiguresAndThumbnails");
  EXPECT_EQ(j["label"], "stripes/one pixel");
  EXPECT_FALSE(j["passed"].get<bool>());
  EXPECT_EQ(j["stats"]["pixelsOver"], 1);
  EXPECT_NEAR(j["stats"]["maxAbs"].get<double>(), 40.0 / 255, 1e-12);
  EXPECT_NEAR(j["stats"]["shareOver"].get<double>(), 1.0 / 3000, 1e-12);
  EXPECT_NEAR(j["rule"]["threshold"].get<double>(), 2.0 / 255, 1e-12);

  // Thumbnails: 300 px wide shrinks by 2 to 150x5. The picture is box-averaged (R 0/200 -> 100); the
  // heat map keeps the differing pixel (101,7) visible in block (50,3), with red >= 128 (over threshold).
  auto thumb = [&](const char* what) {
    return rtr::readImage(dir() / j["thumbnails"][what].get<std::string>());
  };
  auto e = thumb("expected"), a = thumb("actual"), d = thumb("diff");
  ASSERT_TRUE(e && a && d);
  EXPECT_EQ(e->width, 150);
  EXPECT_EQ(e->height, 5);
  EXPECT_EQ(e->u8[e->index(10, 2, 0)], 100);
  EXPECT_EQ(a->u8[a->index(50, 3, 1)], 60); // (50 + 90 + 50 + 50) / 4
  EXPECT_GE(d->u8[d->index(50, 3, 0)], 128);
  EXPECT_EQ(d->u8[d->index(10, 2, 0)] + d->u8[d->index(10, 2, 1)] + d->u8[d->index(10, 2, 2)], 0);
}

TEST_F(Report, SizeMismatchIsRecordedAsAFailureWithoutADiff) {
  EXPECT_FALSE(rtr::test::imagesMatch(stripes(), Image::makeU8(4, 4), "sizes"));
  const auto frags = fragments(dir());
  ASSERT_EQ(frags.size(), 1u);
  EXPECT_FALSE(frags[0]["passed"].get<bool>());
  EXPECT_NE(frags[0]["error"].get<std::string>().find("sizes differ"), std::string::npos);
  EXPECT_FALSE(frags[0].contains("stats"));
  EXPECT_FALSE(frags[0]["thumbnails"].contains("diff"));
}

TEST_F(Report, RepeatedLabelsAndLookalikeNamesGetTheirOwnFiles) {
  const Image im = stripes();
  EXPECT_TRUE(rtr::test::imagesMatch(im, im, "a/b"));
  EXPECT_TRUE(rtr::test::imagesMatch(im, im, "a/b"));
  EXPECT_TRUE(rtr::test::imagesMatch(im, im, "a_b"));
  EXPECT_EQ(fragments(dir()).size(), 3u);
}

TEST_F(Report, FailuresComeFirstInThePage) {
  const Image im = stripes();
  Image other = stripes();
  other.u8[0] = 255;
  rtr::test::recordComparison({"A.passes", "first by name", &im, &im, rtr::DiffStats{}, "", {}, true});
  EXPECT_FALSE(rtr::test::imagesMatch(im, other, "changed", {0.0, 0.0}));
  std::ofstream(dir() / "broken.json") << "{ not json";

  const fs::path html = scratch_ / "report.html";
  auto rows = rtr::test::writeReport(dir(), html);
  ASSERT_TRUE(rows) << rows.error().message;
  EXPECT_EQ(*rows, 3);
  std::ifstream in(html);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("3 comparisons, 2 failed"), std::string::npos);
  const size_t broken = text.find("broken.json: not a comparison fragment");
  const size_t failing = text.find("Report.FailuresComeFirstInThePage");
  const size_t passing = text.find("A.passes");
  ASSERT_NE(broken, std::string::npos);
  ASSERT_NE(failing, std::string::npos);
  ASSERT_NE(passing, std::string::npos);
  EXPECT_LT(failing, passing); // failures first, although "A." sorts before "Report." by name
  EXPECT_LT(broken, passing);
  EXPECT_NE(text.find("<img src=\"report.d/"), std::string::npos); // relative to the page
}

TEST_F(Report, MatchesGoldenRecordsPassesAndMissingGoldens) {
  setEnv("RTR_SOURCE_DIR", (scratch_ / "src").string()); // a throw-away checkout
  setEnv("RTR_UPDATE_GOLDEN", "1");
  ASSERT_TRUE(rtr::test::matchesGolden(stripes(), "core-report/g"));
  EXPECT_FALSE(fs::exists(dir())); // recording a golden is not a comparison
  ::unsetenv("RTR_UPDATE_GOLDEN");
  EXPECT_TRUE(rtr::test::matchesGolden(stripes(), "core-report/g"));
  EXPECT_FALSE(rtr::test::matchesGolden(stripes(), "core-report/missing"));

  std::map<std::string, nlohmann::json> byLabel;
  for (const auto& j : fragments(dir())) byLabel[j["label"]] = j;
  ASSERT_EQ(byLabel.size(), 2u);
  const auto& pass = byLabel["core-report/g"];
  EXPECT_TRUE(pass["passed"].get<bool>());
  EXPECT_EQ(pass["stats"]["pixelsOver"], 0);
  EXPECT_TRUE(pass["stats"]["psnr"].is_null()); // identical: +inf
  EXPECT_EQ(pass["thumbnails"].size(), 3u);
  const auto& missing = byLabel["core-report/missing"];
  EXPECT_FALSE(missing["passed"].get<bool>());
  EXPECT_EQ(missing["error"], "missing golden tests/golden/core-report/missing.png");
  EXPECT_FALSE(missing["thumbnails"].contains("expected"));
  EXPECT_TRUE(missing["thumbnails"].contains("actual"));
}
