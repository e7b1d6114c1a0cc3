// rtr render SCENE.json|FILE.gltf|FILE.glb -o OUT.png|.exr: one frame offscreen.
// Order matters for the "nothing half-written" rule: every input is checked (options, output path, scene,
// device) before any pixel is rendered, and the image is written to a temporary file and renamed.
#include "cmd_render.h"

#include "core/image_io.h"
#include "scene/load.h"

#include <chrono>
#include <cstdio>

namespace rtr::cli {

CLI::App* addRenderCommand(CLI::App& app, RenderArgs& args) {
  CLI::App* cmd = app.add_subcommand("render", "Render a scene or glTF file offscreen to an image");
  cmd->add_option("scene", args.input, "Scene JSON (.json) or glTF 2.0 (.gltf, .glb)")->required();
  cmd->add_option("-o,--output", args.output, "Output image: .png (8-bit) or .exr (float)")->required();
  addTargetOptions(*cmd, args.target);
  addDeviceOptions(*cmd, args.device);
  return cmd;
}

int runRender(const RenderArgs& args) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto frame = frameOptions(args.target);
  if (!frame) return badInput("render", frame.error().message);
  auto options = rendererOptions(args.device);
  if (!options) return badInput("render", options.error().message);
  if (args.device.threads > 0 && options->backend != render::Backend::Cpu)
    return badInput("render", "--threads applies to --backend cpu (lavapipe sizes its own pool: LP_NUM_THREADS)");
  if (auto ok = checkWritableImagePath(args.output); !ok) return badInput("render", ok.error().message);

  auto scene = scene::loadScene(args.input);
  if (!scene) return badInput("render", scene.error().message);
  for (const auto& w : scene->warnings) std::fprintf(stderr, "rtr render: warning: %s\n", w.c_str());
  const auto t1 = clock::now();

  auto renderer = render::Renderer::create(*options);
  if (!renderer) return badInput("render", renderer.error().message);
  if (args.device.verbose) printDevice(**renderer);

  auto image = (*renderer)->render(*scene, *frame);
  if (!image) return badInput("render", image.error().message);
  const auto t2 = clock::now();
  if (int rc = reportValidation("render", **renderer); rc != kExitOk) return rc;

  if (auto written = writeImage(args.output, *image); !written) return badInput("render", written.error().message);
  const auto t3 = clock::now();
  auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  if (args.device.verbose)
    std::printf("timing: load %.1f ms, device+render %.1f ms, write %.1f ms\n", ms(t0, t1), ms(t1, t2), ms(t2, t3));
  std::printf("wrote %s (%dx%d, %s, %d sample%s)\n", args.output.c_str(), image->width, image->height,
              args.target.format.c_str(), frame->samples, frame->samples == 1 ? "" : "s");
  return kExitOk;
}

} // namespace rtr::cli
