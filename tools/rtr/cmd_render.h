#pragma once
#include "common.h"

namespace rtr::cli {

struct RenderArgs {
  std::string input;
  std::string output;
  TargetArgs target;
  DeviceArgs device;
};

CLI::App* addRenderCommand(CLI::App& app, RenderArgs& args);
int runRender(const RenderArgs& args);

} // namespace rtr::cli
