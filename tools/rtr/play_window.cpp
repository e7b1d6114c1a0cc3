// Windowed rtr play: window + presenter + ImGui overlay around the playground's Image pass (see
// play_window.h). Order, as headless: options, screenshot path, shader compile, then display and device.
#include "play_window.h"

#include "core/image_io.h"
#include "platform/imgui_layer.h"
#include "platform/presenter.h"
#include "platform/window.h"
#include "playground/diagnostic_print.h"
#include "playground/headless.h"
#include "playground/live_shader.h"
#include "playground/shadertoy_source.h"
#include "vk/context.h"

#include <GLFW/glfw3.h>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <imgui.h>
#include <optional>
#include <sstream>

namespace rtr::cli {
namespace {

using Clock = std::chrono::steady_clock;

Result<glm::vec4> parseMouse(const std::string& text) {
  glm::vec4 m(0.0f);
  float v[4];
  char tail = 0;
  if (std::sscanf(text.c_str(), "%f,%f,%f,%f%c", &v[0], &v[1], &v[2], &v[3], &tail) != 4)
    return makeError("--mouse " + text + ": expected x,y,cx,cy (pixels, as Shadertoy's iMouse)");
  for (int i = 0; i < 4; ++i) m[i] = v[i];
  return m;
}

struct ResizeAt {
  int frame = 0, width = 0, height = 0;
};

// The test hook RTR_PLAY_RESIZE_AT=F:WxH (absent: nothing).
Result<std::optional<ResizeAt>> resizeHook() {
  const char* env = std::getenv("RTR_PLAY_RESIZE_AT");
  if (!env || !*env) return std::optional<ResizeAt>{};
  ResizeAt r;
  char tail = 0;
  if (std::sscanf(env, "%d:%dx%d%c", &r.frame, &r.width, &r.height, &tail) != 3 || r.frame < 0 ||
      r.width <= 0 || r.height <= 0)
    return makeError(std::string("RTR_PLAY_RESIZE_AT=") + env + ": expected F:WxH");
  return std::optional<ResizeAt>(r);
}

// Shadertoy's iMouse from the left button: xy follow the cursor while it is held, zw hold the click
// position; z > 0 while held, w > 0 only on the frame of the click (both negated otherwise). Pixels from
// the bottom-left, as fragCoord.
struct MouseInput {
  glm::vec2 pos{0.0f}, click{0.0f};
  bool down = false, clickedNow = false;

