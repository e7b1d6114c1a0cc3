// rtr play EFFECT.json without -o: the full-pipeline mode in a window. The effect is drawn by
// render::Renderer on the window's device (RendererOptions::context) through playground::EffectPlayer, as
// a client of the windows' frame loop (app/frame_loop.h), the overlay on top.
// Interactive: t from the real clock (from --time; F6 pauses, F5 restarts), the viewer's camera and mouse
// rules (app/camera_input.h: left drag orbits, right or middle drag or Shift+left pans, the wheel zooms; Z
// or Home frames the subject again) starting from what `rtr play -o` shows, F12 screenshot, Escape quit.
// The effect JSON, its shader files and their #includes are watched (playground/file_watcher.h): a change
// reloads them (EffectPlayer::reload); a failed reload keeps the last good effect on screen, its messages
// in the overlay and on stderr.
// --screenshot OUT --frames N: frames 0..N-1 at t = T + i/F with the file's camera (no input), frame N-1
// as presented written to OUT (a float frame is written as it is, as headless writes it), so it equals
// `rtr play EFFECT.json -o OUT --frames N` at the same size.
#include "app/camera_input.h"
#include "app/play_overlay.h"
#include "core/image_io.h"
#include "play_pipeline.h"
#include "play_window_common.h"
#include "playground/file_watcher.h"
#include "render/camera_setup.h"

#include <GLFW/glfw3.h>
#include <cstdio>

namespace rtr::cli {
namespace {

// Declared after the shell: the player and renderer (device users) go before the device.
struct EffectRig {
  app::Shell shell;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<playground::EffectPlayer> player;
  std::unique_ptr<playground::FileWatcher> watcher; // interactive only
};

// The camera rtr play -o uses at this aspect: the subject's first camera, else the framing one.
scene::Camera defaultCamera(const scene::Scene& scene, float aspect) {
  return scene.cameras.empty() ? render::framingCamera(scene, aspect) : scene.cameras.front();
}

class EffectWindow final : public app::FrameClient {
public:
  EffectWindow(const PlayArgs& args, const EffectSetup& setup, EffectRig& rig)
      : args_(args), setup_(setup), r_(rig), time_(args.time) {}
  Result<bool> update(const app::FrameContext& f) override;
  Result<const rtr::Image*> render(const app::FrameContext& f) override;
  void drawOverlay(const app::FrameContext& f) override;
  const rtr::Image& image() const { return image_; }
  double shownTime() const { return shownTime_; }

private:
  void handleKeys(const platform::InputState& in, glm::ivec2 fb);
  bool pollReload();

