// rtr play EFFECT.json without -o: the full-pipeline mode in a window. The effect is drawn by
// render::Renderer on the window's device (RendererOptions::context) through playground::EffectPlayer,
// shown by the presenter with the overlay on top.
// Interactive: t from the real clock (from --time; F6 pauses, F5 restarts), an orbit camera (left drag
// orbits, right or middle drag or Shift+left pans, the wheel zooms, Z or Home frames the subject again;
// app/camera_input.h, the viewer's rules) that starts from what `rtr play -o` shows, F12 screenshot, Escape
// quit. The effect JSON, its shader files and their #includes are watched (playground/file_watcher.h): a
// change reloads them (EffectPlayer::reload); a failed reload keeps the last good effect on screen, its
// messages in the overlay and on stderr.
// --screenshot OUT --frames N: frames 0..N-1 at t = T + i/F with the file's camera (no input), frame N-1
// as presented written to OUT (a float frame is written as it is, as headless writes it), so it equals
// `rtr play EFFECT.json -o OUT --frames N` at the same size.
#include "app/camera_input.h"
#include "core/image_io.h"
#include "play_overlay.h"
#include "play_pipeline.h"
#include "play_surface.h"
#include "playground/file_watcher.h"
#include "render/camera_setup.h"

#include <GLFW/glfw3.h>
#include <chrono>
#include <cstdio>