  void update(const platform::InputState& in, int passHeight) {
    const glm::vec2 p(float(in.mouse.x), float(passHeight) - float(in.mouse.y));
    clickedNow = in.pressed[0] && !in.uiWantsMouse;
    if (clickedNow) click = p;
    down = in.buttons[0] && (down || clickedNow);
    if (down) pos = p;
  }
  glm::vec4 iMouse() const {
    return {pos.x, pos.y, down ? click.x : -click.x, clickedNow ? click.y : -click.y};
  }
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

std::string nextScreenshotName() {
  for (int i = 0; i < 10000; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "rtr-play-%04d.png", i);
    if (!std::filesystem::exists(name)) return name;
  }
  return "rtr-play-9999.png";
}

struct Overlay {
  double frameMs = 0.0;
  std::string errors;
  std::string status; // e.g. "wrote rtr-play-0000.png"
};

void drawOverlay(const Overlay& o, const playground::ShadertoyInputs& in, bool paused, const char* mode) {
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.6f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings;
  if (ImGui::Begin("rtr play", nullptr, flags)) {
    ImGui::Text("%.2f ms/frame (%.0f fps)  %s", o.frameMs, o.frameMs > 0 ? 1000.0 / o.frameMs : 0.0, mode);
    ImGui::Text("iTime %.3f  iFrame %d  %dx%d%s", double(in.time), in.frame, int(in.resolution.x),
                int(in.resolution.y), paused ? "  (paused)" : "");
    ImGui::TextDisabled("Space pause  R restart  F12 screenshot  Esc quit");
    if (!o.status.empty()) ImGui::TextUnformatted(o.status.c_str());
  }
  ImGui::End();
  if (o.errors.empty()) return;
  ImGui::SetNextWindowPos(ImVec2(8, 96), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.8f);
  if (ImGui::Begin("errors", nullptr, flags)) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextUnformatted(o.errors.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::End();
}

int printCompileErrors(const playground::ShadertoyCompile& c) {
  std::fputs(playground::printDiagnostics(c.compilation.errors, c.fileName, c.source).c_str(), stderr);
  const size_t n = c.compilation.errors.size();
  std::fprintf(stderr, "rtr play: %s: %zu error%s, nothing written\n", c.fileName.c_str(), n,
               n == 1 ? "" : "s");
  return kExitBadInput;
}

// Prints the validation messages; kExitFailure when there are any.
int validationResult(const vk::Context& ctx) {
  const auto messages = ctx.messages();
  if (messages.empty()) return kExitOk;
  for (const auto& m : messages) std::fprintf(stderr, "rtr play: %s\n", m.c_str());
  std::fprintf(stderr, "rtr play: failed: %zu validation message(s)\n", messages.size());
  return kExitFailure;
}

// Everything the frame loop needs, in the order it was made (destroyed in reverse: ImGui before the
// presenter, the presenter's surface before the instance, the window last).
struct Session {
  const PlayArgs& args;
  std::unique_ptr<platform::Window> window;
  std::unique_ptr<vk::Context> ctx;
  std::unique_ptr<platform::Presenter> presenter;
  std::unique_ptr<platform::ImGuiLayer> ui;
  std::unique_ptr<playground::LiveShader> live; // interactive only
  std::vector<uint32_t> spirv;                  // the last good build
  std::unique_ptr<playground::ImagePass> pass;
  gfx::ColorFormat format = gfx::ColorFormat::RGBA8_UNORM;
  platform::PresentMode mode = platform::PresentMode::Fifo;
  std::optional<ResizeAt> resize;
  playground::HeadlessClock clock; // screenshot mode's inputs (and --mouse/--date)
  bool fixedDate = false;
};

Result<void> ensurePass(Session& s, glm::ivec2 size, bool rebuild) {
  if (!rebuild && s.pass && s.clock.width == size.x && s.clock.height == size.y) return {};
  s.pass.reset();
  auto pass = playground::ImagePass::create(*s.ctx, {uint32_t(size.x), uint32_t(size.y), s.format}, s.spirv);
  if (!pass) return pass.error();
  s.pass = std::move(*pass);
  s.clock.width = size.x;
  s.clock.height = size.y;
  return {};
}

// A new build from the worker: swap the pass when it compiled, keep the last good one otherwise.
Result<void> pollReload(Session& s, Overlay& overlay) {
  if (!s.live) return {};
  auto u = s.live->poll();
  if (!u) return {};
  overlay.errors = u->ok ? std::string() : u->messages;
  if (!u->ok) return {};
  s.spirv = u->as<playground::ShadertoyCompile>()->compilation.spirv.words;
  return ensurePass(s, {s.clock.width, s.clock.height}, /*rebuild=*/true);
}

bool eightBitFile(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

// The frame loop's state between frames.
struct LoopState {
  MouseInput mouse;
  Overlay overlay;
  playground::ShadertoyInputs inputs;
  rtr::Image image; // the last rendered frame (shown again while paused)
  bool paused = false, screenshotKey = false;
  int frame = 0;
  double time = 0.0;
  Clock::time_point last = Clock::now();
};

void handleKeys(Session& s, LoopState& l) {
  const platform::InputState& in = s.window->input();
  if (in.uiWantsKeyboard) return;
  for (int key : in.keysPressed) {
    if (key == GLFW_KEY_ESCAPE) s.window->requestClose();
    if (key == GLFW_KEY_SPACE) l.paused = !l.paused;
    if (key == GLFW_KEY_BACKSPACE || key == GLFW_KEY_R) l.frame = 0, l.time = s.args.time;
    if (key == GLFW_KEY_F12) l.screenshotKey = true;
  }
}

// Screenshot mode: the headless clock's frame. Interactive: real time, mouse, date.
playground::ShadertoyInputs frameInputs(Session& s, LoopState& l, double dt) {
  if (!s.args.screenshot.empty()) return playground::inputsForFrame(s.clock, l.frame);
  l.mouse.update(s.window->input(), s.clock.height);
  playground::ShadertoyInputs in = playground::inputsForFrame(s.clock, 0);
  in.time = float(l.time);
  in.timeDelta = float(dt);
  in.frameRate = dt > 0 ? float(1.0 / dt) : 60.0f;
  in.frame = l.frame;
  in.mouse = l.mouse.iMouse();
  in.date = liveDate(s.fixedDate ? &s.clock.date : nullptr, l.time - s.args.time);
  return in;
}

// --screenshot: frame N-1 as the window showed it (8-bit files) or the pass's image (float files).
int writeScreenshot(Session& s, const LoopState& l, const rtr::Image& shown) {
  const std::filesystem::path out = s.args.screenshot;
  if (shown.width != l.image.width || shown.height != l.image.height)
    return badInput("play", "the window shows " + std::to_string(shown.width) + "x" +
                                std::to_string(shown.height) + ", not the frame's " +
                                std::to_string(l.image.width) + "x" + std::to_string(l.image.height) +
                                "; nothing written");
  auto ok = writeImage(out, eightBitFile(out) ? shown : playground::imageForFile(l.image, out));
  if (!ok) return badInput("play", ok.error().message);
  std::printf("wrote %s (%dx%d, %s, frame %d, iTime = %g s)\n", s.args.screenshot.c_str(), shown.width,
              shown.height, s.args.format.c_str(), l.frame, double(l.inputs.time));
  return kExitOk;
}

// One frame: events, keys, reload, render (unless paused), overlay, present. kExitOk to go on.
int runFrame(Session& s, LoopState& l) {
  if (s.resize && l.frame == s.resize->frame) s.window->setSize(s.resize->width, s.resize->height);
  s.window->pollEvents();
  if (s.ui) s.ui->newFrame();
  handleKeys(s, l);
  const auto now = Clock::now();
  const double dt = std::chrono::duration<double>(now - l.last).count();
  l.last = now;
  l.overlay.frameMs = l.overlay.frameMs == 0.0 ? dt * 1e3 : 0.9 * l.overlay.frameMs + 0.1 * dt * 1e3;
  const glm::ivec2 fb = s.window->framebufferSize();
  if (fb.x > 0 && fb.y > 0)
    if (auto ok = ensurePass(s, fb, false); !ok) return badInput("play", ok.error().message);
  if (auto ok = pollReload(s, l.overlay); !ok) return badInput("play", ok.error().message);
  const bool render = !l.paused || l.image.empty();
  if (render) {
    l.inputs = frameInputs(s, l, dt);
    l.image = s.pass->render(l.inputs, /*readback=*/true);
  }
  ImDrawData* draw = nullptr;
  if (s.ui) {
    drawOverlay(l.overlay, l.inputs, l.paused, platform::presentModeName(s.mode));
    draw = s.ui->render();
  }
  const bool finalFrame = !s.args.screenshot.empty() && l.frame == s.args.frames - 1;
  auto shown = s.presenter->present(l.image, draw, finalFrame || l.screenshotKey);
  if (!shown) return badInput("play", shown.error().message);
  if (int rc = validationResult(*s.ctx); rc != kExitOk) return rc;
  if (l.screenshotKey && !shown->empty()) {
    const std::string name = nextScreenshotName();
    auto ok = writeImage(name, *shown);
    l.overlay.status = ok ? "wrote " + name : ok.error().message;
    std::printf("%s\n", l.overlay.status.c_str());
    l.screenshotKey = false;
  }
  if (finalFrame) {
    if (shown->empty()) return badInput("play", "the window was minimised at the screenshot frame");
    if (int rc = writeScreenshot(s, l, *shown); rc != kExitOk) return rc;
    s.window->requestClose();
  }
  if (render) {
    ++l.frame;
    l.time += dt;
  }
  return kExitOk;
}

int frameLoop(Session& s) {
  LoopState l;
  l.time = s.args.time;
  while (!s.window->shouldClose())
    if (int rc = runFrame(s, l); rc != kExitOk) return rc;
  if (auto ok = s.presenter->waitIdle(); !ok) return badInput("play", ok.error().message);
  return validationResult(*s.ctx);
}

} // namespace

int runPlayWindow(const PlayArgs& args) {
  Session s{args};
  s.clock.width = args.width;
  s.clock.height = args.height;
  s.clock.startTime = args.time;
  s.clock.frames = args.frames;
  s.clock.fps = args.fps;
  if (!args.mouse.empty()) {
    auto mouse = parseMouse(args.mouse);
    if (!mouse) return badInput("play", mouse.error().message);
    s.clock.mouse = *mouse;
  }
  if (!args.date.empty()) {
    auto date = playground::parseDate(args.date);
    if (!date) return badInput("play", date.error().message);
    s.clock.date = *date;
    s.fixedDate = true;
  }
  if (auto ok = playground::check(s.clock); !ok) return badInput("play", ok.error().message);
  if (!gfx::parse(args.format, s.format))
    return badInput("play", "--format " + args.format + ": expected unorm, srgb or float");
  if (!args.present.empty()) {
    auto mode = platform::parsePresentMode(args.present);
    if (!mode) return badInput("play", mode.error().message);
    s.mode = *mode;
  }
  auto resize = resizeHook();
  if (!resize) return badInput("play", resize.error().message);
  s.resize = *resize;
  if (!args.screenshot.empty())
    if (auto ok = checkWritableImagePath(args.screenshot); !ok) return badInput("play", ok.error().message);

  const playground::ShadertoyCompile compiled = playground::compileShadertoyFile(args.input);
  if (!compiled.ok()) return printCompileErrors(compiled);
  s.spirv = compiled.compilation.spirv.words;

  auto window = platform::Window::create({"rtr play: " + args.input, args.width, args.height});
  if (!window) return badInput("play", window.error().message);
  s.window = std::move(*window);
  auto ctx = vk::Context::create({args.device,
                                  args.validate,
                                  platform::Window::requiredInstanceExtensions(),
                                  {VK_KHR_SWAPCHAIN_EXTENSION_NAME}});
  if (!ctx) return badInput("play", ctx.error().message);
  s.ctx = std::move(*ctx);
  auto presenter = platform::Presenter::create(*s.ctx, *s.window, {s.mode, 2});
  if (!presenter) return badInput("play", presenter.error().message);
  s.presenter = std::move(*presenter);
  if (!args.noUi) {
    auto ui = platform::ImGuiLayer::create(*s.ctx, *s.window, *s.presenter);
    if (!ui) return badInput("play", ui.error().message);
    s.ui = std::move(*ui);
  }
  if (args.screenshot.empty()) { // hot reload only when a person is watching
    auto live = playground::LiveShader::start(playground::shadertoyBuild(args.input));
    if (!live) return badInput("play", live.error().message);
    s.live = std::move(*live);
    (void)s.live->poll(); // the first build: the one compiled above
  }
  return frameLoop(s);
}

} // namespace rtr::cli
