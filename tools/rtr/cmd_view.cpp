// rtr view SCENE.json|FILE.gltf|FILE.glb: the scene in a window (GLFW + Vulkan swapchain) with the ImGui
// overlay, an interactive camera, animation controls and the backend toggle (platform/viewer_*.h).
// With --screenshot OUT.png, frames 0..N-1 run at the fixed animation times T + i/60 (not the clock) and
// the last one's capture (read back from the swapchain image before the overlay) is written; it equals
// `rtr render --time T+(N-1)/60` of the same size. Order, for the "nothing half-written" rule: options and
// the output path, then the window (no display: one line, exit 2), device, scene; the file is written to
// a temporary and renamed (core/image_io.h). Validation messages are printed and fail the run (exit 1).
#include "cmd_view.h"

#include "app/viewer_input.h"
#include "app/viewer_panels.h"
#include "app/viewer_session.h"
#include "core/image_io.h"
#include "key_script.h"
#include "platform/imgui_layer.h"
#include "platform/presenter.h"
#include "platform/window.h"
#include "scene/load.h"
#include "vk/context.h"

#include <GLFW/glfw3.h>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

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

struct ResizeAt {
  int frame = -1, width = 0, height = 0;
};

Result<ResizeAt> parseResizeAt(const std::string& text) {
  ResizeAt r;
  char tail = 0;
  if (text.empty()) return r;
  if (std::sscanf(text.c_str(), "%d:%dx%d%c", &r.frame, &r.width, &r.height, &tail) != 3 || r.frame < 0 ||
      r.width <= 0 || r.height <= 0)
    return makeError("--resize-at " + text + ": expected F:WxH (frame index, new window size)");
  return r;
}

// The window's objects, declared so that they are destroyed in reverse: overlay, session, presenter,
// device, window.
struct ViewRig {
  std::unique_ptr<platform::Window> window;
  std::unique_ptr<vk::Context> ctx;
  std::unique_ptr<platform::Presenter> presenter;
  std::unique_ptr<app::ViewerSession> session;
  std::unique_ptr<platform::ImGuiLayer> imgui;
};

Result<ViewRig> openRig(const ViewArgs& args, const render::FrameOptions& frame, platform::PresentMode mode) {
  // The scene first: a bad file is that file's error, with or without a display.
  auto scene = scene::loadScene(args.input);
  if (!scene) return scene.error();
  ViewRig rig;
  auto window = platform::Window::create({"rtr view: " + args.input, frame.width, frame.height});
  if (!window) return window.error();
  rig.window = std::move(*window);
  auto ctx = vk::Context::create({args.device,
                                  args.validate,
                                  platform::Window::requiredInstanceExtensions(),
                                  {VK_KHR_SWAPCHAIN_EXTENSION_NAME}});
  if (!ctx) return ctx.error();
  rig.ctx = std::move(*ctx);
  auto presenter = platform::Presenter::create(*rig.ctx, *rig.window, {mode, 2});
  if (!presenter) return presenter.error();
  rig.presenter = std::move(*presenter);
  rig.presenter->setCaptureOverlay(args.screenshotUi);
  app::ViewerOptions vo;
  vo.scene = args.input;
  vo.frame = frame;
  vo.time = args.time;
  vo.play = args.screenshot.empty();
  auto session = app::ViewerSession::create(std::move(*scene), vo, *rig.ctx);
  if (!session) return session.error();
  rig.session = std::move(*session);
  for (const auto& w : rig.session->scene().warnings)
    std::fprintf(stderr, "rtr view: warning: %s\n", w.c_str());
  if (!args.noUi) {
    auto imgui = platform::ImGuiLayer::create(*rig.ctx, *rig.window, *rig.presenter);
    if (!imgui) return imgui.error();
    rig.imgui = std::move(*imgui);
  }
  return rig;
}

