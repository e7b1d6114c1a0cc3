// Every single-file example shader in assets/playground/ rendered headless exactly as a user runs it,
// `rtr play FILE -o OUT.png --width 320 --height 180 --time 1 --validate` (UNORM target, alpha 1, user
// uniforms at the defaults their hints give), against its reviewed golden
// tests/golden/playground/<name>.png with the image tests' rule (<= 2/255 on >= 99.9 % of pixels).
// Going through the CLI keeps what users get under test: a golden made by engine code that skipped a
// step (user uniforms left at zero once gave black pictures) cannot hide here. A blank frame fails, and
// a new example without a golden fails (run with RTR_UPDATE_GOLDEN=1, then look at the picture).
#include "core/image_io.h"
#include "support/golden.h"
#include "support/image_checks.h"
#include "support/paths.h"
#include "support/run_cli.h"

#include <gtest/gtest.h>

namespace rtr::test {
namespace {

TEST(PlaygroundExamples, EveryExampleMatchesItsGolden) {
  int count = 0;
  const auto dir = scratchDir("playground-examples", "single-file");
  for (const auto& entry : std::filesystem::directory_iterator(sourceDir() / "assets" / "playground")) {
    if (entry.path().extension() != ".glsl") continue;
    ++count;
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(name);
    const auto out = dir / (name + ".png");
    const CliRun run = runCli({"play", entry.path().string(), "-o", out.string(), "--width", "320",
                               "--height", "180", "--time", "1", "--validate"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(run.err, "") << "validation messages or warnings";
    auto written = readImage(out);
    ASSERT_TRUE(written) << written.error().message;
    EXPECT_FALSE(looksBlank(*written, 0.02)) << "a flat picture is a pipeline that drew nothing";
    EXPECT_TRUE(matchesGolden(*written, "playground/" + name, {}, "lavapipe (rtr play, headless)"));
  }
  EXPECT_GE(count, 3) << "assets/playground/ holds the examples";
}

} // namespace
} // namespace rtr::test
