#pragma once
// Pieces shared by the rtr subcommands: the device options, option parsing helpers, and the rule for
// reporting errors (one line on stderr, "rtr <command>: <message>", the exit code from the error's tier).
#include "core/result.h"
#include "gfx/pipeline_desc.h"
#include "render/renderer.h"

#include <string>
#include <vector>

// CLI11 is a large header-only library: only the files that declare options include it.
namespace CLI {
class App;
}

namespace rtr::cli {

inline constexpr int kExitOk = 0;
// The command ran but failed: validation messages, a failed comparison, or a valid request the device or
// host could not satisfy (ErrorTier::Failed: out of memory, a lost device, a write that failed mid-way).
inline constexpr int kExitFailure = 1;
// Bad input (ErrorTier::BadInput): a bad file, option, JSON, glTF, shader, or no usable device.
inline constexpr int kExitBadInput = 2;

struct DeviceArgs {
  std::string device;
  std::string backend = "vulkan";
  bool validate = false;
  bool verbose = false;
  int threads = 0;
};

void addDeviceOptions(CLI::App& cmd, DeviceArgs& args);
Result<render::RendererOptions> rendererOptions(const DeviceArgs& args);

struct TargetArgs {
  int width = 1280;
  int height = 720;
  int samples = 1;
  std::string format = "srgb";
  std::string clear; // "r,g,b,a" linear; empty = scene's or default
  int camera = -1;   // -1 = the scene's first camera, or a framing camera
};

void addTargetOptions(CLI::App& cmd, TargetArgs& args);
Result<render::FrameOptions> frameOptions(const TargetArgs& args);

// The exit code of an error's tier: kExitBadInput or kExitFailure.
int exitCode(const Error& error);
// Prints "rtr <command>: <message>" and returns exitCode(error).
int reportError(const std::string& command, const Error& error);
// Prints "rtr <command>: <message>" and returns kExitBadInput (a problem the command found itself).
int badInput(const std::string& command, const std::string& message);
// Prints every validation message and returns kExitFailure when there is any; else kExitOk.
int reportValidation(const std::string& command, const render::Renderer& renderer);
int reportValidation(const std::string& command, const std::vector<std::string>& messages);
void printDevice(const render::Renderer& renderer);

} // namespace rtr::cli
