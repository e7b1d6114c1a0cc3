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
  int width = 1280, height = 720; // the spec's size; smaller ones for tests (the camera keeps fitting)
  bool compareRaw = false;
  bool compareBackends = false;
  std::string png;    // --png: write the engine's benchmarked frame here
  std::string rawPng; // --raw-png: write the raw program's frame here (with --compare-raw)
  DeviceArgs device;
};

CLI::App* addBenchCommand(CLI::App& app, BenchArgs& args);
int runBench(const BenchArgs& args);

} // namespace rtr::cli
