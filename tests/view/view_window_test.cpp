// `rtr view` for real: the built CLI on a private Xvfb (tests/support/xvfb.h), through the window, the
// swapchain and the overlay. A --screenshot capture must equal `rtr render` of the same scene, camera,
// time and size within the golden metric; the backend toggle key must show the CPU reference's frame and
// then the difference image; resizing must survive validation (with synchronization validation) clean.
// Skips, saying why, only when the Xvfb binary is missing (or, per test, a shared glTF sample is).
#include "core/image_compare.h"
#include "core/image_io.h"
#include "support/golden.h"
#include "support/paths.h"
#include "support/run_cli.h"
#include "support/xvfb.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <optional>

namespace rtr::test {
namespace {

namespace fs = std::filesystem;

class ViewWindow : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    if (!Xvfb::binary().empty()) server_ = Xvfb::start(&why_);
  }
  static void TearDownTestSuite() { server_.reset(); }
  void SetUp() override {
    if (Xvfb::binary().empty()) GTEST_SKIP() << "Xvfb is not installed (Debian package xvfb)";
    ASSERT_TRUE(server_) << why_;
    display_.emplace(server_->display());
    dir_ = scratchDir("view", ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { display_.reset(); }

  // rtr view ARGS --validate: must exit 0 with nothing on stderr; returns the written screenshot.
  Image view(const std::vector<std::string>& args, const std::string& name) {
    std::vector<std::string> all = {"view"};
    all.insert(all.end(), args.begin(), args.end());
    const fs::path out = dir_ / name;
    all.insert(all.end(), {"--screenshot", out.string(), "--validate"});
    const CliRun r = runCli(all);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.errLines(), 0) << r.err;
    auto image = readImage(out);
    EXPECT_TRUE(image.ok()) << (image ? "" : image.error().message);
    return image ? *image : Image{};
  }
  // rtr render ARGS -o NAME.
  Image render(const std::vector<std::string>& args, const std::string& name) {
    std::vector<std::string> all = {"render"};
    all.insert(all.end(), args.begin(), args.end());
    const fs::path out = dir_ / name;
    all.insert(all.end(), {"-o", out.string()});
    const CliRun r = runCli(all);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    auto image = readImage(out);
    EXPECT_TRUE(image.ok()) << (image ? "" : image.error().message);
    return image ? *image : Image{};
  }

  static inline std::unique_ptr<Xvfb> server_;
  static inline std::string why_;
  std::optional<ScopedDisplay> display_;
  fs::path dir_;
};

std::string sceneFile(const std::string& name) {
  return (sourceDir() / "assets/scenes" / name).string();
}

// The share of pixels whose largest channel exceeds `level` (of 255).
double shareBrighterThan(const Image& im, int level) {
  long long n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      int m = 0;
      for (int c = 0; c < 3; ++c) m = std::max(m, int(im.u8[im.index(x, y, c)]));
      n += m > level;
    }
  return double(n) / double(std::max(1, im.width * im.height));
}

// Frames 0..30 at T + i/60 with T = 0.5: the last is at exactly t = 1.
TEST_F(ViewWindow, SceneJsonScreenshotEqualsRender) {
  const std::string scene = sceneFile("default.json");
  const Image shot =
      view({scene, "--width", "320", "--height", "180", "--time", "0.5", "--frames", "31"}, "view.png");
  const Image ref = render({scene, "--width", "320", "--height", "180", "--time", "1"}, "render.png");
  ASSERT_EQ(shot.width, 320);
  ASSERT_EQ(shot.height, 180);
  EXPECT_TRUE(imagesMatch(ref, shot, "view/default-json"));
  EXPECT_GT(shareBrighterThan(shot, 40), 0.2) << "the view should show the lit scene, not a clear colour";
}

TEST_F(ViewWindow, GltfScreenshotEqualsRenderAtTheSameTimeAndCamera) {
  const fs::path animated = sharedDir() / "gltf-samples/AnimatedTriangle/AnimatedTriangle.gltf";
  const fs::path cameras = sharedDir() / "gltf-samples/Cameras/Cameras.gltf";
  if (!fs::exists(animated) || !fs::exists(cameras))
    GTEST_SKIP() << "shared glTF samples absent: " << animated;
  // Animated: the triangle turns once a second, so a wrong time would show. 0.25 + 15/60 = 0.5 exactly.
  const Image a =
      view({animated.string(), "--width", "160", "--height", "120", "--time", "0.25", "--frames", "16"},
           "animated-view.png");
  const Image ar =
      render({animated.string(), "--width", "160", "--height", "120", "--time", "0.5"}, "animated.png");
  EXPECT_TRUE(imagesMatch(ar, a, "view/animated-triangle"));
  const Image a0 =
      render({animated.string(), "--width", "160", "--height", "120", "--time", "0"}, "animated0.png");
  auto moved = compareImages(a0, a, 2.0 / 255);
  ASSERT_TRUE(moved.ok());
  EXPECT_GT(moved->shareOver, 0.01) << "the animation should have moved the triangle";
  // The file's second camera (--camera 1), as rtr render picks it.
  const Image c =
      view({cameras.string(), "--width", "160", "--height", "120", "--camera", "1", "--samples", "4"},
           "cameras-view.png");
  const Image cr = render(
      {cameras.string(), "--width", "160", "--height", "120", "--camera", "1", "--samples", "4"}, "cam.png");
  EXPECT_TRUE(imagesMatch(cr, c, "view/cameras-1"));
}

