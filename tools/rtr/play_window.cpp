// Windowed rtr play for Shadertoy and multipass programs: window + presenter + ImGui overlay around a
// playground::Multipass (see play_window.h). Order, as headless: options, screenshot path, the program
// (description, compile, channel images), then display and device.
#include "play_window.h"

#include "core/image_io.h"
#include "play_overlay.h"
#include "play_surface.h"
#include "playground/headless.h"
#include "playground/headless_clock.h"
#include "playground/keyboard_texture.h"
#include "playground/live_shader.h"
#include "playground/multipass.h"
#include "playground/play_mode.h"
#include "playground/program_load.h"
#include "playground/shadertoy_mouse.h"

#include <GLFW/glfw3.h>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <optional>

namespace rtr::cli {
namespace {

using Clock = std::chrono::steady_clock;

// The window's left button and cursor as Shadertoy's iMouse (playground/shadertoy_mouse.h); a click
// that ImGui takes is not the shader's.
struct MouseInput {
  playground::ShadertoyMouse state;
  void update(const platform::InputState& in, int passHeight) {
    const glm::vec2 p(float(in.mouse.x), float(passHeight) - float(in.mouse.y));
    state.update(in.buttons[0], in.pressed[0] && !in.uiWantsMouse, p);
  }
  glm::vec4 iMouse() const { return state.iMouse(); }
};

// Shadertoy's iDate in a window is the local wall clock; --date replaces it by a fixed start.
glm::vec4 liveDate(const playground::CalendarDate* fixed, double time) {
  if (fixed) return playground::iDate(playground::advance(*fixed, time));
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  return {float(local.tm_year + 1900), float(local.tm_mon), float(local.tm_mday),
          float(local.tm_hour * 3600 + local.tm_min * 60 + local.tm_sec)};
}

// Everything the frame loop needs. The surface is declared first so the Multipass (a device user) goes
// before the device.
struct Session {
  const PlayArgs& args;
  PlaySurface surface;
  playground::PlayMode mode = playground::PlayMode::Shadertoy;
  std::unique_ptr<playground::LiveShader> live;         // interactive only
  std::shared_ptr<const playground::ProgramBuild> good; // the last good build
  std::unique_ptr<playground::Multipass> pass;
  playground::ProgramUniforms uniforms;
  gfx::ColorFormat format = gfx::ColorFormat::RGBA8_UNORM;
  std::optional<ResizeAt> resize;
  std::multimap<int, int> scriptedKeys; // RTR_PLAY_KEYS
  std::filesystem::path afterReload;    // RTR_PLAY_AFTER_RELOAD
  playground::HeadlessClock clock;      // screenshot mode's inputs (and --mouse/--date); size = the pass's
  bool fixedDate = false;
  bool screenshotMode() const { return !args.screenshot.empty(); }
};

Result<std::unique_ptr<playground::Multipass>> createPass(const Session& s, glm::ivec2 size) {
  return playground::Multipass::create(*s.surface.ctx, s.good->program(),
                                       {uint32_t(size.x), uint32_t(size.y), s.format});
}

// The pass at the framebuffer size (a new size recreates it: Multipass buffers are not resized).
Result<void> ensurePass(Session& s, glm::ivec2 size) {
  if (s.pass && s.clock.width == size.x && s.clock.height == size.y) return {};
  s.pass.reset();
  auto pass = createPass(s, size);
  if (!pass) return pass.error();
  s.pass = std::move(*pass);
  s.clock.width = size.x;
  s.clock.height = size.y;
  return {};
}

// A new build from the worker: swap the program when it compiled and its pass could be made, keep the
// last good one otherwise (its messages go to the overlay; LiveShader printed them on stderr).
// Returns true when the new program is on screen from this frame on.
bool pollReload(Session& s, OverlayText& overlay) {
  if (!s.live) return false;
  auto u = s.live->poll();
  if (!u) return false;
  overlay.errors = u->ok ? std::string() : u->messages;
  if (!u->ok) return false;
  auto previous = s.good;
  s.good = u->as<playground::ProgramBuild>();
  auto pass = createPass(s, {s.clock.width, s.clock.height});
  if (!pass) {
    s.good = previous;
    overlay.errors = pass.error().message;
    std::fprintf(stderr, "rtr play: %s\n", pass.error().message.c_str());
    return false;
  }
  s.pass = std::move(*pass);
  s.uniforms.update(s.good->compiled);
  return true;
}

// The frame loop's state between frames.
struct LoopState {
  MouseInput mouse;
  OverlayText overlay;
  FrameTime frameTime;
  playground::ShadertoyInputs inputs;
  rtr::Image image; // the last rendered frame (shown again while paused)
  bool paused = false, screenshotKey = false;
  bool reloaded = false; // a hot reload succeeded (RTR_PLAY_AFTER_RELOAD)
  int frame = 0;
  double time = 0.0;
  Clock::time_point last = Clock::now();
};

void restart(Session& s, LoopState& l) {
  l.frame = 0;
  l.time = s.args.time;
  s.pass->restart();
}

void handleKeys(Session& s, LoopState& l) {
  const platform::InputState& in = s.surface.window->input();
  if (in.uiWantsKeyboard) return;
  for (int key : in.keysPressed) {
    if (key == GLFW_KEY_ESCAPE) s.surface.window->requestClose();
    if (key == GLFW_KEY_F6) l.paused = !l.paused;
    if (key == GLFW_KEY_F5) restart(s, l);
    if (key == GLFW_KEY_F12) l.screenshotKey = true;
  }
}

// Shadertoy's keyboard texture from this frame's keys (none while ImGui has the keyboard). With
// --screenshot only the scripted keys count (they are never held), so a run equals headless without them.
void updateKeyboard(Session& s) {
  const platform::InputState& in = s.surface.window->input();
  std::vector<int> held, pressed;
  if (!in.uiWantsKeyboard) {
    if (!s.screenshotMode())
      for (int key : playground::KeyboardTexture::mappedGlfwKeys())
        if (in.keyDown(key)) held.push_back(key);
    pressed = in.keysPressed;
  }
  s.pass->keyboard().update(held, pressed);
}

// Screenshot mode: the headless clock's frame. Interactive: real time, mouse, date.
playground::ShadertoyInputs frameInputs(Session& s, LoopState& l, double dt) {
  if (s.screenshotMode()) return playground::inputsForFrame(s.clock, l.frame);
  l.mouse.update(s.surface.window->input(), s.clock.height);
  playground::ShadertoyInputs in = playground::inputsForFrame(s.clock, 0);
  in.time = float(l.time);
  in.timeDelta = float(dt);
  in.frameRate = dt > 0 ? float(1.0 / dt) : 60.0f;
  in.frame = l.frame;
  in.mouse = l.mouse.iMouse();
  in.date = liveDate(s.fixedDate ? &s.clock.date : nullptr, l.time - s.args.time);
  return in;
}

ImDrawData* drawUi(Session& s, LoopState& l) {
  if (!s.surface.ui) return nullptr;
  char state[128];
  std::snprintf(state, sizeof state, "iTime %.3f  iFrame %d  %dx%d%s", double(l.inputs.time), l.inputs.frame,
                int(l.inputs.resolution.x), int(l.inputs.resolution.y), l.paused ? "  (paused)" : "");
  l.overlay.frameMs = l.frameTime.ms;
  l.overlay.presentMode = platform::presentModeName(s.surface.mode);
  l.overlay.lines = {state};
  l.overlay.help = "F5 restart  F6 pause  F12 screenshot  Esc quit";
  drawPlayOverlay(l.overlay, &s.uniforms); // also in screenshots: no input, so the values stay
  return s.surface.ui->render();
}

// F12 and --screenshot after the frame was presented. kExitOk to go on.
int screenshots(Session& s, LoopState& l, const rtr::Image& shown, bool finalFrame) {
  if (std::string status = keyScreenshot(l.screenshotKey, shown); !status.empty()) l.overlay.status = status;
  if (!finalFrame) return kExitOk;
  if (shown.empty()) return badInput("play", "the window was minimised at the screenshot frame");
  const std::filesystem::path out = s.args.screenshot;
  if (auto ok = writeScreenshot(out, shown, playground::imageForFile(l.image, out)); !ok)
    return badInput("play", ok.error().message);
  std::printf("wrote %s (%dx%d, %s, frame %d, iTime = %g s)\n", s.args.screenshot.c_str(), shown.width,
              shown.height, s.args.format.c_str(), l.frame, double(l.inputs.time));
  s.surface.window->requestClose();
  return kExitOk;
}

// One frame: events, keys, reload, render (unless paused), overlay, present. kExitOk to go on.
int runFrame(Session& s, LoopState& l) {
  platform::Window& window = *s.surface.window;
  if (s.resize && l.frame == s.resize->frame) window.setSize(s.resize->width, s.resize->height);
  window.pollEvents();
  platform::InputState& input = window.input();
  if (s.screenshotMode()) input.keysPressed.clear(); // the headless clock's run: scripted keys only
  for (auto [it, stop] = s.scriptedKeys.equal_range(l.frame); it != stop; ++it)
    input.keysPressed.push_back(it->second);
  if (s.surface.ui) s.surface.ui->newFrame();
  const glm::ivec2 fb = window.framebufferSize();
  if (fb.x > 0 && fb.y > 0)
    if (auto ok = ensurePass(s, fb); !ok) return badInput("play", ok.error().message);
  if (!s.screenshotMode()) handleKeys(s, l);
  const auto now = Clock::now();
  const double dt = std::chrono::duration<double>(now - l.last).count();
  l.last = now;
  l.frameTime.add(dt);
  l.reloaded = pollReload(s, l.overlay) || l.reloaded;
  if (!s.pass) { // no framebuffer yet (minimised before the first frame): nothing to render or show
    if (s.surface.ui) s.surface.ui->render();
    return kExitOk;
  }
  const bool render = !l.paused || l.image.empty();
  if (render) {
    updateKeyboard(s);
    l.inputs = frameInputs(s, l, dt);
    l.image = s.pass->render(l.inputs, /*readback=*/true, s.uniforms.bytes());
  }
  ImDrawData* draw = drawUi(s, l);
  const bool finalFrame = s.screenshotMode() && l.frame == s.args.frames - 1;
  const bool afterReload = !s.afterReload.empty() && l.reloaded;
  auto shown = s.surface.presenter->present(l.image, draw, finalFrame || l.screenshotKey || afterReload);
  if (!shown) return badInput("play", shown.error().message);
  if (int rc = validationResult(*s.surface.ctx); rc != kExitOk) return rc;
  if (int rc = screenshots(s, l, *shown, finalFrame); rc != kExitOk) return rc;
  if (afterReload)
    if (int rc = finishAfterReload(s.afterReload, *shown, *s.surface.window); rc != kExitOk) return rc;
  if (render) {
    ++l.frame;
    l.time += dt;
  }
  return kExitOk;
}

int frameLoop(Session& s) {
  LoopState l;
  l.time = s.args.time;
  while (!s.surface.window->shouldClose())
    if (int rc = runFrame(s, l); rc != kExitOk) return rc;
  if (auto ok = s.surface.presenter->waitIdle(); !ok) return badInput("play", ok.error().message);
  return validationResult(*s.surface.ctx);
}

// The options and the clock, checked before any file is read. Error: the line to print.
Result<void> configure(Session& s) {
  const PlayArgs& args = s.args;
  s.clock.width = args.width;
  s.clock.height = args.height;
  s.clock.startTime = args.time;
  s.clock.frames = args.frames;
  s.clock.fps = args.fps;
  if (!args.mouse.empty()) {
    auto mouse = playground::parseMouseOption(args.mouse);
    if (!mouse) return mouse.error();
    s.clock.mouse = *mouse;
  }
  if (!args.date.empty()) {
    auto date = playground::parseDate(args.date);
    if (!date) return date.error();
    s.clock.date = *date;
    s.fixedDate = true;
  }
  RTR_TRY(playground::check(s.clock));
  if (!gfx::parse(args.format, s.format))
    return makeError("--format " + args.format + ": expected unorm, srgb or float");
  auto mode = playground::detectPlayMode(args.input);
  if (!mode) return mode.error();
  s.mode = *mode;
  return {};
}

} // namespace

int runPlayWindow(const PlayArgs& args) {
  Session s{args};
  if (auto ok = configure(s); !ok) return badInput("play", ok.error().message);
  auto options = windowOptions(args);
  if (!options) return badInput("play", options.error().message);
  s.resize = options->resize;
  s.scriptedKeys = options->keys;
  s.afterReload = options->afterReload;

  auto first =
      std::make_shared<playground::ProgramBuild>(playground::buildProgram(args.input, s.mode, args.channels));
  if (!first->ok()) return printBuildErrors(*first, args.input);
  if (s.screenshotMode()) std::fputs(first->warnings().c_str(), stderr); // LiveShader prints them otherwise
  s.good = first;
  s.uniforms.update(first->compiled);

  auto surface = openPlaySurface(args, *options);
  if (!surface) return badInput("play", surface.error().message);
  s.surface = std::move(*surface);
  if (!s.screenshotMode()) { // hot reload only when a person is watching
    auto live =
        playground::LiveShader::start(playground::programBuildFunction(args.input, s.mode, args.channels));
    if (!live) return badInput("play", live.error().message);
    s.live = std::move(*live);
    // The worker's first build (of the same files; newer if one changed meanwhile) when it is good.
    if (auto u = s.live->poll(); u && u->ok) {
      s.good = u->as<playground::ProgramBuild>();
      s.uniforms.update(s.good->compiled);
    }
  }
  return frameLoop(s);
}

} // namespace rtr::cli
