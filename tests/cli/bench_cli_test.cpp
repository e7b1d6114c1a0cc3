// `rtr bench spheres` as a user runs it, for what can fail without timing anything: the frame the engine
// benchmarks (--png) must be the raw-Vulkan program's frame (--raw-png) within 2/255 on >= 99.9 % of pixels,
// so that the ratio engine/raw compares equal work (docs/performance.md); and bad options fail with one
// line, exit 2, before anything is written. Small frames, one timed frame: this checks pixels, not speed.
#include "core/image_compare.h"
#include "core/image_io.h"
#include "support/golden.h"
#include "support/run_cli.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <string>

namespace rtr::test {
namespace {

namespace fs = std::filesystem;

struct BenchCase {
  const char* variant;
  int samples;
};

class BenchFrames : public ::testing::TestWithParam<BenchCase> {};

TEST_P(BenchFrames, EngineFrameEqualsTheRawProgramsFrame) {
  const BenchCase& c = GetParam();
  const std::string name = std::string(c.variant) + "-" + std::to_string(c.samples) + "x";
  const fs::path dir = scratchDir("cli", "bench-" + name);
  const fs::path engine = dir / "engine.png", raw = dir / "raw.png";
  const CliRun r = runCli({"bench",         "spheres",    "--n",       "8",
                           "--variant",     c.variant,    "--samples", std::to_string(c.samples),
                           "--width",       "320",        "--height",  "180",
                           "--frames",      "1",          "--warmup",  "0",
                           "--compare-raw", "--validate", "--png",     engine.string(),
                           "--raw-png",     raw.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("\"ratio_engine_over_raw\""), std::string::npos) << r.out;
  auto a = readImage(engine);
  auto b = readImage(raw);
  ASSERT_TRUE(a.ok()) << a.error().message;
  ASSERT_TRUE(b.ok()) << b.error().message;
  ASSERT_EQ(a->width, 320);
  ASSERT_EQ(a->height, 180);
  // Not the clear colour alone: the grid of orange spheres is there (the spec's clear stores 63).
  long sphere = 0;
  for (int y = 0; y < a->height; ++y)
    for (int x = 0; x < a->width; ++x) sphere += a->u8[a->index(x, y, 0)] > 100;
  EXPECT_GT(sphere, a->width * a->height / 10) << "the engine's frame shows no spheres";
  EXPECT_TRUE(imagesMatch(*b, *a, "bench/spheres-" + name, GoldenRule{2.0 / 255, 0.001}));
}

INSTANTIATE_TEST_SUITE_P(, BenchFrames,
                         // Both variants and both sample counts, in two runs (each creates two devices
                         // under validation; the other two pairings measured equal too, docs/performance.md).
                         ::testing::Values(BenchCase{"instanced", 1}, BenchCase{"draws", 4}),
                         [](const ::testing::TestParamInfo<BenchCase>& info) {
                           return std::string(info.param.variant) + "_" + std::to_string(info.param.samples) +
                                  "x";
                         });

TEST(BenchCli, BadFrameOptionsFailWithOneLineAndWriteNothing) {
  const fs::path dir = scratchDir("cli", "bench-bad");
  const std::string png = (dir / "out.png").string();
  const std::vector<std::vector<std::string>> cases = {
      {"--raw-png", png},                                    // needs --compare-raw
      {"--png", (dir / "no-such-dir" / "out.png").string()}, // folder missing
      {"--png", (dir / "out.xyz").string()},                 // unknown extension
      {"--compare-raw", "--png", png, "--raw-png", png},     // the same file twice
      {"--width", "0", "--png", png},                        // size out of range
  };
  for (const auto& extra : cases) {
    std::vector<std::string> args = {"bench", "spheres", "--n", "8", "--frames", "1", "--warmup", "0"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliRun r = runCli(args);
    EXPECT_EQ(r.exitCode, 2) << extra.front() << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_FALSE(fs::exists(png)) << extra.front();
  }
}

} // namespace
} // namespace rtr::test
