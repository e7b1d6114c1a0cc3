#include "app/frame_loop.h"

#include "core/image_io.h"

#include <GLFW/glfw3.h>
#include <chrono>
#include <cstdio>
#include <filesystem>

namespace rtr::app {
namespace {

using Clock = std::chrono::steady_clock;

// F12's file: the first "<prefix>-NNNN.png" that does not exist in the working directory.
std::string nextFreeImageName(const std::string& prefix) {
  for (int i = 0; i < 10000; ++i) {
    char number[8];
    std::snprintf(number, sizeof number, "%04d", i);
    const std::string name = prefix + "-" + number + ".png";
    if (!std::filesystem::exists(name)) return name;
  }
  return prefix + "-9999.png"; // ten thousand screenshots: overwrite the last
}

struct LoopState {
  int frame = 0;
  int keysFor = -1; // the frame whose scripted keys were added (a frame may take several polls)
  bool resized = false, screenshot = false, reloaded = false;
  platform::InputState scripted; // the fixed run's input: scripted keys only
  std::string notice;
  Clock::time_point last = Clock::now();
};

// Events, then this frame's input: the window's, or in the fixed run a blank one; the scripted keys on top.
platform::InputState& beginFrame(Shell& s, const LoopOptions& o, LoopState& l) {
  if (o.resize && !l.resized && l.frame == o.resize->frame) {
    s.window->setSize(o.resize->width, o.resize->height);
    l.resized = true;
  }
  s.window->pollEvents();
  if (s.ui) s.ui->newFrame(); // sets the window input's uiWants*
  platform::InputState& input = o.fixedFrames > 0 ? l.scripted : s.window->input();
  if (o.fixedFrames > 0) input = platform::InputState{};
  if (l.keysFor != l.frame)
    for (auto [it, stop] = o.keys.equal_range(l.frame); it != stop; ++it)
      input.keysPressed.push_back(it->second);
  l.keysFor = l.frame;
  // The loop's keys: Escape quits a window someone watches, F12 writes a screenshot.
  if (!input.uiWantsKeyboard)
    for (int key : input.keysPressed) {
      if (key == GLFW_KEY_ESCAPE && o.fixedFrames == 0) s.window->requestClose();
      if (key == GLFW_KEY_F12) l.screenshot = true;
    }
  return input;
}

Result<void> writeShot(const std::filesystem::path& path, const rtr::Image& shot, const char* what) {
  RTR_TRY(writeImage(path, shot));
  std::printf("wrote %s (%dx%d%s)\n", path.string().c_str(), shot.width, shot.height, what);
  return {};
}

enum class Next { Go, Stop };

// After presenting: F12's file, the fixed run's last capture, the after-reload hook.
Result<Next> afterPresent(const LoopOptions& o, LoopState& l, rtr::Image& shown, bool finalFrame, bool hook,
                          LoopEnd& end) {
  if (l.screenshot && !shown.empty()) {
    l.screenshot = false;
    const std::string name = nextFreeImageName(o.screenshotPrefix);
    auto ok = writeShot(name, shown, "");
    l.notice = ok ? "wrote " + name : ok.error().message;
    if (!ok) std::printf("%s\n", l.notice.c_str());
  }
  if (finalFrame) {
    end.finalCapture = std::move(shown);
    return Next::Stop;
  }
  if (hook && !shown.empty()) { // minimised: the next presented frame
    RTR_TRY(writeShot(o.afterReload, shown, ", after a reload"));
    return Next::Stop;
  }
  return Next::Go;
}

Result<Next> runFrame(Shell& s, FrameClient& client, const LoopOptions& o, LoopState& l, LoopEnd& end) {
  platform::InputState& input = beginFrame(s, o, l);
  const auto now = Clock::now();
  const double dt = std::chrono::duration<double>(now - l.last).count();
  l.last = now;
  const glm::ivec2 fb = s.window->framebufferSize();
  if (fb.x <= 0 || fb.y <= 0) { // minimised: nothing to render or show
    if (s.ui) s.ui->render();   // closes the ImGui frame opened above
    return Next::Go;
  }
  const bool fixed = o.fixedFrames > 0, finalFrame = fixed && l.frame == o.fixedFrames - 1;
  const FrameContext frame{l.frame, dt, fb, fixed, finalFrame, &input, &l.notice};
  auto reloaded = client.update(frame);
  if (!reloaded) return reloaded.error();
  l.reloaded = l.reloaded || *reloaded;
  auto image = client.render(frame);
  if (!image) return image.error();
  ImDrawData* overlay = nullptr;
  if (s.ui) {
    client.drawOverlay(frame);
    overlay = s.ui->render();
  }
  const bool hook = !o.afterReload.empty() && l.reloaded;
  auto shown = s.presenter->present(**image, overlay, finalFrame || l.screenshot || hook);
  if (!shown) return shown.error();
  if (!s.ctx->messages().empty()) return Next::Stop; // the caller reports them
  auto next = afterPresent(o, l, *shown, finalFrame, hook, end);
  ++l.frame;
  return next;
}

} // namespace

Result<LoopEnd> runFrameLoop(Shell& shell, FrameClient& client, const LoopOptions& options) {
  LoopEnd end;
  LoopState state;
  Result<void> ran;
  while (!shell.window->shouldClose()) {
    auto next = runFrame(shell, client, options, state, end);
    if (!next) {
      ran = next.error();
      break;
    }
    if (*next == Next::Stop) break;
  }
  // Every submitted frame finished before the caller's device users go (also after an error).
  auto idle = shell.presenter->waitIdle();
  if (!ran) return ran.error();
  if (!idle) return idle.error();
  return end;
}

} // namespace rtr::app