  const PlayArgs& args_;
  const EffectSetup& setup_;
  EffectRig& r_;
  app::CameraController camera_;
  app::OverlayText overlay_;
  app::FrameTime frameTime_;
  rtr::Image image_;
  bool paused_ = false;
  double time_, shownTime_ = 0.0; // the clock, and the time of the frame on screen
};

void EffectWindow::handleKeys(const platform::InputState& in, glm::ivec2 fb) {
  if (in.uiWantsKeyboard) return;
  for (int key : in.keysPressed) {
    if (key == GLFW_KEY_F6) paused_ = !paused_;
    if (key == GLFW_KEY_F5) time_ = args_.time;
    if (key == GLFW_KEY_Z || key == GLFW_KEY_HOME) {
      const float aspect = float(fb.x) / float(std::max(fb.y, 1));
      camera_.frame(render::framingCamera(r_.player->scene(), aspect), app::sceneSphere(r_.player->scene()));
    }
  }
}

// A watched file changed: reload; a failure keeps the last good effect and reports why. True when the
// new effect is on screen from this frame on.
bool EffectWindow::pollReload() {
  if (!r_.watcher || !r_.watcher->poll()) return false;
  const playground::EffectPlayer::Load load = r_.player->reload();
  if (load.ok) {
    overlay_.errors.clear();
    overlay_.status = "reloaded " + args_.input;
  } else {
    overlay_.errors = load.message;
    std::string text = load.message;
    if (!text.empty() && text.back() != '\n') text += '\n';
    std::fputs(text.c_str(), stderr);
    std::fflush(stderr);
  }
  // The files of this attempt (a failed one too, so fixing an included file reloads).
  if (auto ok = r_.watcher->setFiles(r_.player->watchedFiles()); !ok)
    std::fprintf(stderr, "rtr play: warning: %s\n", ok.error().message.c_str());
  return load.ok;
}

Result<bool> EffectWindow::update(const app::FrameContext& f) {
  frameTime_.add(f.seconds);
  if (f.fixed) {
    time_ = setup_.clock.startTime + double(f.frame) / setup_.clock.fps;
    return false;
  }
  handleKeys(*f.input, f.size);
  const bool reloaded = pollReload();
  // Until the first move the camera follows the default one (its framing depends on the aspect), so the
  // first drag starts from what is on screen.
  if (!camera_.moved())
    camera_.reset(defaultCamera(r_.player->scene(), float(f.size.x) / float(f.size.y)),
                  app::sceneSphere(r_.player->scene()));
  if (!f.input->uiWantsMouse) app::driveCameraMouse(camera_, *f.input, float(f.size.y));
  return reloaded;
}

Result<const rtr::Image*> EffectWindow::render(const app::FrameContext& f) {
  render::FrameOptions frame = setup_.frame;
  frame.width = f.size.x;
  frame.height = f.size.y;
  // An untouched camera renders exactly as headless (the scene's own choice); a moved one from the view.
  auto image = camera_.moved() ? r_.player->render(frame, float(time_), camera_.camera())
                               : r_.player->render(frame, float(time_));
  if (!image) return image.error();
  image_ = std::move(*image);
  shownTime_ = time_;
  if (!f.fixed && !paused_) time_ += f.seconds;
  return &image_;
}

void EffectWindow::drawOverlay(const app::FrameContext& f) {
  char state[160];
  std::snprintf(state, sizeof state, "t = %.3f s  %dx%d  %s%s", shownTime_, f.size.x, f.size.y,
                setup_.subject.scene.empty() ? setup_.subject.mesh.c_str() : "scene",
                paused_ ? "  (paused)" : "");
  overlay_.take(*f.notice);
  overlay_.frameMs = frameTime_.ms;
  overlay_.presentMode = platform::presentModeName(r_.shell.mode);
  overlay_.lines = {"effect " + r_.player->effect().name, state};
  overlay_.help = "drag orbit  right drag pan  wheel zoom  Z frame\nF5 restart  F6 pause  F12 screenshot  "
                  "Esc quit";
  app::drawPlayOverlay(overlay_, nullptr);
}

// The renderer and player on the shell's device, the effect applied, the watcher when interactive.
int openEffect(const PlayArgs& args, EffectSetup& setup, EffectRig& r) {
  render::RendererOptions ro;
  ro.context = r.shell.ctx.get();
  auto renderer = render::Renderer::create(ro);
  if (!renderer) return reportError("play", renderer.error());
  r.renderer = std::move(*renderer);
  r.player = std::make_unique<playground::EffectPlayer>(*r.renderer, args.input, setup.subject);
  if (auto load = r.player->apply(std::move(*setup.check)); !load.ok) return badInput("play", load.errorLine);
  if (!args.screenshot.empty()) return kExitOk;
  auto watcher = playground::FileWatcher::create();
  if (!watcher) return reportError("play", watcher.error());
  r.watcher = std::move(*watcher);
  if (auto ok = r.watcher->setFiles(r.player->watchedFiles()); !ok) return reportError("play", ok.error());
  return kExitOk;
}

} // namespace

int runPlayPipelineWindow(const PlayArgs& args, EffectSetup& setup) {
  auto options = windowOptions(args);
  if (!options) return reportError("play", options.error());
  if (int rc = loadEffect(args, setup); rc != kExitOk) return rc;
  EffectRig r;
  auto shell = app::openShell(options->shell);
  if (!shell) return reportError("play", shell.error());
  r.shell = std::move(*shell);
  if (int rc = openEffect(args, setup, r); rc != kExitOk) return rc;
  EffectWindow window(args, setup, r);
  const bool fixed = !args.screenshot.empty();
  auto end = app::runFrameLoop(r.shell, window, options->loop);
  if (int rc = loopResult(*r.shell.ctx, end, fixed); rc != kExitOk || !fixed) return rc;
  // A float frame goes to the file as headless writes it (core/image_io's rules), not as the 8-bit
  // swapchain clamped it.
  const rtr::Image& shown = end->finalCapture;
  const bool eightBit = window.image().type == PixelType::U8;
  if (auto ok = writeScreenshot(args.screenshot, eightBit ? shown : window.image(), window.image()); !ok)
    return reportError("play", ok.error());
  std::printf("wrote %s (%dx%d, %s, frame %d, t = %g s)\n", args.screenshot.c_str(), shown.width,
              shown.height, args.format.c_str(), args.frames - 1, window.shownTime());
  return kExitOk;
}

} // namespace rtr::cli
