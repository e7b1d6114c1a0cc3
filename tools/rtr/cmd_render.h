#pragma once
#include "common.h"

namespace rtr::cli {

struct RenderArgs {
  std::string input;
  std::string output;
  float time = 0.0f; // --time: seconds into the scene's animations
  bool timeGiven = false;
  std::string frames; // --frames START:END:STEP (an image sequence)
  TargetArgs target;
  DeviceArgs device;
};

CLI::App* addRenderCommand(CLI::App& app, RenderArgs& args);
int runRender(const RenderArgs& args);

} // namespace rtr::cli
