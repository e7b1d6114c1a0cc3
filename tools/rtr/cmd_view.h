#pragma once
#include "common.h"

namespace rtr::cli {

struct ViewArgs {
  std::string input;
  TargetArgs target; // --width/--height are the window's size
  std::string device;
  bool validate = false;
  std::string present = "fifo";
  std::string screenshot; // --screenshot OUT.png: fixed-time frames, write the last, exit
  int frames = 1;         // N (with --screenshot)
  double time = 0.0;      // T: animation time of frame 0
  bool noUi = false;
  bool screenshotUi = false; // captures include the overlay (documentation pictures)
  std::string resizeAt;      // F:WxH (tests): resize the window before frame F
  std::string keys;          // F:KEY,... (tests): key presses injected at frame F, as if typed
};

CLI::App* addViewCommand(CLI::App& app, ViewArgs& args);
int runView(const ViewArgs& args);

} // namespace rtr::cli
