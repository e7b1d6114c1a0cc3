// rtr view SCENE.json|FILE.gltf|FILE.glb: the scene in a window (GLFW + Vulkan swapchain) with the ImGui
// overlay, an interactive camera, animation controls and the backend toggle (app/viewer_*.h), run by the
// one frame loop of the windows (app/frame_loop.h).
// With --screenshot OUT.png, frames 0..N-1 run at the fixed animation times T + i/60 (not the clock) and
// the last one's capture (read back from the swapchain image before the overlay) is written; it equals
// `rtr render --time T+(N-1)/60` of the same size. Order, for the "nothing half-written" rule: options and
// the output path, then the window (no display: one line, exit 2), device, scene; the file is written to
// a temporary and renamed (core/image_io.h). Validation messages are printed and fail the run (exit 1).
#include "cmd_view.h"

#include "app/frame_loop.h"
#include "app/viewer_window.h"
#include "core/image_io.h"
#include "scene/load.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>

namespace rtr::cli {

CLI::App* addViewCommand(CLI::App& app, ViewArgs& args) {
  CLI::App* cmd = app.add_subcommand("view", "View a scene or glTF file in a window (orbit, fly, overlay)");
  cmd->add_option("scene", args.input, "Scene JSON (.json) or glTF 2.0 (.gltf, .glb)")->required();
  addTargetOptions(*cmd, args.target);
  cmd->add_option("--device", args.device,
                  "Vulkan device: index or name substring (default: first non-CPU, else lavapipe)");
  cmd->add_flag("--validate", args.validate,
                "Run under VK_LAYER_KHRONOS_validation with synchronization validation; any message fails");
  cmd->add_option("--present", args.present, "Present mode: fifo, mailbox or immediate (when offered)")
      ->capture_default_str();
  cmd->add_option("--screenshot", args.screenshot,
                  "Run --frames N frames at animation time T + i/60, write the last frame's capture, exit");
  cmd->add_option("--frames", args.frames, "Frames to run with --screenshot (the last one is written)")
      ->capture_default_str();
  cmd->add_option("--time", args.time, "Animation time of the first frame, in seconds")
      ->capture_default_str();
  cmd->add_flag("--no-ui", args.noUi, "No ImGui overlay");
  cmd->add_flag("--screenshot-ui", args.screenshotUi,
                "Screenshots include the overlay, as the window shows it (default: the frame alone)");
  cmd->add_option("--resize-at", args.resizeAt, "F:WxH: resize the window before frame F (for tests)");
  cmd->add_option(
      "--keys", args.keys,
      "F:KEY,...: press KEY (a letter, digit, space, period, comma, home, f12, escape) at frame F, "
      "as if typed (for tests; also in the --screenshot run)");
  return cmd;
}

namespace {

struct ViewOptions {
  render::FrameOptions frame;
  app::ShellOptions shell;
  app::LoopOptions loop;
};

Result<ViewOptions> viewOptions(const ViewArgs& args) {
  ViewOptions o;
  auto frame = frameOptions(args.target);
  if (!frame) return frame.error();
  o.frame = *frame;
  auto mode = platform::parsePresentMode(args.present);
  if (!mode) return mode.error();
  if (!args.resizeAt.empty()) {
    auto resize = app::parseResizeAt(args.resizeAt, "--resize-at " + args.resizeAt);
    if (!resize) return resize.error();
    o.loop.resize = *resize;
  }
  auto keys = app::parseKeyScript(args.keys, "--keys " + args.keys);
  if (!keys) return keys.error();
  o.loop.keys = std::move(*keys);
  if (!std::isfinite(args.time)) return makeError("--time must be a finite number of seconds");
  if (args.frames < 1) return makeError("--frames " + std::to_string(args.frames) + ": must be 1 or more");
  if (!args.screenshot.empty()) {
    RTR_TRY(checkWritableImagePath(args.screenshot));
    o.loop.fixedFrames = args.frames;
  }
  o.loop.name = "rtr view";
  o.loop.screenshotPrefix = "rtr-view";
  o.shell = {"rtr view: " + args.input, o.frame.width, o.frame.height, args.device, args.validate, *mode,
             args.screenshotUi,         !args.noUi};
  return o;
}

// The session after the shell, so it (a device user) goes before the device.
struct ViewRig {
  app::Shell shell;
  std::unique_ptr<app::ViewerSession> session;
};

Result<ViewRig> openRig(const ViewArgs& args, const ViewOptions& o) {
  // The scene first: a bad file is that file's error, with or without a display.
  auto scene = scene::loadScene(args.input);
  if (!scene) return scene.error();
  ViewRig rig;
  auto shell = app::openShell(o.shell);
  if (!shell) return shell.error();
  rig.shell = std::move(*shell);
  app::ViewerOptions vo;
  vo.scene = args.input;
  vo.frame = o.frame;
  vo.time = args.time;
  vo.play = args.screenshot.empty();
  auto session = app::ViewerSession::create(std::move(*scene), vo, *rig.shell.ctx);
  if (!session) return session.error();
  rig.session = std::move(*session);
  for (const auto& w : rig.session->scene().warnings)
    std::fprintf(stderr, "rtr view: warning: %s\n", w.c_str());
  return rig;
}

} // namespace

int runView(const ViewArgs& args) {
  auto options = viewOptions(args);
  if (!options) return reportError("view", options.error());
  auto rig = openRig(args, *options);
  if (!rig) return reportError("view", rig.error());
  app::ViewerWindow client(*rig->session, *rig->shell.presenter, args.time);
  auto end = app::runFrameLoop(rig->shell, client, options->loop);
  if (int rc = reportValidation("view", rig->shell.ctx->messages()); rc != kExitOk) return rc;
  if (!end) return reportError("view", end.error());
  if (args.screenshot.empty()) return kExitOk;
  const rtr::Image& shot = end->finalCapture;
  if (shot.empty()) return badInput("view", "the window closed or was minimised before the screenshot frame");
  if (auto written = writeImage(args.screenshot, shot); !written) return reportError("view", written.error());
  std::printf("wrote %s (%dx%d)\n", args.screenshot.c_str(), shot.width, shot.height);
  return kExitOk;
}

} // namespace rtr::cli
