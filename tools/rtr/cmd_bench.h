#pragma once
#include "common.h"

namespace rtr::cli {

struct BenchArgs {
  std::string scene = "spheres"; // or "reload" / "play" with `file` (bench_playground.h)
  std::string file;
  int reloads = 20;
  bool window = false; // reload: present every frame in a window; "pixels" = the first presented frame
  int n = 16;
  std::string variant = "instanced";
  int samples = 1;
  int frames = 60;
  int warmup = 10;
  bool compareRaw = false;
  bool compareBackends = false;
  DeviceArgs device;
};

CLI::App* addBenchCommand(CLI::App& app, BenchArgs& args);
int runBench(const BenchArgs& args);

} // namespace rtr::cli
