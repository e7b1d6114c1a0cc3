// rtr bench reload FILE: the hot-reload latency a user sees, save -> new pixels. FILE (a Shadertoy shader)
// is copied into a fresh temporary directory and played there through the real reload path: LiveShader's
// worker (inotify watcher, 30 ms debounce, glslang) and a render loop on this thread drawing the Image pass
// at 800x450 without pause, as the window does. Each of --reloads saves writes a changed version to a
// temporary name and renames it over the watched file (an editor's atomic save); the time is from just
// before the rename to the end of the first frame rendered AND read back with the new pipeline (the
// pass is re-created, as the window does on a successful build). The change is a marker: the copy's
// mainImage is renamed by a #define and wrapped by one that writes the value N/255 into the bottom-left
// pixel, N different on every save, so the frame read back proves it came from the new pipeline.
// Offscreen by default; with --window every frame is also presented in a window (immediate or mailbox
// when offered, so the swapchain does not pace the loop), and the time runs until the first frame with
// the new pipeline has been handed to vkQueuePresentKHR.
//
// rtr bench play FILE: frame times of FILE at 800x450: render + readback (a window frame is read back
// and uploaded by the presenter) and render alone; medians of --frames after --warmup.
#include "bench_playground.h"

#include "frame_timer.h"
#include "platform/presenter.h"
#include "platform/window.h"
#include "playground/headless_clock.h"
#include "playground/image_pass.h"
#include "playground/live_shader.h"
#include "playground/shadertoy_source.h"
#include "playground/user_uniforms.h"
#include "scene/json_reader.h"
#include "vk/context.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

namespace rtr::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr uint32_t kWidth = 800, kHeight = 450;
constexpr auto kReloadTimeout = std::chrono::seconds(20);

// The user's text with the marker wrapper (see the top of the file).
std::string withMarker(const std::string& text, int n) {
  return "#define mainImage rtr_benchUserImage\n" + text +
         "\n#undef mainImage\n"
         "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
         "  rtr_benchUserImage(fragColor, fragCoord);\n"
         "  if (fragCoord.x < 1.0 && fragCoord.y < 1.0) fragColor.rgb = vec3(" +
         std::to_string(n) + ".0 / 255.0);\n}\n";
}

// The bottom-left pixel (fragCoord (0.5, 0.5)) is the last row of the read-back image.
int marker(const rtr::Image& im) {
  if (im.empty() || im.u8.empty()) return -1;
  return im.u8[im.index(0, im.height - 1, 0)];
}

Result<void> writeAtomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.parent_path() / (".rtr-bench-save-" + path.filename().string());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) return makeError(tmp.string() + ": cannot write");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) return makeError(path.string() + ": cannot rename over it: " + ec.message());
  return {};
}

struct Player {
  const vk::Context& ctx;
  std::unique_ptr<playground::ImagePass> pass;
  playground::UserUniforms uniforms;
  int frame = 0;
  platform::Window* window = nullptr; // --window: every frame is read back and presented
  platform::Presenter* presenter = nullptr;

  Result<void> swap(const playground::ShadertoyCompile& c) {
    uniforms.update(c.compilation.spirv.reflection, c.source);
    auto p = playground::ImagePass::create(
        ctx, {kWidth, kHeight, gfx::ColorFormat::RGBA8_UNORM, uniforms.blockSize()},
        c.compilation.spirv.words);
    if (!p) return p.error();
    pass = std::move(*p);
    return {};
  }
  rtr::Image render(bool readback) {
    playground::HeadlessClock clock;
    clock.width = int(kWidth);
    clock.height = int(kHeight);
    clock.frames = frame + 1;
    const auto inputs = playground::inputsForFrame(clock, frame++);
    if (presenter) window->pollEvents();
    auto image = pass->render(inputs, uniforms.pack(), readback || presenter);
    if (!image) {
      if (!failure) failure = image.error();
      return {};
    }
    if (presenter)
      if (auto shown = presenter->present(*image, nullptr, false); !shown && !failure)
        failure = shown.error();
    return std::move(*image);
  }
  // The first failed frame (out of memory, a lost device): the bench stops and reports it.
  std::optional<Error> failure;
};

// The window of --window: the device gets the surface extensions, the presenter the fastest mode offered.
struct BenchWindow {
  std::unique_ptr<platform::Window> window;
  std::unique_ptr<vk::Context> ctx;
  std::unique_ptr<platform::Presenter> presenter;
};

