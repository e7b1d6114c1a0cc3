#pragma once
// Windowed `rtr play FILE` (no -o) for Shadertoy shaders and multipass programs (a JSON or a directory):
// the program shown in a GLFW window every frame, with the ImGui overlay (frame time, iTime/iFrame, the
// last build's errors, the user uniforms) and hot reload of every file the program reads.
// cmd_play.cpp calls it when no output is given; effect files go to play_pipeline.h instead.
#include "cmd_play.h"

namespace rtr::cli {

// The program is loaded, compiled and its channel images decoded as headless (playground/program_load.h),
// then run through playground::Multipass at the window's framebuffer size (a resize recreates it, so
// buffers start again from 0).
// Interactive: iTime from the real clock (from --time), iMouse from the left button with Shadertoy's sign
// rules, the keyboard texture from the window's keys, keys F5 restart (iTime, iFrame and the buffers back
// to 0), F6 pause, F12 screenshot (rtr-play-NNNN.png in the current folder), Escape quit (function keys, so
// letters and Space stay free for shaders that read the keyboard; these keys reach the texture too). A change
// of any file the program reads rebuilds it on a worker thread (playground/live_shader.h); a failed build
// keeps the last good program running and shows its messages in the overlay and on stderr. User uniforms are
// edited in the overlay (kept across rebuilds). With --screenshot OUT: frames 0..N-1 (N = --frames) on the
// headless clock (iTime = T + i/F, as `rtr play -o`), no keys, uniforms at the file's defaults, frame N-1 as
// presented (read back from the swapchain, before the overlay unless --screenshot-ui) written to OUT, exit 0:
// it equals `rtr play FILE -o OUT --frames N` at the same size. Exit codes: 0, 1 (validation messages), 2
// (bad input, no display: "no display: use rtr render, or run under xvfb-run"). Test hooks:
// RTR_PLAY_RESIZE_AT=F:WxH resizes the window (glfwSetWindowSize) before frame F; RTR_PLAY_KEYS=F:KEY,...
// adds key presses to frame F (they reach the keyboard texture, with --screenshot too; see
// play_window_common.h).
int runPlayWindow(const PlayArgs& args);

} // namespace rtr::cli
