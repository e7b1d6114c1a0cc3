#pragma once
#include "common.h"

namespace rtr::cli {

struct PlayArgs {
  std::string input;
  std::string output;
  int width = 800; // Shadertoy's editor viewport
  int height = 450;
  double time = 0.0;  // T: iTime of frame 0
  int frames = 1;     // N
  double fps = 60.0;  // F
  std::string mouse;  // "x,y,cx,cy"
  std::string date;   // "YYYY-MM-DD[THH:MM[:SS]]"; empty = 2000-01-01 00:00:00
  std::string format; // empty: unorm, or srgb for an effect file (runPlay resolves it)
  std::string device;
  bool validate = false;
  std::string channels[4];   // --channel0..3 IMG: Shadertoy mode's iChannel images (multipass: in the JSON)
  std::string mesh;          // --mesh NAME: full-pipeline mode's built-in mesh (play_pipeline.h)
  std::string screenshot;    // --screenshot OUT.png: windowed mode writes frame --frames and exits
  std::string present;       // --present fifo|mailbox|immediate: windowed mode's present mode
  bool noUi = false;         // --no-ui: windowed mode without the overlay
  bool screenshotUi = false; // --screenshot-ui: windowed captures include the overlay
};

CLI::App* addPlayCommand(CLI::App& app, PlayArgs& args);
// Dispatches on the file's mode (playground/play_mode.h) and on -o (headless) vs. the window.
int runPlay(const PlayArgs& args);

} // namespace rtr::cli