Result<BenchWindow> openBenchWindow(const BenchArgs& args) {
  BenchWindow w;
  auto window = platform::Window::create({"rtr bench reload", int(kWidth), int(kHeight)});
  if (!window) return window.error();
  w.window = std::move(*window);
  auto ctx = vk::Context::create({args.device.device,
                                  args.device.validate,
                                  platform::Window::requiredInstanceExtensions(),
                                  {VK_KHR_SWAPCHAIN_EXTENSION_NAME}});
  if (!ctx) return ctx.error();
  w.ctx = std::move(*ctx);
  for (auto mode :
       {platform::PresentMode::Immediate, platform::PresentMode::Mailbox, platform::PresentMode::Fifo}) {
    auto presenter = platform::Presenter::create(*w.ctx, *w.window, {mode, 2});
    if (presenter) {
      w.presenter = std::move(*presenter);
      return w;
    }
    if (mode == platform::PresentMode::Fifo) return presenter.error();
  }
  return makeError("no present mode"); // not reached: FIFO is always offered
}

int validationFailed(const char* what, const vk::Context& ctx) {
  const auto messages = ctx.messages();
  if (messages.empty()) return kExitOk;
  for (const auto& m : messages) std::fprintf(stderr, "rtr bench %s: %s\n", what, m.c_str());
  std::fprintf(stderr, "rtr bench %s: failed: %zu validation message(s)\n", what, messages.size());
  return kExitFailure;
}

// A temporary directory that is removed with everything in it when the bench ends.
struct TempDir {
  fs::path path;
  ~TempDir() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

Result<fs::path> makeTempDir() {
  std::string pattern = (fs::temp_directory_path() / "rtr-bench-reload-XXXXXX").string();
  if (!mkdtemp(pattern.data())) return makeError("cannot create a temporary directory in /tmp");
  return fs::path(pattern);
}

} // namespace

int runBenchReload(const BenchArgs& args) {
  if (args.file.empty())
    return badInput("bench", "reload: give the Shadertoy shader to reload (rtr bench reload FILE)");
  if (args.reloads < 1) return badInput("bench", "--reloads must be >= 1");
  auto text = scene::json::readTextFile(args.file);
  if (!text) return reportError("bench", text.error());
  auto tmp = makeTempDir();
  if (!tmp) return reportError("bench", tmp.error());
  TempDir dir{*tmp};
  const fs::path watched = dir.path / fs::path(args.file).filename();
  if (auto w = writeAtomically(watched, withMarker(*text, 5)); !w) return reportError("bench", w.error());

  BenchWindow bw;
  if (args.window) {
    auto opened = openBenchWindow(args);
    if (!opened) return reportError("bench", opened.error());
    bw = std::move(*opened);
  } else {
    auto ctx = vk::Context::create({args.device.device, args.device.validate, {}, {}});
    if (!ctx) return reportError("bench", ctx.error());
    bw.ctx = std::move(*ctx);
  }
  const std::unique_ptr<vk::Context>* ctx = &bw.ctx;
  playground::LiveShaderOptions lo;
  lo.printToStderr = true;
  auto live = playground::LiveShader::start(playground::shadertoyBuild(watched), lo);
  if (!live) return reportError("bench", live.error());
  auto first = (*live)->poll();
  if (!first || !first->ok) return badInput("bench", args.file + ": does not compile (see above)");
  Player player{**ctx, nullptr, {}, 0, bw.window.get(), bw.presenter.get()};
  if (auto s = player.swap(*first->as<playground::ShadertoyCompile>()); !s)
    return reportError("bench", s.error());
  for (int i = 0; i < 3; ++i) player.render(false); // warm up the pipeline

  // save -> pixels = save -> build done (watcher, debounce, glslang) + until the render thread looks (the
  // frame in progress) + new pass (pipeline creation) + the first frame with readback.
  FrameTimes total, built, noticed, swapped, firstFrame;
  auto ms = [](Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); };
  for (int r = 0; r < args.reloads; ++r) {
    const int n = 10 + r * 10 % 240;
    const std::string next = withMarker(*text, n);
    const Clock::time_point t0 = Clock::now();
    if (auto w = writeAtomically(watched, next); !w) return reportError("bench", w.error());
    bool done = false;
    while (!done) {
      if (Clock::now() - t0 > kReloadTimeout) {
        std::fprintf(stderr, "rtr bench reload: no new frame %lld s after save %d\n",
                     (long long)std::chrono::duration_cast<std::chrono::seconds>(kReloadTimeout).count(),
                     r + 1);
        return kExitFailure;
      }
      auto u = (*live)->poll();
      if (!u) {
        player.render(false); // the window keeps drawing the old pipeline meanwhile
        continue;
      }
      if (!u->ok) {
        std::fprintf(stderr, "rtr bench reload: save %d did not compile\n", r + 1);
        return kExitFailure;
      }
      const Clock::time_point tSwap = Clock::now();
      if (auto s = player.swap(*u->as<playground::ShadertoyCompile>()); !s) {
        std::fprintf(stderr, "rtr bench reload: %s\n", s.error().message.c_str());
        return kExitFailure;
      }
      const Clock::time_point tSwapped = Clock::now();
      const int seen = marker(player.render(true));
      const Clock::time_point t1 = Clock::now();
      if (player.failure) return reportError("bench", *player.failure);
      if (seen != n) {
        std::fprintf(stderr, "rtr bench reload: save %d: the frame shows marker %d, expected %d\n", r + 1,
                     seen, n);
        return kExitFailure;
      }
      total.ms.push_back(ms(t1 - t0));
      built.ms.push_back(ms(u->finished - t0));
      noticed.ms.push_back(ms(tSwap - u->finished));
      swapped.ms.push_back(ms(tSwapped - tSwap));
      firstFrame.ms.push_back(ms(t1 - tSwapped));
      std::printf("reload %d: %.1f ms = built %.1f + noticed %.1f + new pass %.1f + first frame %.1f\n",
                  r + 1, total.ms.back(), built.ms.back(), noticed.ms.back(), swapped.ms.back(),
                  firstFrame.ms.back());
      done = true;
    }
    for (int i = 0; i < 3; ++i) player.render(false);
  }
  if (bw.presenter) (void)bw.presenter->waitIdle();
  if (player.failure) return reportError("bench", *player.failure);
  if (int rc = validationFailed("reload", **ctx); rc != kExitOk) return rc;
  int lines = 0;
  for (char c : *text) lines += c == '\n';
  nlohmann::json out = {{"bench", "reload"},
                        {"file", args.file},
                        {"lines", lines},
                        {"width", kWidth},
                        {"height", kHeight},
                        {"reloads", args.reloads},
                        {"presented", args.window},
                        {"debounce_ms", lo.debounce.count()},
                        {"device", std::string((*ctx)->properties().deviceName)},
                        {"save_to_pixels_ms", {{"median", total.median()}, {"min", total.min()}}},
                        {"save_to_built_ms", {{"median", built.median()}, {"min", built.min()}}},
                        {"built_to_noticed_ms", {{"median", noticed.median()}}},
                        {"new_pass_ms", {{"median", swapped.median()}}},
                        {"first_frame_ms", {{"median", firstFrame.median()}}},
                        {"each_ms", total.ms}};
  std::printf("%s\n", out.dump().c_str());
  return kExitOk;
}

