// Windowed rtr play for Shadertoy and multipass programs: a playground::Multipass as a client of the
// windows' frame loop (app/frame_loop.h; see play_window.h). Order, as headless: options, screenshot path,
// the program (description, compile, channel images), then display and device.
#include "play_window.h"

#include "app/play_overlay.h"
#include "core/image_io.h"
#include "play_window_common.h"
#include "playground/headless.h"
#include "playground/headless_clock.h"
#include "playground/keyboard_texture.h"
#include "playground/live_shader.h"
#include "playground/multipass.h"
#include "playground/play_mode.h"
#include "playground/program_load.h"
#include "playground/shadertoy_mouse.h"

#include <GLFW/glfw3.h>
#include <cstdio>
#include <ctime>

namespace rtr::cli {
namespace {

// Shadertoy's iDate in a window is the local wall clock; --date replaces it by a fixed start.
glm::vec4 liveDate(const playground::CalendarDate* fixed, double time) {
  if (fixed) return playground::iDate(playground::advance(*fixed, time));
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  return {float(local.tm_year + 1900), float(local.tm_mon), float(local.tm_mday),
          float(local.tm_hour * 3600 + local.tm_min * 60 + local.tm_sec)};
}

// The program and its device users, declared after the shell so they go before the device.
struct ProgramRig {
  app::Shell shell;
  playground::PlayMode mode = playground::PlayMode::Shadertoy;
  std::unique_ptr<playground::LiveShader> live;         // interactive only
  std::shared_ptr<const playground::ProgramBuild> good; // the last good build
  std::unique_ptr<playground::Multipass> pass;
  playground::ProgramUniforms uniforms;
  gfx::ColorFormat format = gfx::ColorFormat::RGBA8_UNORM;
  playground::HeadlessClock clock; // the fixed run's inputs (and --mouse/--date); size = the pass's
  bool fixedDate = false;
};

Result<std::unique_ptr<playground::Multipass>> createPass(const ProgramRig& r, glm::ivec2 size) {
  return playground::Multipass::create(*r.shell.ctx, r.good->program(),
                                       {uint32_t(size.x), uint32_t(size.y), r.format});
}

// The program in the window: iTime from the real clock (F6 pauses, F5 restarts), iMouse, the keyboard
// texture, hot reload; in the fixed run the headless clock's inputs.
class ProgramWindow final : public app::FrameClient {
public:
  ProgramWindow(const PlayArgs& args, ProgramRig& rig) : args_(args), r_(rig), time_(args.time) {}
  Result<bool> update(const app::FrameContext& f) override;
  Result<const rtr::Image*> render(const app::FrameContext& f) override;
  void drawOverlay(const app::FrameContext& f) override;
  const rtr::Image& image() const { return image_; }
  const playground::ShadertoyInputs& inputs() const { return inputs_; }

private:
  Result<void> ensurePass(glm::ivec2 size);
  bool pollReload();
  Result<void> handleKeys(const platform::InputState& in);
  void updateKeyboard(const app::FrameContext& f);
  playground::ShadertoyInputs frameInputs(const app::FrameContext& f);

