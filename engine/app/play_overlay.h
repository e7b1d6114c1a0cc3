#pragma once
// The windowed playground's ImGui overlay, for every mode: a status box at the top-left (frame time,
// present mode, the mode's own lines such as iTime/iFrame, the key help, the last status message), the
// last failed build's messages in a red box below it (the last good program keeps running meanwhile), and
// the user uniforms (user_uniforms_ui.h) in a movable window at the top-right.
#include "playground/program_load.h"

#include <string>
#include <vector>

namespace rtr::app {

struct OverlayText {
  double frameMs = 0.0;
  const char* presentMode = "fifo";
  std::vector<std::string> lines; // the mode's state, one per line
  std::string help;               // key bindings
  std::string status;             // e.g. "wrote rtr-play-0000.png"
  std::string errors;             // the failed build's messages; "" when the last build was good
  std::string notice;             // the frame loop's last status line, as last taken

  // The loop's status line (FrameContext::notice) becomes `status` when it is new.
  void take(const std::string& loopNotice) {
    if (loopNotice != notice) status = notice = loopNotice;
  }
};

// Exponentially smoothed frame time for the overlay.
struct FrameTime {
  double ms = 0.0;
  void add(double seconds) { ms = ms == 0.0 ? seconds * 1e3 : 0.9 * ms + 0.1 * seconds * 1e3; }
};

// Draws the boxes; with `uniforms` (non-empty) also the uniforms window. True when a uniform changed.
bool drawPlayOverlay(const OverlayText& text, playground::ProgramUniforms* uniforms);

} // namespace rtr::app
