#pragma once
// Windowed `rtr play FILE` (no -o): the Shadertoy Image pass shown in a GLFW window every frame, with the
// ImGui overlay (frame time, iTime/iFrame, the last build's errors) and hot reload of the file.
// cmd_play.cpp calls it when no output is given.
#include "cmd_play.h"

namespace rtr::cli {

// Interactive: iTime from the real clock (from --time), iMouse from the left button with Shadertoy's sign
// rules, keys Space pause, Backspace/R restart, F12 screenshot (rtr-play-NNNN.png in the current folder),
// Escape quit. With --screenshot OUT: frames 0..N-1 (N = --frames) on the headless clock (iTime = T + i/F,
// as `rtr play -o`), frame N-1 as presented (read back from the swapchain, before the overlay) written to
// OUT, exit 0. The pass always renders at the window's framebuffer size (the window opens at
// --width x --height), so the screenshot equals `rtr play FILE -o OUT --frames N` at that size.
// Exit codes: 0, 1 (validation messages), 2 (bad input, no display: "no display: use rtr render, or run
// under xvfb-run").
// Test hook: RTR_PLAY_RESIZE_AT=F:WxH resizes the window (glfwSetWindowSize) before frame F.
int runPlayWindow(const PlayArgs& args);

} // namespace rtr::cli
