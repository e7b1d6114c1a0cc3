// Windowed `rtr play` in every mode on a private Xvfb, through the CLI: multipass programs (a directory
// with buffer feedback, a multipass directory with a channels.json, a JSON with an image channel) and an
// effect file (full-pipeline mode) give screenshots equal to the headless `rtr play -o` bytes at the same
// size and frame count, validation-clean (--validate, empty stderr); user uniforms take the file's
// defaults in both; scripted keys reach the keyboard texture; --screenshot-ui adds the overlay to the
// capture only where the overlay is; bad files are one line and exit 2 before any window opens.
#include "core/image_io.h"
#include "support/paths.h"
#include "support/run_cli.h"
#include "window_fixture.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>

namespace rtr::test {
namespace {

namespace fs = std::filesystem;

std::string example(const std::string& name) {
  return (sourceDir() / "assets/playground" / name).string();
}

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// `rtr play FILE -o OUT` (the reference a screenshot must equal byte for byte).
std::string headless(const fs::path& out, const std::string& file, const std::vector<std::string>& opts) {
  const CliRun r = runCli(with({"play", file, "-o", out.string()}, opts));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return readBytes(out);
}

CliRun windowed(const fs::path& out, const std::string& file, const std::vector<std::string>& opts) {
  return runCli(with({"play", file, "--screenshot", out.string(), "--validate"}, opts));
}

// The RGBA8 pixel at (x, y) from the top-left of a PNG.
std::array<int, 4> pixel(const fs::path& png, int x, int y) {
  auto img = readImage(png);
  if (!img || img->type != PixelType::U8) return {-1, -1, -1, -1};
  const size_t i = (size_t(y) * size_t(img->width) + size_t(x)) * 4;
  return {img->u8[i], img->u8[i + 1], img->u8[i + 2], img->u8[i + 3]};
}

using PlayModesTest = XvfbSuite;

TEST_F(PlayModesTest, MultipassScreenshotsEqualHeadlessBytes) {
  // game_of_life: Buffer A reads itself (6 frames of feedback); blur: two buffers and Common from a
  // directory's channels.json; texture_filter.json: an image channel from a JSON.
  for (const std::string name : {"game_of_life", "blur", "texture_filter.json"}) {
    const fs::path dir = scratchDir("window_modes", "multipass_" + fs::path(name).stem().string());
    const std::vector<std::string> opts = {"--width", "240", "--height", "135", "--frames", "6"};
    const std::string want = headless(dir / "headless.png", example(name), opts);
    ASSERT_FALSE(want.empty()) << name;
    const CliRun r = windowed(dir / "shot.png", example(name), opts);
    ASSERT_EQ(r.exitCode, 0) << name << ": " << r.err;
    EXPECT_EQ(r.err, "") << name; // zero validation messages, no warnings
    EXPECT_EQ(readBytes(dir / "shot.png"), want) << name;
  }
}

TEST_F(PlayModesTest, EffectScreenshotEqualsHeadlessBytesInUnormAndSrgb) {
  for (const std::string format : {"unorm", "srgb"}) {
    const fs::path dir = scratchDir("window_modes", "effect_" + format);
    const std::vector<std::string> opts = {"--width",  "256", "--height", "160",
                                           "--frames", "3",   "--format", format};
    const std::string file = example("effects/exploded.json");
    const std::string want = headless(dir / "headless.png", file, opts);
    ASSERT_FALSE(want.empty());
    const CliRun r = windowed(dir / "shot.png", file, opts);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "") << format;
    EXPECT_EQ(readBytes(dir / "shot.png"), want) << format;
  }
}

TEST_F(PlayModesTest, UserUniformDefaultsReachTheWindowAndHeadlessAlike) {
  const fs::path dir = scratchDir("window_modes", "uniforms");
  // tint's hinted default (1, 0.6, 0.2) is exactly 255, 153, 51 in 8 bits; gain defaults to 1.
  writeText(dir / "tint.glsl", "uniform vec3 tint;  // color 1.0, 0.6, 0.2\n"
                               "uniform float gain; // 0.0, 2.0, 1.0\n"
                               "void mainImage(out vec4 c, in vec2 p) { c = vec4(tint * gain, 1.0); }\n");
  const std::vector<std::string> opts = {"--width", "64", "--height", "32", "--frames", "2"};
  const std::string want = headless(dir / "headless.png", (dir / "tint.glsl").string(), opts);
  const CliRun r = windowed(dir / "shot.png", (dir / "tint.glsl").string(), opts);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(readBytes(dir / "shot.png"), want);
  const auto px = pixel(dir / "shot.png", 40, 20);
  EXPECT_NEAR(px[0], 255, 1);
  EXPECT_NEAR(px[1], 153, 1);
  EXPECT_NEAR(px[2], 51, 1);
}

TEST_F(PlayModesTest, ScriptedKeysReachTheKeyboardTexture) {
  const fs::path dir = scratchDir("window_modes", "keyboard");
  writeText(dir / "image.glsl",
            "void mainImage(out vec4 c, in vec2 p) {\n"
            "  float toggled = texelFetch(iChannel0, ivec2(65, 2), 0).x; // 'A' toggled\n"
            "  float pressed = texelFetch(iChannel0, ivec2(66, 1), 0).x; // 'B' went down this frame\n"
            "  c = vec4(toggled, pressed, 0.0, 1.0);\n"
            "}\n");
  writeText(dir / "prog.json", R"({"image": {"file": "image.glsl", "channels": [{"keyboard": true}]}})");
  const std::string prog = (dir / "prog.json").string();
  const std::vector<std::string> opts = {"--width", "32", "--height", "16", "--frames", "4", "--no-ui"};
  // No keys: the keyboard reads 0 and the window equals headless.
  const std::string want = headless(dir / "headless.png", prog, opts);
  CliRun r = windowed(dir / "none.png", prog, opts);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(readBytes(dir / "none.png"), want);
  EXPECT_EQ(pixel(dir / "none.png", 5, 5)[0], 0);
  // A pressed at frame 1 (toggled from then on), B at frame 3 (the screenshot frame): both read 1.
  ::setenv("RTR_PLAY_KEYS", "1:a,3:b", 1);
  r = windowed(dir / "keys.png", prog, opts);
  ::unsetenv("RTR_PLAY_KEYS");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto px = pixel(dir / "keys.png", 5, 5);
  EXPECT_EQ(px[0], 255);
  EXPECT_EQ(px[1], 255);
}

TEST_F(PlayModesTest, ScreenshotUiAddsTheOverlayOnlyWhereItIs) {
  const fs::path dir = scratchDir("window_modes", "screenshot_ui");
  const std::vector<std::string> opts = {"--width", "400", "--height", "300", "--frames", "2"};
  const std::string file = example("game_of_life");
  ASSERT_FALSE(headless(dir / "headless.png", file, opts).empty());
  const CliRun r = windowed(dir / "ui.png", file, with(opts, {"--screenshot-ui"}));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  auto plain = readImage(dir / "headless.png");
  auto ui = readImage(dir / "ui.png");
  ASSERT_TRUE(plain && ui);
  ASSERT_EQ(ui->width, plain->width);
  ASSERT_EQ(ui->height, plain->height);
  // The status box sits at the top-left (8, 8) and is well under 200 px tall: the bottom 80 rows are the
  // frame's bytes, the box's corner region is not.
  const size_t row = size_t(plain->width) * 4;
  const size_t bottom = size_t(plain->height - 80) * row;
  EXPECT_TRUE(std::equal(ui->u8.begin() + long(bottom), ui->u8.end(), plain->u8.begin() + long(bottom)));
  int differing = 0;
  for (int y = 8; y < 40; ++y)
    for (int x = 8; x < 200; ++x) {
      const size_t i = size_t(y) * row + size_t(x) * 4;
      differing +=
          !std::equal(ui->u8.begin() + long(i), ui->u8.begin() + long(i) + 3, plain->u8.begin() + long(i));
    }
  EXPECT_GT(differing, 500) << "the overlay box (about 190x32 px there) should change most of its pixels";
}

TEST_F(PlayModesTest, BadFilesInTheWindowAreOneLineAndExit2) {
  const fs::path dir = scratchDir("window_modes", "bad_files");
  writeText(dir / "bad.json", R"({"image": {"file": "image.glsl", "channels": [{"buffer": "E"}]}})");
  writeText(dir / "bad_effect.json", R"({"vertex": "missing.vert.glsl", "fragment": 3})");
  for (const fs::path& bad : {dir / "bad.json", dir / "bad_effect.json", dir / "missing.json"}) {
    const CliRun r = windowed(dir / "shot.png", bad.string(), {"--frames", "2"});
    EXPECT_EQ(r.exitCode, 2) << bad;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_EQ(r.err.rfind("rtr play: " + bad.string(), 0), 0u) << r.err; // names the file first
    EXPECT_FALSE(fs::exists(dir / "shot.png"));
  }
  // Interactive (no --screenshot) refuses the same way, before a window opens.
  const CliRun i = runCli({"play", (dir / "bad.json").string()});
  EXPECT_EQ(i.exitCode, 2);
  EXPECT_EQ(i.errLines(), 1) << i.err;
}

TEST_F(PlayModesTest, ACompileErrorInTheWindowQuotesTheLineAndExits2) {
  const fs::path dir = scratchDir("window_modes", "compile_error");
  writeText(dir / "image.glsl", "void mainImage(out vec4 c, in vec2 p) {\n  c = vec4(nope);\n}\n");
  const CliRun r = windowed(dir / "shot.png", dir.string(), {"--frames", "2"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("image.glsl:2:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 error, nothing written"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "shot.png"));
}

} // namespace
} // namespace rtr::test
