#include "common.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace rtr::cli {

void addDeviceOptions(CLI::App& cmd, DeviceArgs& args) {
  cmd.add_option("--device", args.device,
                 "Vulkan device: index or name substring (default: first non-CPU, else lavapipe)");
  cmd.add_option("--backend", args.backend,
                 "vulkan (lavapipe or another Vulkan device) | cpu (the CPU reference pipeline)")
      ->capture_default_str();
  cmd.add_option("--threads", args.threads, "CPU backend: worker threads (default: one per core)");
  cmd.add_flag(
      "--validate", args.validate,
      "Run under VK_LAYER_KHRONOS_validation with synchronization validation; any message fails the command");
  cmd.add_flag("-v,--verbose", args.verbose, "Print the device, driver and timings");
}

Result<render::RendererOptions> rendererOptions(const DeviceArgs& args) {
  render::RendererOptions o;
  if (args.backend == "vulkan")
    o.backend = render::Backend::Vulkan;
  else if (args.backend == "cpu")
    o.backend = render::Backend::Cpu;
  else
    return makeError("--backend " + args.backend + ": expected 'vulkan' or 'cpu'");
  if (o.backend == render::Backend::Cpu && !args.device.empty())
    return makeError("--device " + args.device + ": picks a Vulkan device; the cpu backend has none");
  if (args.threads < 0 || args.threads > 256)
    return makeError("--threads " + std::to_string(args.threads) + ": expected 1..256");
  o.threads = unsigned(args.threads);
  o.device = args.device;
  o.validate = args.validate;
  o.verbose = args.verbose;
  return o;
}

void addTargetOptions(CLI::App& cmd, TargetArgs& args) {
  cmd.add_option("--width", args.width, "Image width in pixels")->capture_default_str();
  cmd.add_option("--height", args.height, "Image height in pixels")->capture_default_str();
  cmd.add_option("--samples", args.samples, "MSAA samples per pixel: 1 or 4 (what lavapipe offers)")
      ->capture_default_str();
  cmd.add_option("--format", args.format,
                 "Colour target: srgb (R8G8B8A8_SRGB), unorm (R8G8B8A8_UNORM) or float (R16G16B16A16_SFLOAT)")
      ->capture_default_str();
  cmd.add_option("--clear", args.clear,
                 "Clear colour r,g,b,a in linear light (default: the scene's, else near black)");
  cmd.add_option("--camera", args.camera,
                 "Index of the scene's camera (default: its first, else one framing the scene)");
}

Result<render::FrameOptions> frameOptions(const TargetArgs& args) {
  render::FrameOptions f;
  if (args.width <= 0 || args.height <= 0)
    return makeError("--width/--height must be positive (got " + std::to_string(args.width) + "x" +
                     std::to_string(args.height) + ")");
  f.width = args.width;
  f.height = args.height;
  if (args.samples != 1 && args.samples != 2 && args.samples != 4 && args.samples != 8 &&
      args.samples != 16 && args.samples != 32 && args.samples != 64)
    return makeError("--samples " + std::to_string(args.samples) +
                     ": must be a power of two (lavapipe offers 1 and 4)");
  f.samples = args.samples;
  if (!gfx::parse(args.format, f.format))
    return makeError("--format " + args.format + ": expected srgb, unorm or float");
  if (!args.clear.empty()) {
    std::stringstream ss(args.clear);
    std::string part;
    float v[4] = {0, 0, 0, 1};
    int n = 0;
    while (std::getline(ss, part, ',')) {
      char* end = nullptr;
      float x = std::strtof(part.c_str(), &end);
      if (n >= 4 || part.empty() || *end != '\0' || !std::isfinite(x))
        return makeError("--clear " + args.clear + ": expected r,g,b or r,g,b,a (numbers, linear light)");
      v[n++] = x;
    }
    if (n < 3)
      return makeError("--clear " + args.clear + ": expected r,g,b or r,g,b,a (numbers, linear light)");
    f.clear = glm::vec4(v[0], v[1], v[2], v[3]);
  }
  if (args.camera < -1) return makeError("--camera " + std::to_string(args.camera) + ": must be 0 or more");
  if (args.camera >= 0) f.camera = args.camera;
  return f;
}

int exitCode(const Error& error) {
  return error.failedRequest() ? kExitFailure : kExitBadInput;
}

int reportError(const std::string& command, const Error& error) {
  std::fprintf(stderr, "rtr %s: %s\n", command.c_str(), error.message.c_str());
  return exitCode(error);
}

int badInput(const std::string& command, const std::string& message) {
  std::fprintf(stderr, "rtr %s: %s\n", command.c_str(), message.c_str());
  return kExitBadInput;
}

int reportValidation(const std::string& command, const render::Renderer& renderer) {
  return reportValidation(command, renderer.validationMessages());
}

int reportValidation(const std::string& command, const std::vector<std::string>& messages) {
  for (const auto& m : messages) std::fprintf(stderr, "rtr %s: %s\n", command.c_str(), m.c_str());
  if (messages.empty()) return kExitOk;
  std::fprintf(stderr, "rtr %s: failed: %zu validation message(s)\n", command.c_str(), messages.size());
  return kExitFailure;
}

void printDevice(const render::Renderer& renderer) {
  const auto& d = renderer.device();
  std::printf("device: %s (driver %s, %s, Vulkan %s)\n", d.deviceName.c_str(), d.driverName.c_str(),
              d.driverInfo.c_str(), d.apiVersion.c_str());
}

} // namespace rtr::cli
