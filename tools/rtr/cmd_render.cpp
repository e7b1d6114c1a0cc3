// rtr render SCENE.json|FILE.gltf|FILE.glb -o OUT.png|.exr: one frame offscreen, at --time T, or an image
// sequence with --frames START:END:STEP -o out_%04d.png (a progress bar on a terminal).
// Order matters for the "nothing half-written" rule: every input is checked (options, output path, scene,
// device) before any pixel is rendered, and the image is written to a temporary file and renamed.
#include "cmd_render.h"

#include "core/image_io.h"
#include "frame_sequence.h"
#include "scene/animation.h"
#include "scene/load.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace rtr::cli {

CLI::App* addRenderCommand(CLI::App& app, RenderArgs& args) {
  CLI::App* cmd = app.add_subcommand("render", "Render a scene or glTF file offscreen to an image");
  cmd->add_option("scene", args.input, "Scene JSON (.json) or glTF 2.0 (.gltf, .glb)")->required();
  cmd->add_option("-o,--output", args.output,
                  "Output image: .png (8-bit) or .exr (float); with --frames a pattern such as out_%04d.png")
      ->required();
  cmd->add_option_function<float>(
      "--time", [&args](float t) { args.time = t, args.timeGiven = true; },
      "Seconds into the scene's animations (default 0: the first key of each animation)");
  cmd->add_option(
      "--frames", args.frames,
      "START:END:STEP in seconds: render an image sequence, frame k at START + k*STEP, into the -o pattern");
  addTargetOptions(*cmd, args.target);
  addDeviceOptions(*cmd, args.device);
  return cmd;
}

namespace {

// Poses the scene at `t`, renders, checks validation and writes `path`. Returns an exit code.
int renderOne(render::Renderer& renderer, scene::Scene& scene, const render::FrameOptions& frame, float t,
              const std::string& path) {
  if (auto posed = scene::poseAt(scene, t); !posed) return reportError("render", posed.error());
  auto image = renderer.render(scene, frame);
  if (!image) return reportError("render", image.error());
  if (int rc = reportValidation("render", renderer); rc != kExitOk) return rc;
  if (auto written = writeImage(path, *image); !written) return reportError("render", written.error());
  return kExitOk;
}

} // namespace

int runRender(const RenderArgs& args) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto frame = frameOptions(args.target);
  if (!frame) return reportError("render", frame.error());
  auto options = rendererOptions(args.device);
  if (!options) return reportError("render", options.error());
  if (args.device.threads > 0 && options->backend != render::Backend::Cpu)
    return badInput("render",
                    "--threads applies to --backend cpu (lavapipe sizes its own pool: LP_NUM_THREADS)");
  if (!std::isfinite(args.time)) return badInput("render", "--time must be a finite number of seconds");
  std::vector<float> times = {args.time};
  const bool sequence = !args.frames.empty();
  if (sequence) {
    if (args.timeGiven) return badInput("render", "--time and --frames exclude each other");
    auto range = parseFrameRange(args.frames);
    if (!range) return reportError("render", range.error());
    times = std::move(*range);
    if (auto ok = checkFramePattern(args.output); !ok) return reportError("render", ok.error());
  }
  const std::string firstPath = sequence ? framePath(args.output, 0) : args.output;
  if (auto ok = checkWritableImagePath(firstPath); !ok) return reportError("render", ok.error());

  auto scene = scene::loadScene(args.input);
  if (!scene) return reportError("render", scene.error());
  for (const auto& w : scene->warnings) std::fprintf(stderr, "rtr render: warning: %s\n", w.c_str());
  const auto t1 = clock::now();

  auto renderer = render::Renderer::create(*options);
  if (!renderer) return reportError("render", renderer.error());
  if (args.device.verbose) printDevice(**renderer);

  ProgressBar progress(int(times.size()), stdout);
  for (size_t k = 0; k < times.size(); ++k) {
    const std::string path = sequence ? framePath(args.output, int(k)) : args.output;
    if (int rc = renderOne(**renderer, *scene, *frame, times[k], path); rc != kExitOk) {
      progress.finish();
      return rc;
    }
    if (sequence && progress.active()) {
      progress.update(int(k) + 1, times[k]);
      continue;
    }
    char when[48] = "";
    if (sequence || args.timeGiven) std::snprintf(when, sizeof when, ", t = %g s", double(times[k]));
    std::printf("wrote %s (%dx%d, %s, %d sample%s%s)\n", path.c_str(), frame->width, frame->height,
                args.target.format.c_str(), frame->samples, frame->samples == 1 ? "" : "s", when);
  }
  if (sequence) progress.finish();
  const auto t2 = clock::now();
  auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  if (args.device.verbose)
    std::printf("timing: load %.1f ms, device+render+write %.1f ms (%zu frame%s)\n", ms(t0, t1), ms(t1, t2),
                times.size(), times.size() == 1 ? "" : "s");
  return kExitOk;
}

} // namespace rtr::cli