namespace rtr::cli {
namespace {

using Clock = std::chrono::steady_clock;

// Declared after the surface: the player and renderer (device users) go before the device.
struct EffectSession {
  const PlayArgs& args;
  EffectSetup& setup;
  PlaySurface surface;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<playground::EffectPlayer> player;
  std::unique_ptr<playground::FileWatcher> watcher; // interactive only
  std::optional<ResizeAt> resize;
  std::filesystem::path afterReload; // RTR_PLAY_AFTER_RELOAD
  app::CameraController camera;
  bool screenshotMode() const { return !args.screenshot.empty(); }
};

struct EffectLoop {
  OverlayText overlay;
  FrameTime frameTime;
  rtr::Image image;
  bool paused = false, screenshotKey = false;
  bool reloaded = false; // a hot reload succeeded (RTR_PLAY_AFTER_RELOAD)
  int frame = 0;
  double time = 0.0;
  Clock::time_point last = Clock::now();
};

// The camera rtr play -o uses at this aspect: the subject's first camera, else the framing one.
scene::Camera defaultCamera(const scene::Scene& scene, float aspect) {
  return scene.cameras.empty() ? render::framingCamera(scene, aspect) : scene.cameras.front();
}

// Until the first move the controller follows the default camera (its framing depends on the aspect),
// so the first drag starts from what is on screen.
void syncUntouched(EffectSession& s, float aspect) {
  if (s.camera.moved()) return;
  s.camera.reset(defaultCamera(s.player->scene(), aspect), app::sceneSphere(s.player->scene()));
}

// Mouse on the camera (unless ImGui holds it): the viewer's rules (app/camera_input.h).
void applyMouse(EffectSession& s, glm::ivec2 fb) {
  const platform::InputState& in = s.surface.window->input();
  if (!in.uiWantsMouse) app::driveCameraMouse(s.camera, in, float(fb.y));
}

void handleKeys(EffectSession& s, EffectLoop& l, glm::ivec2 fb) {
  const platform::InputState& in = s.surface.window->input();
  if (in.uiWantsKeyboard) return;
  for (int key : in.keysPressed) {
    if (key == GLFW_KEY_ESCAPE) s.surface.window->requestClose();
    if (key == GLFW_KEY_F6) l.paused = !l.paused;
    if (key == GLFW_KEY_F5) l.time = s.args.time;
    if (key == GLFW_KEY_F12) l.screenshotKey = true;
    if (key == GLFW_KEY_Z || key == GLFW_KEY_HOME) {
      const float aspect = float(fb.x) / float(std::max(fb.y, 1));
      s.camera.frame(render::framingCamera(s.player->scene(), aspect), app::sceneSphere(s.player->scene()));
    }
  }
}

// A watched file changed: reload; a failure keeps the last good effect and reports why.
void pollReload(EffectSession& s, EffectLoop& l) {
  if (!s.watcher || !s.watcher->poll()) return;
  const playground::EffectPlayer::Load load = s.player->reload();
  if (load.ok) {
    l.reloaded = true;
    l.overlay.errors.clear();
    l.overlay.status = "reloaded " + s.args.input;
  } else {
    l.overlay.errors = load.message;
    std::string text = load.message;
    if (!text.empty() && text.back() != '\n') text += '\n';
    std::fputs(text.c_str(), stderr);
    std::fflush(stderr);
  }
  // The files of this attempt (a failed one too, so fixing an included file reloads).
  if (auto ok = s.watcher->setFiles(s.player->watchedFiles()); !ok)
    std::fprintf(stderr, "rtr play: warning: %s\n", ok.error().message.c_str());
}

ImDrawData* drawUi(EffectSession& s, EffectLoop& l, glm::ivec2 fb) {
  if (!s.surface.ui) return nullptr;
  char state[160];
  std::snprintf(state, sizeof state, "t = %.3f s  %dx%d  %s%s", l.time, fb.x, fb.y,
                s.setup.subject.scene.empty() ? s.setup.subject.mesh.c_str() : "scene",
                l.paused ? "  (paused)" : "");
  l.overlay.frameMs = l.frameTime.ms;
  l.overlay.presentMode = platform::presentModeName(s.surface.mode);
  l.overlay.lines = {"effect " + s.player->effect().name, state};
  l.overlay.help = "drag orbit  right drag pan  wheel zoom  Z frame\nF5 restart  F6 pause  F12 screenshot  "
                   "Esc quit";
  drawPlayOverlay(l.overlay, nullptr);
  return s.surface.ui->render();
}

int screenshots(EffectSession& s, EffectLoop& l, const rtr::Image& shown, bool finalFrame) {
  if (std::string status = keyScreenshot(l.screenshotKey, shown); !status.empty()) l.overlay.status = status;
  if (!finalFrame) return kExitOk;
  if (shown.empty()) return badInput("play", "the window was minimised at the screenshot frame");
  // A float frame goes to the file as headless writes it (core/image_io's rules), not as the 8-bit
  // swapchain clamped it.
  const bool eightBit = l.image.type == PixelType::U8;
  if (auto ok = writeScreenshot(s.args.screenshot, eightBit ? shown : l.image, l.image); !ok)
    return badInput("play", ok.error().message);
  std::printf("wrote %s (%dx%d, %s, frame %d, t = %g s)\n", s.args.screenshot.c_str(), shown.width,
              shown.height, s.args.format.c_str(), l.frame, l.time);
  s.surface.window->requestClose();
  return kExitOk;
}

int runFrame(EffectSession& s, EffectLoop& l) {
  platform::Window& window = *s.surface.window;
  if (s.resize && l.frame == s.resize->frame) window.setSize(s.resize->width, s.resize->height);
  window.pollEvents();
  if (s.surface.ui) s.surface.ui->newFrame();
  const glm::ivec2 fb = window.framebufferSize();
  const auto now = Clock::now();
  const double dt = std::chrono::duration<double>(now - l.last).count();
  l.last = now;
  l.frameTime.add(dt);
  if (fb.x <= 0 || fb.y <= 0) { // minimised: nothing to render
    if (s.surface.ui) s.surface.ui->render();
    return kExitOk;
  }
  if (!s.screenshotMode()) {
    handleKeys(s, l, fb);
    pollReload(s, l);
    syncUntouched(s, float(fb.x) / float(fb.y));
    applyMouse(s, fb);
  } else {
    l.time = s.setup.clock.startTime + double(l.frame) / s.setup.clock.fps;
  }
  render::FrameOptions frame = s.setup.frame;
  frame.width = fb.x;
  frame.height = fb.y;
  // An untouched camera renders exactly as headless (the scene's own choice); a moved one from the view.
  auto image = s.camera.moved() ? s.player->render(frame, float(l.time), s.camera.camera())
                                : s.player->render(frame, float(l.time));
  if (!image) return badInput("play", image.error().message);
  l.image = std::move(*image);
  ImDrawData* draw = drawUi(s, l, fb);
  const bool finalFrame = s.screenshotMode() && l.frame == s.args.frames - 1;
  const bool afterReload = !s.afterReload.empty() && l.reloaded;
  auto shown = s.surface.presenter->present(l.image, draw, finalFrame || l.screenshotKey || afterReload);
  if (!shown) return badInput("play", shown.error().message);
  if (int rc = validationResult(*s.surface.ctx); rc != kExitOk) return rc;
  if (int rc = screenshots(s, l, *shown, finalFrame); rc != kExitOk) return rc;
  if (afterReload)
    if (int rc = finishAfterReload(s.afterReload, *shown, *s.surface.window); rc != kExitOk) return rc;
  ++l.frame;
  if (!s.screenshotMode() && !l.paused) l.time += dt;
  return kExitOk;
}

} // namespace

int runPlayPipelineWindow(const PlayArgs& args, EffectSetup& setup) {
  auto options = windowOptions(args);
  if (!options) return badInput("play", options.error().message);
  if (int rc = loadEffect(args, setup); rc != kExitOk) return rc;
  EffectSession s{args, setup};
  s.resize = options->resize;
  s.afterReload = options->afterReload;
  auto surface = openPlaySurface(args, *options);
  if (!surface) return badInput("play", surface.error().message);
  s.surface = std::move(*surface);
  render::RendererOptions ro;
  ro.context = s.surface.ctx.get();
  auto renderer = render::Renderer::create(ro);
  if (!renderer) return badInput("play", renderer.error().message);
  s.renderer = std::move(*renderer);
  s.player = std::make_unique<playground::EffectPlayer>(*s.renderer, args.input, setup.subject);
  if (auto load = s.player->apply(std::move(*setup.check)); !load.ok) return badInput("play", load.errorLine);
  if (!s.screenshotMode()) {
    auto watcher = playground::FileWatcher::create();
    if (!watcher) return badInput("play", watcher.error().message);
    s.watcher = std::move(*watcher);
    if (auto ok = s.watcher->setFiles(s.player->watchedFiles()); !ok)
      return badInput("play", ok.error().message);
  }
  EffectLoop l;
  l.time = args.time;
  while (!s.surface.window->shouldClose())
    if (int rc = runFrame(s, l); rc != kExitOk) return rc;
  if (auto ok = s.surface.presenter->waitIdle(); !ok) return badInput("play", ok.error().message);
  return validationResult(*s.surface.ctx);
}

} // namespace rtr::cli
