#pragma once
#include "common.h"

namespace rtr::cli {

struct PlayArgs {
  std::string input;
  std::string output;
  int width = 800; // Shadertoy's editor viewport
  int height = 450;
  double time = 0.0; // T: iTime of frame 0
  int frames = 1;    // N
  double fps = 60.0; // F
  std::string mouse; // "x,y,cx,cy"
  std::string date;  // "YYYY-MM-DD[THH:MM[:SS]]"; empty = 2000-01-01 00:00:00
  std::string format = "unorm";
  std::string device;
  bool validate = false;
};

CLI::App* addPlayCommand(CLI::App& app, PlayArgs& args);
int runPlay(const PlayArgs& args);

} // namespace rtr::cli