  const PlayArgs& args_;
  ProgramRig& r_;
  playground::ShadertoyMouse mouse_;
  app::OverlayText overlay_;
  app::FrameTime frameTime_;
  playground::ShadertoyInputs inputs_;
  rtr::Image image_; // the last rendered frame (shown again while paused)
  bool paused_ = false;
  int frame_ = 0; // iFrame: frames rendered since the start or F5
  double time_;
};

// The pass at the framebuffer size (a new size recreates it: Multipass buffers are not resized).
Result<void> ProgramWindow::ensurePass(glm::ivec2 size) {
  if (r_.pass && r_.clock.width == size.x && r_.clock.height == size.y) return {};
  r_.pass.reset();
  auto pass = createPass(r_, size);
  if (!pass) return pass.error();
  r_.pass = std::move(*pass);
  r_.clock.width = size.x;
  r_.clock.height = size.y;
  return {};
}

// A new build from the worker: swap the program when it compiled and its pass could be made, keep the
// last good one otherwise (its messages go to the overlay; LiveShader printed them on stderr).
// Returns true when the new program is on screen from this frame on.
bool ProgramWindow::pollReload() {
  if (!r_.live) return false;
  auto u = r_.live->poll();
  if (!u) return false;
  overlay_.errors = u->ok ? std::string() : u->messages;
  if (!u->ok) return false;
  auto previous = r_.good;
  r_.good = u->as<playground::ProgramBuild>();
  auto pass = createPass(r_, {r_.clock.width, r_.clock.height});
  if (!pass) {
    r_.good = previous;
    overlay_.errors = pass.error().message;
    std::fprintf(stderr, "rtr play: %s\n", pass.error().message.c_str());
    return false;
  }
  r_.pass = std::move(*pass);
  r_.uniforms.update(r_.good->compiled);
  return true;
}

Result<void> ProgramWindow::handleKeys(const platform::InputState& in) {
  if (in.uiWantsKeyboard) return {};
  for (int key : in.keysPressed) {
    if (key == GLFW_KEY_F6) paused_ = !paused_;
    if (key == GLFW_KEY_F5) { // iTime, iFrame and the buffers back to 0
      frame_ = 0;
      time_ = args_.time;
      RTR_TRY(r_.pass->restart());
    }
  }
  return {};
}

Result<bool> ProgramWindow::update(const app::FrameContext& f) {
  RTR_TRY(ensurePass(f.size));
  if (!f.fixed) RTR_TRY(handleKeys(*f.input));
  frameTime_.add(f.seconds);
  return pollReload();
}

// Shadertoy's keyboard texture from this frame's keys (none while ImGui has the keyboard). In the fixed
// run only the scripted keys count (they are never held), so a run equals headless without them.
void ProgramWindow::updateKeyboard(const app::FrameContext& f) {
  const platform::InputState& in = *f.input;
  std::vector<int> held, pressed;
  if (!in.uiWantsKeyboard) {
    if (!f.fixed)
      for (int key : playground::KeyboardTexture::mappedGlfwKeys())
        if (in.keyDown(key)) held.push_back(key);
    pressed = in.keysPressed;
  }
  r_.pass->keyboard().update(held, pressed);
}

// The fixed run: the headless clock's frame. Interactive: real time, mouse, date.
playground::ShadertoyInputs ProgramWindow::frameInputs(const app::FrameContext& f) {
  if (f.fixed) return playground::inputsForFrame(r_.clock, f.frame);
  // The left button and cursor as iMouse (playground/shadertoy_mouse.h); a click ImGui takes is not ours.
  const platform::InputState& m = *f.input;
  mouse_.update(m.buttons[0], m.pressed[0] && !m.uiWantsMouse,
                glm::vec2(float(m.mouse.x), float(r_.clock.height) - float(m.mouse.y)));
  playground::ShadertoyInputs in = playground::inputsForFrame(r_.clock, 0);
  in.time = float(time_);
  in.timeDelta = float(f.seconds);
  in.frameRate = f.seconds > 0 ? float(1.0 / f.seconds) : 60.0f;
  in.frame = frame_;
  in.mouse = mouse_.iMouse();
  in.date = liveDate(r_.fixedDate ? &r_.clock.date : nullptr, time_ - args_.time);
  return in;
}

Result<const rtr::Image*> ProgramWindow::render(const app::FrameContext& f) {
  if (paused_ && !image_.empty()) return &image_; // the last frame again
  updateKeyboard(f);
  inputs_ = frameInputs(f);
  auto image = r_.pass->render(inputs_, /*readback=*/true, r_.uniforms.bytes());
  if (!image) return image.error();
  image_ = std::move(*image);
  ++frame_;
  time_ += f.seconds;
  return &image_;
}

void ProgramWindow::drawOverlay(const app::FrameContext& f) {
  char state[128];
  std::snprintf(state, sizeof state, "iTime %.3f  iFrame %d  %dx%d%s", double(inputs_.time), inputs_.frame,
                int(inputs_.resolution.x), int(inputs_.resolution.y), paused_ ? "  (paused)" : "");
  overlay_.take(*f.notice);
  overlay_.frameMs = frameTime_.ms;
  overlay_.presentMode = platform::presentModeName(r_.shell.mode);
  overlay_.lines = {state};
  overlay_.help = "F5 restart  F6 pause  F12 screenshot  Esc quit";
  app::drawPlayOverlay(overlay_, &r_.uniforms); // also in screenshots: no input, so the values stay
}

// The options and the clock, checked before any file is read. Error: the line to print.
Result<void> configure(const PlayArgs& args, ProgramRig& r) {
  r.clock.width = args.width;
  r.clock.height = args.height;
  r.clock.startTime = args.time;
  r.clock.frames = args.frames;
  r.clock.fps = args.fps;
  if (!args.mouse.empty()) {
    auto mouse = playground::parseMouseOption(args.mouse);
    if (!mouse) return mouse.error();
    r.clock.mouse = *mouse;
  }
  if (!args.date.empty()) {
    auto date = playground::parseDate(args.date);
    if (!date) return date.error();
    r.clock.date = *date;
    r.fixedDate = true;
  }
  RTR_TRY(playground::check(r.clock));
  if (!gfx::parse(args.format, r.format))
    return makeError("--format " + args.format + ": expected unorm, srgb or float");
  auto mode = playground::detectPlayMode(args.input);
  if (!mode) return mode.error();
  r.mode = *mode;
  return {};
}

// Hot reload only when a person is watching: the worker, and its first build (of the same files; newer
// if one changed meanwhile) when it is good.
Result<void> startLiveShader(const PlayArgs& args, ProgramRig& r) {
  auto live =
      playground::LiveShader::start(playground::programBuildFunction(args.input, r.mode, args.channels));
  if (!live) return live.error();
  r.live = std::move(*live);
  if (auto u = r.live->poll(); u && u->ok) {
    r.good = u->as<playground::ProgramBuild>();
    r.uniforms.update(r.good->compiled);
  }
  return {};
}

// The fixed run's file, as presented (a float file from the frame itself, as headless writes it).
int writeFinal(const PlayArgs& args, const ProgramWindow& w, const rtr::Image& shown) {
  const std::filesystem::path out = args.screenshot;
  if (auto ok = writeScreenshot(out, shown, playground::imageForFile(w.image(), out)); !ok)
    return reportError("play", ok.error());
  std::printf("wrote %s (%dx%d, %s, frame %d, iTime = %g s)\n", args.screenshot.c_str(), shown.width,
              shown.height, args.format.c_str(), w.inputs().frame, double(w.inputs().time));
  return kExitOk;
}

} // namespace

int runPlayWindow(const PlayArgs& args) {
  ProgramRig r;
  if (auto ok = configure(args, r); !ok) return reportError("play", ok.error());
  auto options = windowOptions(args);
  if (!options) return reportError("play", options.error());
  const bool fixed = !args.screenshot.empty();
  auto first =
      std::make_shared<playground::ProgramBuild>(playground::buildProgram(args.input, r.mode, args.channels));
  if (!first->ok()) return printBuildErrors(*first, args.input);
  if (fixed) std::fputs(first->warnings().c_str(), stderr); // LiveShader prints them otherwise
  r.good = first;
  r.uniforms.update(first->compiled);
  auto shell = app::openShell(options->shell);
  if (!shell) return reportError("play", shell.error());
  r.shell = std::move(*shell);
  if (!fixed)
    if (auto ok = startLiveShader(args, r); !ok) return reportError("play", ok.error());
  ProgramWindow window(args, r);
  auto end = app::runFrameLoop(r.shell, window, options->loop);
  if (int rc = loopResult(*r.shell.ctx, end, fixed); rc != kExitOk || !fixed) return rc;
  return writeFinal(args, window, end->finalCapture);
}

} // namespace rtr::cli