// The window loop. Returns an exit code.
int runLoop(ViewRig& rig, const ViewArgs& args, const ResizeAt& resize, const KeyScript& keys) {
  using clock = std::chrono::steady_clock;
  const bool fixed = !args.screenshot.empty();
  app::FrameHistory history;
  bool showUi = rig.imgui != nullptr;
  auto last = clock::now();
  for (int i = 0; fixed ? i < args.frames : !rig.window->shouldClose(); ++i) {
    if (i == resize.frame) rig.window->setSize(resize.width, resize.height);
    rig.window->pollEvents();
    const auto now = clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    if (rig.imgui) rig.imgui->newFrame();
    const glm::ivec2 fb = rig.window->framebufferSize();
    // The screenshot path ignores the clock and the window's input (only scripted keys reach it).
    platform::InputState scripted;
    platform::InputState& input = fixed ? scripted : rig.window->input();
    for (auto [it, stop] = keys.equal_range(i); it != stop; ++it) input.keysPressed.push_back(it->second);
    if (fixed)
      rig.session->clock().set(args.time + i / 60.0);
    else
      rig.session->clock().advance(dt);
    const app::ViewerRequests req = app::applyViewerInput(*rig.session, input, dt, glm::vec2(fb));
    if (req.quit && !fixed) rig.window->requestClose();
    if (req.toggleUi) showUi = !showUi;
    if (fixed) rig.session->clock().set(args.time + i / 60.0); // a step key must not move the fixed time
    if (fb.x <= 0 || fb.y <= 0) {
      if (rig.imgui) rig.imgui->render(); // close the ImGui frame opened above
      continue;
    }
    rig.session->setPresentMilliseconds(rig.presenter->lastPassMilliseconds());
    auto image = rig.session->renderFrame(fb.x, fb.y);
    if (!image) return badInput("view", image.error().message);
    ImDrawData* overlay = nullptr;
    if (rig.imgui) {
      if (showUi) app::drawViewerPanels(*rig.session, history);
      overlay = rig.imgui->render();
    }
    const bool last = fixed && i == args.frames - 1;
    const bool capture = req.screenshot || last;
    auto shot = rig.presenter->present(*image, overlay, capture);
    if (!shot) {
      std::fprintf(stderr, "rtr view: %s\n", shot.error().message.c_str());
      return kExitFailure;
    }
    if (capture && !shot->empty()) {
      std::vector<std::string> paths;
      if (req.screenshot) paths.push_back(nextFreeImageName("rtr-view"));
      if (last) paths.push_back(args.screenshot);
      for (const auto& path : paths) {
        if (auto written = writeImage(path, *shot); !written)
          return badInput("view", written.error().message);
        std::printf("wrote %s (%dx%d)\n", path.c_str(), shot->width, shot->height);
      }
    }
    history.push(float(dt * 1000.0));
  }
  return kExitOk;
}

} // namespace

int runView(const ViewArgs& args) {
  auto frame = frameOptions(args.target);
  if (!frame) return badInput("view", frame.error().message);
  auto mode = platform::parsePresentMode(args.present);
  if (!mode) return badInput("view", mode.error().message);
  auto resize = parseResizeAt(args.resizeAt);
  if (!resize) return badInput("view", resize.error().message);
  auto keys = parseKeyScript(args.keys, "--keys " + args.keys);
  if (!keys) return badInput("view", keys.error().message);
  if (!std::isfinite(args.time)) return badInput("view", "--time must be a finite number of seconds");
  if (args.frames < 1)
    return badInput("view", "--frames " + std::to_string(args.frames) + ": must be 1 or more");
  if (!args.screenshot.empty())
    if (auto ok = checkWritableImagePath(args.screenshot); !ok) return badInput("view", ok.error().message);

  auto rig = openRig(args, *frame, *mode);
  if (!rig) return badInput("view", rig.error().message);
  int rc = runLoop(*rig, args, *resize, *keys);
  if (auto idle = rig->presenter->waitIdle(); !idle && rc == kExitOk) {
    std::fprintf(stderr, "rtr view: %s\n", idle.error().message.c_str());
    rc = kExitFailure;
  }
  const auto messages = rig->session->validationMessages();
  for (const auto& m : messages) std::fprintf(stderr, "rtr view: %s\n", m.c_str());
  if (!messages.empty()) {
    std::fprintf(stderr, "rtr view: failed: %zu validation message(s)\n", messages.size());
    return kExitFailure;
  }
  return rc;
}

} // namespace rtr::cli
