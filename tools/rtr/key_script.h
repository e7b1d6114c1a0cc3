#pragma once
// Scripted key presses for tests and documentation runs of the windows (`rtr view --keys`,
// RTR_PLAY_KEYS for `rtr play`): "F:KEY,..." presses KEY at frame F as if typed. KEY is a letter, a digit,
// or one of space, period, comma, home, f5, f6, f12, escape.
#include "core/result.h"

#include <map>
#include <string>

namespace rtr::cli {

using KeyScript = std::multimap<int, int>; // frame -> GLFW key code

// `what` names the source in the error ("--keys 3:x!" or "RTR_PLAY_KEYS=...").
Result<KeyScript> parseKeyScript(const std::string& text, const std::string& what);

} // namespace rtr::cli
