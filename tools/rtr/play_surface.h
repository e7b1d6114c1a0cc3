#pragma once
// What every windowed `rtr play` mode shares (play_window.cpp: Shadertoy and multipass programs;
// play_pipeline_window.cpp: effects): the window options checked before any file is read, the window /
// device / presenter / overlay opened in that order, validation reporting, and screenshot files.
#include "cmd_play.h"
#include "core/image.h"
#include "platform/imgui_layer.h"
#include "platform/presenter.h"
#include "platform/window.h"
#include "playground/program_load.h"
#include "vk/context.h"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace rtr::cli {

struct ResizeAt {
  int frame = 0, width = 0, height = 0;
};

struct WindowOptions {
  platform::PresentMode mode = platform::PresentMode::Fifo;
  std::optional<ResizeAt> resize; // test hook RTR_PLAY_RESIZE_AT=F:WxH: resize before frame F
  // Test hook RTR_PLAY_KEYS=F:KEY,...: GLFW keys added to frame F's keysPressed (KEY a letter, a digit or
  // "space"), as if typed then; they reach the keyboard texture also with --screenshot.
  std::multimap<int, int> keys;
  // Test hook RTR_PLAY_AFTER_RELOAD=OUT.png (interactive runs): once a hot reload has succeeded, the next
  // presented frame is written to OUT.png and the window closes, so a test can drive the real reload path.
  std::filesystem::path afterReload;
};

// The after-reload hook's end: writes `shown` to `path`, prints "wrote ...", closes `window`. One line on
// failure (exit 2).
int finishAfterReload(const std::filesystem::path& path, const rtr::Image& shown, platform::Window& window);

// --present, the resize hook and a writable --screenshot path; Error: the one line to print.
Result<WindowOptions> windowOptions(const PlayArgs& args);

// Declared so that they go in reverse: the overlay before the presenter, the presenter (and its surface)
// before the device, the window last. A caller's device users (a Multipass, a Renderer) must be declared
// after the surface, so they go first.
struct PlaySurface {
  std::unique_ptr<platform::Window> window;
  std::unique_ptr<vk::Context> ctx;
  std::unique_ptr<platform::Presenter> presenter;
  std::unique_ptr<platform::ImGuiLayer> ui; // none with --no-ui
  platform::PresentMode mode = platform::PresentMode::Fifo;
};

// The window at --width x --height, a device with the window's extensions (--device, --validate), the
// presenter (captures include the overlay with --screenshot-ui) and the overlay. No display: the Error
// "no display: use rtr render, or run under xvfb-run".
Result<PlaySurface> openPlaySurface(const PlayArgs& args, const WindowOptions& options);

// A failed program load (headless and windowed alike): the one line of a description or channel image
// problem, or every compile error with its source line and a count line. Returns kExitBadInput.
int printBuildErrors(const playground::ProgramBuild& build, const std::string& input);

// Prints the validation messages ("rtr play: ..." and a count line); kExitFailure when there are any.
int validationResult(const vk::Context& ctx);

// F12: when `requested`, writes `shown` to the next free rtr-play-NNNN.png (common.h), prints and returns the
// status line
// ("wrote NAME" or the error) and clears `requested`; else returns "" and does nothing.
std::string keyScreenshot(bool& requested, const rtr::Image& shown);

// --screenshot OUT: the presented capture for 8-bit files (what the window showed, so it equals the
// headless bytes), `frameForFloat` (the frame itself, unclamped) for float files. One line on failure.
Result<void> writeScreenshot(const std::filesystem::path& out, const rtr::Image& shown,
                             const rtr::Image& frameForFloat);

// Exponentially smoothed frame time for the overlay.
struct FrameTime {
  double ms = 0.0;
  void add(double seconds) { ms = ms == 0.0 ? seconds * 1e3 : 0.9 * ms + 0.1 * seconds * 1e3; }
};

} // namespace rtr::cli
