// rtr bench spheres: the fixed benchmark scene (shared/bench/spheres.md) through the engine, timed per
// frame (submit the pre-recorded frame + wait on its fence; no readback, no re-recording). With
// --compare-raw the raw-Vulkan program (tools/rawbench, no engine code) renders the same spec in the same
// process, frames alternating engine/raw so both see the same machine noise; the ratio is of medians.
// Prints one JSON line.
#include "cmd_bench.h"

#include "frame_timer.h"
#include "rawbench/raw_spheres.h"
#include "scene/spheres_scene.h"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace rtr::cli {

CLI::App* addBenchCommand(CLI::App& app, BenchArgs& args) {
  CLI::App* cmd = app.add_subcommand("bench", "Time a benchmark scene (not a test: report ratios of medians)");
  cmd->add_option("scene", args.scene, "Benchmark scene: spheres")->capture_default_str();
  cmd->add_option("--n", args.n, "Grid size N (N x N spheres): 8, 16 or 32")->capture_default_str();
  cmd->add_option("--variant", args.variant, "instanced (one instanced draw) | draws (one draw per sphere)")
      ->capture_default_str();
  cmd->add_option("--samples", args.samples, "MSAA samples: 1 or 4")->capture_default_str();
  cmd->add_option("--frames", args.frames, "Timed frames")->capture_default_str();
  cmd->add_option("--warmup", args.warmup, "Untimed frames first")->capture_default_str();
  cmd->add_flag("--compare-raw", args.compareRaw, "Also time the raw-Vulkan program, alternating, and print the ratio");
  addDeviceOptions(*cmd, args.device);
  return cmd;
}

namespace {

nlohmann::json summary(const FrameTimes& t) { return {{"median_ms", t.median()}, {"min_ms", t.min()}}; }

} // namespace

int runBench(const BenchArgs& args) {
  if (args.scene != "spheres") return badInput("bench", "unknown benchmark scene '" + args.scene + "' (known: spheres)");
  if (args.n != 8 && args.n != 16 && args.n != 32) return badInput("bench", "--n must be 8, 16 or 32");
  if (args.variant != "instanced" && args.variant != "draws")
    return badInput("bench", "--variant must be 'instanced' or 'draws'");
  if (args.samples != 1 && args.samples != 4) return badInput("bench", "--samples must be 1 or 4");
  if (args.frames < 1 || args.warmup < 0) return badInput("bench", "--frames must be >= 1 and --warmup >= 0");
  auto options = rendererOptions(args.device);
  if (!options) return badInput("bench", options.error().message);

  auto renderer = render::Renderer::create(*options);
  if (!renderer) return badInput("bench", renderer.error().message);
  if (args.device.verbose) printDevice(**renderer);

  const scene::Scene scene = scene::makeSpheresScene(args.n);
  render::FrameOptions f;
  f.width = 1280;
  f.height = 720;
  f.samples = args.samples;
  f.drawPerObject = args.variant == "draws";
  auto frame = (*renderer)->record(scene, f);
  if (!frame) return badInput("bench", frame.error().message);

  std::unique_ptr<rawbench::RawSpheres> raw;
  if (args.compareRaw) {
    rawbench::Config c;
    c.n = args.n;
    c.variant = args.variant == "draws" ? rawbench::Variant::Draws : rawbench::Variant::Instanced;
    c.samples = args.samples;
    c.validate = args.device.validate;
    c.device = args.device.device;
    std::string error;
    raw = rawbench::RawSpheres::create(c, &error);
    if (!raw) return badInput("bench", "raw program: " + error);
  }

  FrameTimes engineTimes, rawTimes;
  std::string error;
  bool ok = true;
  auto engineFrame = [&] { ok &= (*frame)->submit().ok(); };
  auto rawFrame = [&] { ok &= raw->frame(&error); };
  for (int i = 0; i < args.warmup; ++i) {
    engineFrame();
    if (raw) rawFrame();
  }
  for (int i = 0; i < args.frames && ok; ++i) {
    // Alternate which goes first so neither always follows the other's cache state.
    if (raw && i % 2) rawTimes.ms.push_back(timeMs(rawFrame));
    engineTimes.ms.push_back(timeMs(engineFrame));
    if (raw && !(i % 2)) rawTimes.ms.push_back(timeMs(rawFrame));
  }
  if (!ok) {
    std::fprintf(stderr, "rtr bench: a frame failed%s%s\n", error.empty() ? "" : ": ", error.c_str());
    return kExitFailure;
  }
  if (int rc = reportValidation("bench", **renderer); rc != kExitOk) return rc;
  if (raw && raw->validationMessageCount() > 0) {
    std::fprintf(stderr, "rtr bench: failed: %d validation message(s) from the raw program\n",
                 raw->validationMessageCount());
    return kExitFailure;
  }

  const auto& dev = (*renderer)->device();
  nlohmann::json out = {{"scene", "spheres"},
                        {"n", args.n},
                        {"variant", args.variant},
                        {"samples", args.samples},
                        {"frames", args.frames},
                        {"warmup", args.warmup},
                        {"device", dev.deviceName},
                        {"driver", dev.driverInfo},
                        {"engine", summary(engineTimes)}};
  if (raw) {
    out["raw"] = summary(rawTimes);
    out["ratio_engine_over_raw"] = engineTimes.median() / rawTimes.median();
  }
  std::printf("%s\n", out.dump().c_str());
  return kExitOk;
}

} // namespace rtr::cli
