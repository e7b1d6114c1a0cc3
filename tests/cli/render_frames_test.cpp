// `rtr render --time T` and `--frames START:END:STEP -o pattern`: an animated glTF sample (Khronos
// AnimatedTriangle, a triangle rotating about z; skipped when ../shared/gltf-samples is absent) rendered as a
// sequence and at single times; bad ranges and patterns are one line, exit 2, and no file.
#include "support/paths.h"
#include "support/run_cli.h"

#include <fstream>
#include <gtest/gtest.h>
#include <iterator>

namespace rtr::test {
namespace {

namespace fs = std::filesystem;

fs::path animatedTriangle() {
  return sharedDir() / "gltf-samples" / "AnimatedTriangle" / "AnimatedTriangle.gltf";
}

std::vector<std::string> small(std::vector<std::string> a) {
  for (const char* s : {"--width", "96", "--height", "64"}) a.push_back(s);
  return a;
}

// Frames 0, 0.25, 0.5 s go to out_00.png, out_01.png, out_02.png; the rotation makes them differ; and a
// single render at --time 0.25 is byte-identical to frame 1 (the same pose, the same pipeline).
TEST(RenderFrames, SequenceWritesNumberedFilesThatMatchSingleTimes) {
  if (!fs::exists(animatedTriangle())) GTEST_SKIP() << "glTF sample not found: " << animatedTriangle();
  const fs::path dir = scratchDir("cli", "render-frames");
  for (const char* backend : {"vulkan", "cpu"}) {
    const std::string pattern = (dir / (std::string(backend) + "_%02d.png")).string();
    CliRun seq = runCli(small({"render", animatedTriangle().string(), "-o", pattern, "--frames", "0:0.5:0.25",
                               "--backend", backend}));
    ASSERT_EQ(seq.exitCode, 0) << seq.err;
    EXPECT_TRUE(seq.err.empty()) << seq.err;
    std::vector<std::string> frames;
    for (int k = 0; k < 3; ++k) {
      const fs::path f = dir / (std::string(backend) + "_0" + std::to_string(k) + ".png");
      ASSERT_TRUE(fs::exists(f)) << f;
      frames.push_back(readBytes(f));
    }
    EXPECT_FALSE(fs::exists(dir / (std::string(backend) + "_03.png"))) << "END 0.5 is the last frame";
    EXPECT_NE(frames[0], frames[1]) << backend << ": the triangle rotates between t = 0 and 0.25";
    EXPECT_NE(frames[1], frames[2]) << backend;
    const fs::path single = dir / (std::string(backend) + "-single.png");
    CliRun one = runCli(small({"render", animatedTriangle().string(), "-o", single.string(), "--time", "0.25",
                               "--backend", backend}));
    ASSERT_EQ(one.exitCode, 0) << one.err;
    EXPECT_EQ(readBytes(single), frames[1]) << backend << ": --time 0.25 differs from frame 1 of 0:0.5:0.25";
  }
}

struct BadFrames {
  std::string name;
  std::vector<std::string> args; // after "render SCENE -o"
  std::string output;            // file name in the scratch dir
  std::string expectInErr;
};

void PrintTo(const BadFrames& b, std::ostream* os) {
  *os << b.name;
}

class RenderFramesBadInput : public ::testing::TestWithParam<BadFrames> {};

TEST_P(RenderFramesBadInput, OneLineExitTwoNoFile) {
  const BadFrames& c = GetParam();
  const fs::path dir = scratchDir("cli", "render-frames-" + c.name);
  writeText(dir / "cube.json", R"({ "objects": [ { "mesh": { "type": "cube" } } ] })");
  std::vector<std::string> args = {"render", (dir / "cube.json").string(), "-o", (dir / c.output).string()};
  args.insert(args.end(), c.args.begin(), c.args.end());
  CliRun r = runCli(small(args));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find(c.expectInErr), std::string::npos) << r.err;
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".png") << e.path();
}

INSTANTIATE_TEST_SUITE_P(
    Cli, RenderFramesBadInput,
    ::testing::Values(
        BadFrames{"not_a_range", {"--frames", "abc"}, "o_%02d.png", "START:END:STEP"},
        BadFrames{"two_parts", {"--frames", "0:1"}, "o_%02d.png", "START:END:STEP"},
        BadFrames{"zero_step", {"--frames", "0:1:0"}, "o_%02d.png", "STEP must be positive"},
        BadFrames{"backwards", {"--frames", "2:1:0.5"}, "o_%02d.png", "END must not be before START"},
        BadFrames{"too_many", {"--frames", "0:1000:0.001"}, "o_%02d.png", "more than 100000 frames"},
        BadFrames{"no_number", {"--frames", "0:1:0.5"}, "out.png", "exactly one frame number"},
        BadFrames{"two_numbers", {"--frames", "0:1:0.5"}, "o_%d_%d.png", "exactly one frame number"},
        BadFrames{"bad_conversion", {"--frames", "0:1:0.5"}, "o_%s.png", "only %d or %0Nd"},
        BadFrames{
            "time_and_frames", {"--frames", "0:1:0.5", "--time", "1"}, "o_%02d.png", "exclude each other"},
        BadFrames{"time_nan", {"--time", "nan"}, "out.png", "--time"}),
    [](const ::testing::TestParamInfo<BadFrames>& i) { return i.param.name; });

} // namespace
} // namespace rtr::test
