// rtr bench spheres: the fixed benchmark scene (shared/bench/spheres.md) through the engine, timed per
// frame (submit the pre-recorded frame + wait on its fence; no readback, no re-recording). With
// --compare-raw the raw-Vulkan program (tools/rawbench, no engine code) renders the same spec in the same
// process, frames alternating engine/raw so both see the same machine noise; the ratio is of medians.
// With --compare-backends the CPU reference backend renders the same recorded scene, alternating with the
// Vulkan backend in the same way; the ratio is cpu/vulkan. `--backend cpu` alone times the CPU backend.
// Prints one JSON line. `rtr bench reload FILE` and `rtr bench play FILE` time the playground
// (bench_playground.h).
#include "cmd_bench.h"

#include "bench_playground.h"
#include "core/image_io.h"
#include "frame_timer.h"
#include "rawbench/raw_spheres.h"
#include "scene/spheres_scene.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace rtr::cli {

CLI::App* addBenchCommand(CLI::App& app, BenchArgs& args) {
  CLI::App* cmd =
      app.add_subcommand("bench", "Time a benchmark scene (not a test: report ratios of medians)");
  cmd->add_option("scene", args.scene,
                  "Benchmark: spheres | reload FILE (hot-reload latency) | play FILE (frame time)")
      ->capture_default_str();
  cmd->add_option("file", args.file, "The Shadertoy shader for reload / play");
  cmd->add_option("--reloads", args.reloads, "reload: saves to time")->capture_default_str();
  cmd->add_flag("--window", args.window,
                "reload: present every frame in a window (needs a display); the time runs to the first "
                "presented frame with the new pipeline");
  cmd->add_option("--n", args.n, "Grid size N (N x N spheres): 8, 16 or 32")->capture_default_str();
  cmd->add_option("--variant", args.variant, "instanced (one instanced draw) | draws (one draw per sphere)")
      ->capture_default_str();
  cmd->add_option("--samples", args.samples, "MSAA samples: 1 or 4")->capture_default_str();
  cmd->add_option("--frames", args.frames, "Timed frames")->capture_default_str();
  cmd->add_option("--warmup", args.warmup, "Untimed frames first")->capture_default_str();
  cmd->add_option("--width", args.width, "spheres: frame width (the spec's is 1280)")->capture_default_str();
  cmd->add_option("--height", args.height, "spheres: frame height (the spec's is 720)")
      ->capture_default_str();
  cmd->add_option("--png", args.png,
                  "spheres: write the engine's benchmarked frame to this image (after timing)");
  cmd->add_option("--raw-png", args.rawPng,
                  "spheres --compare-raw: write the raw program's frame to this image (after timing)");
  cmd->add_flag("--compare-raw", args.compareRaw,
                "Also time the raw-Vulkan program, alternating, and print the ratio");
  cmd->add_flag(
      "--compare-backends", args.compareBackends,
      "Time the Vulkan and the CPU reference backends, alternating, and print the ratio cpu/vulkan");
  addDeviceOptions(*cmd, args.device);
  return cmd;
}

namespace {

nlohmann::json summary(const FrameTimes& t) {
  return {{"median_ms", t.median()}, {"min_ms", t.min()}};
}

// The spheres options that need no device; an empty string when they are fine.
std::string spheresArgsProblem(const BenchArgs& args) {
  if (!args.file.empty()) return "spheres takes no file";
  if (args.n != 8 && args.n != 16 && args.n != 32) return "--n must be 8, 16 or 32";
  if (args.variant != "instanced" && args.variant != "draws")
    return "--variant must be 'instanced' or 'draws'";
  if (args.samples != 1 && args.samples != 4) return "--samples must be 1 or 4";
  if (args.frames < 1 || args.warmup < 0) return "--frames must be >= 1 and --warmup >= 0";
  if (args.width < 1 || args.height < 1 || args.width > 8192 || args.height > 8192)
    return "--width and --height must be in 1..8192";
  if (args.compareRaw && args.compareBackends)
    return "--compare-raw and --compare-backends exclude each other";
  if (!args.rawPng.empty() && !args.compareRaw) return "--raw-png needs --compare-raw";
  if (!args.png.empty() && args.png == args.rawPng) return "--png and --raw-png name the same file";
  for (const std::string& path : {args.png, args.rawPng})
    if (!path.empty())
      if (auto ok = checkWritableImagePath(path); !ok) return ok.error().message;
  return "";
}

// --png / --raw-png: the frames as the timed loop left them (the raw program's bytes are its sRGB target's,
// as the engine's are), written after the timing so that it measures nothing of this.
// The paths were checked before rendering, so a failure here is a failed request (exit 1), not bad input.
int writeBenchFrames(const BenchArgs& args, render::RecordedFrame& frame, rawbench::RawSpheres* raw) {
  auto failed = [](const std::string& message) {
    std::fprintf(stderr, "rtr bench: %s\n", message.c_str());
    return kExitFailure;
  };
  if (!args.png.empty()) {
    auto image = frame.readback();
    if (!image) return failed("reading back the engine's frame: " + image.error().message);
    if (auto w = writeImage(args.png, *image); !w) return failed(w.error().message);
  }
  if (!args.rawPng.empty() && raw) {
    std::string error;
    std::vector<uint8_t> bytes = raw->readbackRGBA8(&error);
    if (bytes.empty()) return failed("reading back the raw program's frame: " + error);
    Image image = Image::makeU8(args.width, args.height, true);
    image.u8 = std::move(bytes);
    if (auto w = writeImage(args.rawPng, image); !w) return failed(w.error().message);
  }
  return kExitOk;
}

} // namespace

