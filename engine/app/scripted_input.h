#pragma once
// Scripted input for tests and documentation runs of the windows: key presses (`rtr view --keys`,
// RTR_PLAY_KEYS for `rtr play`): "F:KEY,..." presses KEY at frame F as if typed, KEY a letter, a digit, or
// one of space, period, comma, home, f5, f6, f12, escape; and a resize ("F:WxH", `rtr view --resize-at`,
// RTR_PLAY_RESIZE_AT): the window is resized before frame F. Frames count presented pictures (frame_loop.h).
#include "core/result.h"

#include <map>
#include <string>

namespace rtr::app {

using KeyScript = std::multimap<int, int>; // frame -> GLFW key code

// `what` names the source in the error ("--keys 3:x!" or "RTR_PLAY_KEYS=...").
Result<KeyScript> parseKeyScript(const std::string& text, const std::string& what);

struct ResizeAt {
  int frame = 0, width = 0, height = 0;
};

// "F:WxH" (F >= 0, W and H > 0); `what` names the source in the error.
Result<ResizeAt> parseResizeAt(const std::string& text, const std::string& what);

} // namespace rtr::app
