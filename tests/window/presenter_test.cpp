// The Presenter in-process on a private Xvfb: what a capture (read back before the overlay) holds for
// frames smaller, larger and equal to the window, float frames, the swapchain recreation on resize, and
// validation (with synchronization validation) staying silent through all of it.
#include "platform/presenter.h"
#include "platform/window.h"
#include "vk/context.h"
#include "window_fixture.h"

#include <vulkan/vulkan.h>

namespace rtr::test {
namespace {

struct Rig {
  std::unique_ptr<platform::Window> window;
  std::unique_ptr<vk::Context> ctx;
  std::unique_ptr<platform::Presenter> presenter;
};

Rig makeRig(int w, int h, platform::PresentMode mode = platform::PresentMode::Fifo) {
  Rig r;
  auto window = platform::Window::create({"presenter test", w, h});
  EXPECT_TRUE(window.ok()) << (window ? "" : window.error().message);
  if (!window) return r;
  r.window = std::move(*window);
  auto ctx = vk::Context::create(
      {"", true, platform::Window::requiredInstanceExtensions(), {VK_KHR_SWAPCHAIN_EXTENSION_NAME}});
  EXPECT_TRUE(ctx.ok()) << (ctx ? "" : ctx.error().message);
  if (!ctx) return r;
  r.ctx = std::move(*ctx);
  auto p = platform::Presenter::create(*r.ctx, *r.window, {mode, 2});
  EXPECT_TRUE(p.ok()) << (p ? "" : p.error().message);
  if (p) r.presenter = std::move(*p);
  return r;
}

// A frame whose every pixel is distinct: (x, y, x^y, 255).
Image pattern(int w, int h) {
  Image im = Image::makeU8(w, h, false);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      im.u8[im.index(x, y, 0)] = uint8_t(x);
      im.u8[im.index(x, y, 1)] = uint8_t(y);
      im.u8[im.index(x, y, 2)] = uint8_t(x ^ y);
      im.u8[im.index(x, y, 3)] = 255;
    }
  return im;
}

// Pixels of `shot` that differ from the expectation: `frame` inside it, opaque black outside.
int mismatches(const Image& shot, const Image& frame) {
  int bad = 0;
  for (int y = 0; y < shot.height; ++y)
    for (int x = 0; x < shot.width; ++x)
      for (int c = 0; c < 4; ++c) {
        const bool inside = x < frame.width && y < frame.height;
        const uint8_t want = inside ? frame.u8[frame.index(x, y, c)] : (c == 3 ? 255 : 0);
        bad += shot.u8[shot.index(x, y, c)] != want;
      }
  return bad;
}

using PresenterTest = XvfbSuite;

TEST_F(PresenterTest, CaptureOfAnEqualFrameIsTheFrameExactly) {
  Rig r = makeRig(160, 90);
  ASSERT_TRUE(r.presenter);
  EXPECT_EQ(r.presenter->extent().width, 160u);
  EXPECT_EQ(r.presenter->extent().height, 90u);
  const Image frame = pattern(160, 90);
  for (int i = 0; i < 4; ++i) { // a few frames so every frame slot is used, then capture
    r.window->pollEvents();
    auto shot = r.presenter->present(frame, nullptr, i == 3);
    ASSERT_TRUE(shot.ok()) << shot.error().message;
    if (i < 3)
      EXPECT_TRUE(shot->empty()); // no capture asked: nothing read back
    else {
      ASSERT_EQ(shot->width, 160);
      ASSERT_EQ(shot->height, 90);
      EXPECT_EQ(mismatches(*shot, frame), 0);
    }
  }
  ASSERT_TRUE(r.presenter->waitIdle().ok());
  EXPECT_TRUE(r.ctx->messages().empty()) << r.ctx->messages().front();
}

TEST_F(PresenterTest, ItsOwnPassIsTimedOnceAFrameSlotComesRound) {
  Rig r = makeRig(160, 90);
  ASSERT_TRUE(r.presenter);
  EXPECT_FALSE(r.presenter->lastPassMilliseconds()) << "nothing is known before a submission completed";
  const Image frame = pattern(160, 90);
  for (int i = 0; i < r.presenter->framesInFlight() + 1; ++i) {
    r.window->pollEvents();
    ASSERT_TRUE(r.presenter->present(frame, nullptr, false).ok());
  }
  const auto ms = r.presenter->lastPassMilliseconds();
  ASSERT_TRUE(ms) << "lavapipe's queue has timestamps";
  EXPECT_GT(*ms, 0.0);
  EXPECT_LT(*ms, 10000.0);
  ASSERT_TRUE(r.presenter->waitIdle().ok());
  EXPECT_TRUE(r.ctx->messages().empty()) << r.ctx->messages().front();
}

TEST_F(PresenterTest, SmallerFrameIsLetterboxedBlackAndLargerIsClipped) {
  Rig r = makeRig(120, 80);
  ASSERT_TRUE(r.presenter);
  auto small = r.presenter->present(pattern(50, 30), nullptr, true);
  ASSERT_TRUE(small.ok()) << small.error().message;
  ASSERT_EQ(small->width, 120);
  EXPECT_EQ(mismatches(*small, pattern(50, 30)), 0);
  const Image big = pattern(200, 100);
  auto clipped = r.presenter->present(big, nullptr, true);
  ASSERT_TRUE(clipped.ok()) << clipped.error().message;
  ASSERT_EQ(clipped->width, 120);
  ASSERT_EQ(clipped->height, 80);
  EXPECT_EQ(mismatches(*clipped, big), 0); // every capture pixel is the big frame's at the same place
  ASSERT_TRUE(r.presenter->waitIdle().ok());
  EXPECT_TRUE(r.ctx->messages().empty()) << r.ctx->messages().front();
}

TEST_F(PresenterTest, FloatFramesAreClampedAndRoundedNotEncoded) {
  Rig r = makeRig(4, 1);
  ASSERT_TRUE(r.presenter);
  Image f = Image::makeF32(4, 1);
  const float values[4] = {-0.5f, 0.5f, 1.0f / 255.0f * 10.4f, 3.0f};
  for (int x = 0; x < 4; ++x)
    for (int c = 0; c < 4; ++c) f.f32[f.index(x, 0, c)] = c == 3 ? 1.0f : values[x];
  auto shot = r.presenter->present(f, nullptr, true);
  ASSERT_TRUE(shot.ok()) << shot.error().message;
  ASSERT_EQ(shot->width, 4);
  const int want[4] = {0, 128, 10, 255}; // 0.5*255 = 127.5 rounds to 128; no sRGB encode (would be 188)
  for (int x = 0; x < 4; ++x) EXPECT_EQ(int(shot->u8[shot->index(x, 0, 0)]), want[x]) << "pixel " << x;
  ASSERT_TRUE(r.presenter->waitIdle().ok());
  EXPECT_TRUE(r.ctx->messages().empty()) << r.ctx->messages().front();
}

TEST_F(PresenterTest, ResizeRecreatesTheSwapchainAtTheNewSizeWithoutValidationMessages) {
  Rig r = makeRig(160, 90);
  ASSERT_TRUE(r.presenter);
  const Image frame = pattern(256, 256);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(r.presenter->present(frame, nullptr, false).ok());
  const int before = r.presenter->recreations();
  r.window->setSize(220, 130);
  r.window->pollEvents();
  ASSERT_EQ(r.window->framebufferSize(), glm::ivec2(220, 130));
  Image shot;
  for (int i = 0; i < 3; ++i) {
    auto s = r.presenter->present(frame, nullptr, i == 2);
    ASSERT_TRUE(s.ok()) << s.error().message;
    if (i == 2) shot = *s;
  }
  EXPECT_GE(r.presenter->recreations(), before + 1);
  EXPECT_EQ(r.presenter->extent().width, 220u);
  EXPECT_EQ(r.presenter->extent().height, 130u);
  ASSERT_EQ(shot.width, 220);
  ASSERT_EQ(shot.height, 130);
  EXPECT_EQ(mismatches(shot, frame), 0);
  ASSERT_TRUE(r.presenter->waitIdle().ok());
  EXPECT_TRUE(r.ctx->messages().empty()) << r.ctx->messages().front();
}

TEST(PresentModeTest, ParsesTheThreeNamesAndRejectsOthersWithOneLine) {
  EXPECT_EQ(*platform::parsePresentMode("fifo"), platform::PresentMode::Fifo);
  EXPECT_EQ(*platform::parsePresentMode("mailbox"), platform::PresentMode::Mailbox);
  EXPECT_EQ(*platform::parsePresentMode("immediate"), platform::PresentMode::Immediate);
  auto bad = platform::parsePresentMode("vsync");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "--present vsync: expected fifo, mailbox or immediate");
}

TEST(WindowTest, NoDisplayIsTheOneLineError) {
  ScopedDisplay none(std::nullopt);
  auto w = platform::Window::create({});
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.error().message, "no display: use rtr render, or run under xvfb-run");
}

} // namespace
} // namespace rtr::test