// The window is resized before frame 2 (swapchain recreated); the last frame is rendered at the new size.
TEST_F(ViewWindow, ResizeSurvivesAndRendersAtTheNewSize) {
  const std::string scene = sceneFile("default.json");
  const Image shot =
      view({scene, "--width", "320", "--height", "180", "--frames", "4", "--resize-at", "2:400x300"},
           "resized.png");
  ASSERT_EQ(shot.width, 400);
  ASSERT_EQ(shot.height, 300);
  const Image ref = render({scene, "--width", "400", "--height", "300", "--time", "0.05"}, "render.png");
  EXPECT_TRUE(imagesMatch(ref, shot, "view/resized"));
}

// B once: the CPU reference's frame (equal to rtr render --backend cpu); twice: the difference heat map,
// nearly black where the backends agree (at most 1 % of pixels brighter than 64/255).
TEST_F(ViewWindow, BackendToggleKeyShowsCpuThenDifference) {
  const std::string scene = sceneFile("default.json");
  const std::vector<std::string> size = {"--width", "240", "--height", "135"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = {scene};
    a.insert(a.end(), size.begin(), size.end());
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const Image cpu = view(with({"--keys", "0:b"}), "cpu.png");
  const Image cpuRef = render(with({"--backend", "cpu"}), "cpu-render.png");
  EXPECT_TRUE(imagesMatch(cpuRef, cpu, "view/backend-cpu"));
  const Image diff = view(with({"--keys", "0:b,0:b"}), "diff.png");
  ASSERT_EQ(diff.width, 240);
  EXPECT_LE(shareBrighterThan(diff, 64), 0.01);
  EXPECT_LT(shareBrighterThan(diff, 40), shareBrighterThan(cpu, 40) / 4) << "the heat map is not the scene";
  const Image vulkan = view(with({"--keys", "0:b,0:b,0:b"}), "vulkan.png"); // back round to Vulkan
  EXPECT_TRUE(imagesMatch(render(with({}), "vulkan-render.png"), vulkan, "view/backend-vulkan-again"));
}

// F12 writes rtr-view-0000.png into the working directory (the capture: no overlay) besides --screenshot.
TEST_F(ViewWindow, F12WritesANumberedScreenshotInTheWorkingDirectory) {
  const fs::path old = fs::current_path();
  fs::current_path(dir_);
  const Image shot =
      view({sceneFile("default.json"), "--width", "160", "--height", "90", "--keys", "0:f12"}, "s.png");
  fs::current_path(old);
  auto f12 = readImage(dir_ / "rtr-view-0000.png");
  ASSERT_TRUE(f12.ok()) << f12.error().message;
  EXPECT_TRUE(imagesMatch(shot, *f12, "view/f12"));
}

TEST_F(ViewWindow, NoDisplayIsOneLineAndExitTwo) {
  ScopedDisplay none(std::nullopt);
  const fs::path out = dir_ / "never.png";
  const CliRun r = runCli({"view", sceneFile("default.json"), "--screenshot", out.string()});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err, "rtr view: no display: use rtr render, or run under xvfb-run\n");
  EXPECT_FALSE(fs::exists(out));
  // A bad file is reported as the file's problem, display or not (the scene loads before the window).
  const CliRun bad = runCli({"view", (dir_ / "missing.json").string()});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_EQ(bad.errLines(), 1) << bad.err;
  EXPECT_NE(bad.err.find("missing.json"), std::string::npos) << bad.err;
}

TEST_F(ViewWindow, BadInputIsOneLineExitTwoAndNoFile) {
  const fs::path out = dir_ / "never.png";
  const std::string scene = sceneFile("default.json");
  const std::vector<std::vector<std::string>> cases = {
      {"view", (dir_ / "missing.json").string(), "--screenshot", out.string()},
      {"view", scene, "--present", "sometimes", "--screenshot", out.string()},
      {"view", scene, "--keys", "x:b", "--screenshot", out.string()},
      {"view", scene, "--camera", "7", "--screenshot", out.string()},
      {"view", scene, "--frames", "0", "--screenshot", out.string()},
      {"view", scene, "--screenshot", (dir_ / "no-such-dir" / "x.png").string()},
  };
  for (const auto& args : cases) {
    const CliRun r = runCli(args);
    EXPECT_EQ(r.exitCode, 2) << args[2] << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_EQ(r.err.rfind("rtr view: ", 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

} // namespace
} // namespace rtr::test
