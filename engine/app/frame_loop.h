#pragma once
// The one frame loop of every rtr window (`rtr view`, both windowed `rtr play` modes). Per frame:
//   the resize hook -> poll events -> this frame's input (the window's, or in the fixed run the scripted
//   keys alone) -> Escape (quit) and F12 (screenshot) -> client.update -> client.render -> the overlay
//   (client.drawOverlay inside the ImGui frame) -> present, capturing when a screenshot is due -> F12's
//   file, the fixed run's last capture, the after-reload hook.
// A client (FrameClient) supplies only what differs between the windows: its input rules, clock and
// reloads (update), its picture (render) and its overlay windows. Frames are counted as presented: a
// minimised window (framebuffer 0x0) calls no client, so the fixed run's frame i is always the i-th picture.
// The loop ends when the window closes, after the fixed run's last frame, after the after-reload hook
// wrote its file, or on the first validation message (the caller reports them: vk::Context::messages()).
// Limits: one window; F12 and the hook write 8-bit PNGs of what was presented (before the overlay unless
// the presenter captures it).
#include "app/scripted_input.h"
#include "app/window_shell.h"
#include "core/image.h"
#include "core/result.h"

#include <filesystem>
#include <optional>
#include <string>

namespace rtr::app {

struct FrameContext {
  int frame = 0;                         // pictures presented before this one
  double seconds = 0.0;                  // wall time since the previous frame
  glm::ivec2 size{0};                    // framebuffer pixels, both > 0
  bool fixed = false;                    // the fixed run (--screenshot): scripted keys are the only input
  bool finalFrame = false;               // the fixed run's last frame (captured for the caller's file)
  platform::InputState* input = nullptr; // this frame's input
  const std::string* notice = nullptr;   // the loop's last status line ("wrote rtr-view-0000.png"), or ""
};

// What a window shows. The loop calls update, render, then drawOverlay (only with an overlay) once a frame.
class FrameClient {
public:
  virtual ~FrameClient() = default;
  // Input, keys, clock and reloads for this frame (Escape and F12 are the loop's). Returns true when a
  // hot reload succeeded (the after-reload hook writes the next presented frame).
  virtual Result<bool> update(const FrameContext& frame) = 0;
  // The picture to present; it stays the client's and must stay valid until the next update.
  virtual Result<const rtr::Image*> render(const FrameContext& frame) = 0;
  virtual void drawOverlay(const FrameContext& frame) = 0;
};

struct LoopOptions {
  std::string name = "rtr";             // "rtr view" / "rtr play": the prefix of what the loop prints
  std::string screenshotPrefix = "rtr"; // F12 writes the next free PREFIX-NNNN.png (core/image_io.h)
  int fixedFrames = 0;                  // > 0: the fixed run of frames 0..N-1; frame N-1 is captured
  KeyScript keys;                       // test hook: keys added to frame F's keysPressed, as if typed
  std::optional<ResizeAt> resize;       // test hook: resize the window before frame F
  std::filesystem::path afterReload;    // test hook: after a successful reload, write the next frame here
};

struct LoopEnd {
  rtr::Image finalCapture; // the fixed run's last frame as presented; empty otherwise (or minimised then)
};

// Runs until one of the ends above; waits for the device to be idle before it returns. Error: a client's
// Error, or the presenter's / a screenshot file's.
Result<LoopEnd> runFrameLoop(Shell& shell, FrameClient& client, const LoopOptions& options);

} // namespace rtr::app