int runBenchPlay(const BenchArgs& args) {
  if (args.file.empty())
    return badInput("bench", "play: give the Shadertoy shader to time (rtr bench play FILE)");
  if (args.frames < 1 || args.warmup < 0) return badInput("bench", "--frames must be >= 1 and --warmup >= 0");
  auto compiled = playground::compileShadertoyFile(args.file);
  if (!compiled.ok()) {
    std::fputs(shader::formatDiagnostics(compiled.compilation.errors).c_str(), stderr);
    std::fputc('\n', stderr);
    return kExitBadInput;
  }
  auto ctx = vk::Context::create({args.device.device, args.device.validate, {}, {}});
  if (!ctx) return reportError("bench", ctx.error());
  Player player{**ctx, nullptr, {}, 0};
  if (auto s = player.swap(compiled); !s) return reportError("bench", s.error());
  for (int i = 0; i < args.warmup; ++i) player.render(true);
  FrameTimes withReadback, renderOnly;
  for (int i = 0; i < args.frames; ++i) {
    // Alternate so both see the same machine noise.
    withReadback.ms.push_back(timeMs([&] { player.render(true); }));
    renderOnly.ms.push_back(timeMs([&] { player.render(false); }));
  }
  if (player.failure) return reportError("bench", *player.failure);
  if (int rc = validationFailed("play", **ctx); rc != kExitOk) return rc;
  nlohmann::json out = {
      {"bench", "play"},
      {"file", args.file},
      {"width", kWidth},
      {"height", kHeight},
      {"frames", args.frames},
      {"warmup", args.warmup},
      {"device", std::string((*ctx)->properties().deviceName)},
      {"frame_with_readback_ms", {{"median", withReadback.median()}, {"min", withReadback.min()}}},
      {"render_only_ms", {{"median", renderOnly.median()}, {"min", renderOnly.min()}}}};
  std::printf("%s\n", out.dump().c_str());
  return kExitOk;
}

} // namespace rtr::cli