int runBench(const BenchArgs& args) {
  if (args.scene == "reload") return runBenchReload(args);
  if (args.scene == "play") return runBenchPlay(args);
  if (args.scene != "spheres")
    return badInput("bench", "unknown benchmark '" + args.scene + "' (known: spheres, reload, play)");
  if (std::string problem = spheresArgsProblem(args); !problem.empty()) return badInput("bench", problem);
  auto options = rendererOptions(args.device);
  if (!options) return reportError("bench", options.error());
  if (args.device.threads > 0 && options->backend != render::Backend::Cpu && !args.compareBackends)
    return badInput("bench", "--threads applies to the cpu backend (--backend cpu or --compare-backends)");
  if (args.compareBackends && options->backend != render::Backend::Vulkan)
    return badInput("bench",
                    "--compare-backends times the CPU backend against --backend vulkan (the default)");
  if (args.compareRaw && options->backend != render::Backend::Vulkan)
    return badInput(
        "bench", "--compare-raw compares the Vulkan backend with the raw-Vulkan program: drop --backend cpu");

  auto renderer = render::Renderer::create(*options);
  if (!renderer) return reportError("bench", renderer.error());
  if (args.device.verbose) printDevice(**renderer);

  const scene::Scene scene = scene::makeSpheresScene(args.n);
  render::FrameOptions f;
  f.width = args.width;
  f.height = args.height;
  f.samples = args.samples;
  f.drawPerObject = args.variant == "draws";
  auto frame = (*renderer)->record(scene, f);
  if (!frame) return reportError("bench", frame.error());

  std::unique_ptr<render::Renderer> cpu;
  std::unique_ptr<render::RecordedFrame> cpuFrame;
  if (args.compareBackends) {
    render::RendererOptions o = *options;
    o.backend = render::Backend::Cpu;
    auto r = render::Renderer::create(o);
    if (!r) return reportError("bench", r.error());
    cpu = std::move(*r);
    auto cf = cpu->record(scene, f);
    if (!cf) return reportError("bench", cf.error().prefixed("cpu backend: "));
    cpuFrame = std::move(*cf);
  }

  std::unique_ptr<rawbench::RawSpheres> raw;
  if (args.compareRaw) {
    rawbench::Config c;
    c.n = args.n;
    c.variant = args.variant == "draws" ? rawbench::Variant::Draws : rawbench::Variant::Instanced;
    c.samples = args.samples;
    c.width = args.width;
    c.height = args.height;
    c.validate = args.device.validate;
    c.device = args.device.device;
    std::string error;
    raw = rawbench::RawSpheres::create(c, &error);
    if (!raw) return badInput("bench", "raw program: " + error);
  }

  // "engine" is the renderer under --backend; "other" is the raw program or the CPU backend it is compared
  // with.
  FrameTimes engineTimes, otherTimes;
  std::string error;
  bool ok = true;
  auto submit = [&](render::RecordedFrame& fr) {
    if (auto r = fr.submit(); !r) ok = false, error = r.error().message;
  };
  auto engineFrame = [&] { submit(**frame); };
  auto otherFrame = [&] {
    if (raw) ok &= raw->frame(&error);
    if (cpuFrame) submit(*cpuFrame);
  };
  const bool other = raw || cpuFrame;
  for (int i = 0; i < args.warmup; ++i) {
    engineFrame();
    if (other) otherFrame();
  }
  for (int i = 0; i < args.frames && ok; ++i) {
    // Alternate which goes first so neither always follows the other's cache state.
    if (other && i % 2) otherTimes.ms.push_back(timeMs(otherFrame));
    engineTimes.ms.push_back(timeMs(engineFrame));
    if (other && !(i % 2)) otherTimes.ms.push_back(timeMs(otherFrame));
  }
  if (!ok) {
    std::fprintf(stderr, "rtr bench: a frame failed%s%s\n", error.empty() ? "" : ": ", error.c_str());
    return kExitFailure;
  }
  // The frames are written first, so that the readbacks' commands are under the validation checks too.
  if (int rc = writeBenchFrames(args, **frame, raw.get()); rc != kExitOk) return rc;
  if (raw && raw->validationMessageCount() > 0) {
    std::fprintf(stderr, "rtr bench: failed: %d validation message(s) from the raw program\n",
                 raw->validationMessageCount());
    return kExitFailure;
  }
  if (int rc = reportValidation("bench", **renderer); rc != kExitOk) return rc;

  const auto& dev = (*renderer)->device();
  nlohmann::json out = {{"scene", "spheres"},
                        {"n", args.n},
                        {"variant", args.variant},
                        {"samples", args.samples},
                        {"width", args.width},
                        {"height", args.height},
                        {"frames", args.frames},
                        {"warmup", args.warmup},
                        {"device", dev.deviceName},
                        {"driver", dev.driverInfo},
                        {"backend", options->backend == render::Backend::Cpu ? "cpu" : "vulkan"},
                        {"engine", summary(engineTimes)}};
  if (raw) {
    out["raw"] = summary(otherTimes);
    out["ratio_engine_over_raw"] = engineTimes.median() / otherTimes.median();
  }
  if (cpuFrame) {
    out["cpu"] = summary(otherTimes);
    out["cpu_device"] = cpu->device().deviceName;
    out["ratio_cpu_over_vulkan"] = otherTimes.median() / engineTimes.median();
  }
  std::printf("%s\n", out.dump().c_str());
  return kExitOk;
}

} // namespace rtr::cli
