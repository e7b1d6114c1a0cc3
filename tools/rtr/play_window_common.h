#pragma once
// What both windowed `rtr play` modes share (play_window.cpp: Shadertoy and multipass programs;
// play_pipeline_window.cpp: effects), beside the frame loop they both run (app/frame_loop.h): the window
// and loop options checked before any file is read (with the test hooks from the environment), the
// program load's error report, and the --screenshot file.
#include "app/frame_loop.h"
#include "cmd_play.h"
#include "core/image.h"
#include "playground/program_load.h"

#include <filesystem>

namespace rtr::cli {

struct PlayWindowOptions {
  app::ShellOptions shell; // --width/--height, --device, --validate, --present, --screenshot-ui, --no-ui
  // --screenshot: the fixed run of --frames frames. Test hooks: RTR_PLAY_RESIZE_AT=F:WxH resizes before
  // frame F; RTR_PLAY_KEYS=F:KEY,... adds keys to frame F (app/scripted_input.h); RTR_PLAY_AFTER_RELOAD=OUT
  // (interactive runs) writes the first frame presented after a successful hot reload to OUT and closes.
  app::LoopOptions loop;
};

// The options above; Error: the one line to print.
Result<PlayWindowOptions> windowOptions(const PlayArgs& args);

// A failed program load (headless and windowed alike): the one line of a description or channel image
// problem, or every compile error with its source line and a count line. Returns kExitBadInput.
int printBuildErrors(const playground::ProgramBuild& build, const std::string& input);

// After the loop: validation messages (exit 1), the loop's error (exit 2), and a fixed run without its
// last capture (minimised then; exit 2). kExitOk when the caller may write its --screenshot file.
int loopResult(const vk::Context& ctx, const Result<app::LoopEnd>& end, bool fixed);

// --screenshot OUT: the presented capture for 8-bit files (what the window showed, so it equals the
// headless bytes), `frameForFloat` (the frame itself, unclamped) for float files. One line on failure.
Result<void> writeScreenshot(const std::filesystem::path& out, const rtr::Image& shown,
                             const rtr::Image& frameForFloat);

} // namespace rtr::cli
