// Windowed `rtr play` on a private Xvfb, through the CLI: the screenshot of frame N as the window showed
// it equals the headless `rtr play -o` bytes (same size, frames, clock), with and without the overlay, in
// every offered present mode, through a resize (validation with synchronization validation silent), and
// the no-display and bad-option lines.
#include "support/paths.h"
#include "support/run_cli.h"
#include "window_fixture.h"

#include <cstdlib>
#include <filesystem>

namespace rtr::test {
namespace {

namespace fs = std::filesystem;

std::string example(const std::string& name) {
  return (sourceDir() / "assets/playground" / name).string();
}

// `rtr play FILE -o OUT` with the same options (the reference a screenshot must equal byte for byte).
std::string headless(const fs::path& dir, const std::string& file, const std::vector<std::string>& opts) {
  const fs::path out = dir / "headless.png";
  std::vector<std::string> args = {"play", file, "-o", out.string()};
  args.insert(args.end(), opts.begin(), opts.end());
  const CliRun r = runCli(args);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return readBytes(out);
}

CliRun windowed(const fs::path& out, const std::string& file, const std::vector<std::string>& opts) {
  std::vector<std::string> args = {"play", file, "--screenshot", out.string(), "--validate"};
  args.insert(args.end(), opts.begin(), opts.end());
  return runCli(args);
}

using PlayWindowTest = XvfbSuite;

TEST_F(PlayWindowTest, ScreenshotEqualsHeadlessBytesWithTheOverlayOn) {
  const fs::path dir = scratchDir("window", "screenshot_overlay");
  const std::vector<std::string> opts = {"--width", "320", "--height", "180", "--frames", "5"};
  const std::string want = headless(dir, example("gradient.glsl"), opts);
  ASSERT_FALSE(want.empty());
  const CliRun r = windowed(dir / "shot.png", example("gradient.glsl"), opts);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, ""); // no validation message, no warning
  EXPECT_EQ(readBytes(dir / "shot.png"), want);
}

TEST_F(PlayWindowTest, ScreenshotEqualsHeadlessWithoutUiInSrgbAndFloatFormats) {
  for (const std::string format : {"srgb", "float"}) {
    const fs::path dir = scratchDir("window", "screenshot_" + format);
    const std::vector<std::string> opts = {"--width", "200",    "--height", "120",      "--frames",
                                           "3",       "--time", "1.5",      "--format", format};
    const std::string want = headless(dir, example("sdf_raymarch.glsl"), opts);
    std::vector<std::string> noUi = opts;
    noUi.push_back("--no-ui");
    const CliRun r = windowed(dir / "shot.png", example("sdf_raymarch.glsl"), noUi);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(readBytes(dir / "shot.png"), want) << format;
  }
}

TEST_F(PlayWindowTest, ResizeDuringTheRunRecreatesTheSwapchainAndFollowsTheNewSize) {
  const fs::path dir = scratchDir("window", "resize");
  ::setenv("RTR_PLAY_RESIZE_AT", "3:400x240", 1);
  const CliRun r = windowed(dir / "shot.png", example("clock.glsl"),
                            {"--width", "320", "--height", "180", "--frames", "8"});
  ::unsetenv("RTR_PLAY_RESIZE_AT");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, ""); // zero validation messages through the recreation and the exit
  // The pass follows the framebuffer, so frame 7 is the headless frame 7 at the new size.
  const std::string want =
      headless(dir, example("clock.glsl"), {"--width", "400", "--height", "240", "--frames", "8"});
  EXPECT_EQ(readBytes(dir / "shot.png"), want);
}

TEST_F(PlayWindowTest, MailboxAndImmediateWhenOfferedGiveTheSameScreenshot) {
  const fs::path dir = scratchDir("window", "present_modes");
  const std::vector<std::string> opts = {"--width", "160", "--height", "90", "--frames", "4"};
  const std::string want = headless(dir, example("gradient.glsl"), opts);
  int ran = 0;
  for (const std::string mode : {"fifo", "mailbox", "immediate"}) {
    std::vector<std::string> o = opts;
    o.insert(o.end(), {"--present", mode});
    const fs::path shot = dir / (mode + ".png");
    const CliRun r = windowed(shot, example("gradient.glsl"), o);
    if (r.exitCode == 2 && r.err.find("not offered by this window surface (offered: ") != std::string::npos) {
      EXPECT_NE(mode, "fifo") << "fifo must always be offered";
      EXPECT_EQ(r.errLines(), 1) << r.err;
      EXPECT_FALSE(fs::exists(shot));
      continue;
    }
    ASSERT_EQ(r.exitCode, 0) << mode << ": " << r.err;
    EXPECT_EQ(r.err, "") << mode;
    EXPECT_EQ(readBytes(shot), want) << mode;
    ++ran;
  }
  EXPECT_GE(ran, 1);
}

TEST_F(PlayWindowTest, BadPresentModeIsOneLineAndWritesNothing) {
  const fs::path dir = scratchDir("window", "bad_present");
  const CliRun r = windowed(dir / "shot.png", example("gradient.glsl"), {"--present", "vsync"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err, "rtr play: --present vsync: expected fifo, mailbox or immediate\n");
  EXPECT_FALSE(fs::exists(dir / "shot.png"));
}

TEST(PlayWindowNoDisplayTest, WithoutDisplayTheExactLineAndExit2) {
  const fs::path dir = scratchDir("window", "no_display");
  ScopedDisplay none(std::nullopt);
  const CliRun r = windowed(dir / "shot.png", example("gradient.glsl"), {"--frames", "2"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err, "rtr play: no display: use rtr render, or run under xvfb-run\n");
  EXPECT_FALSE(fs::exists(dir / "shot.png"));
  // Interactive (no --screenshot) says the same.
  const CliRun i = runCli({"play", example("gradient.glsl")});
  EXPECT_EQ(i.exitCode, 2);
  EXPECT_EQ(i.err, "rtr play: no display: use rtr render, or run under xvfb-run\n");
}

} // namespace
} // namespace rtr::test
