#include "play_surface.h"

#include "core/image_io.h"
#include "key_script.h"

#include <GLFW/glfw3.h>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace rtr::cli {
namespace {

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

Result<std::multimap<int, int>> keysHook() {
  const char* env = std::getenv("RTR_PLAY_KEYS");
  if (!env || !*env) return std::multimap<int, int>{};
  return parseKeyScript(env, std::string("RTR_PLAY_KEYS=") + env);
}

bool eightBitFile(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

} // namespace

Result<WindowOptions> windowOptions(const PlayArgs& args) {
  WindowOptions o;
  if (!args.present.empty()) {
    auto mode = platform::parsePresentMode(args.present);
    if (!mode) return mode.error();
    o.mode = *mode;
  }
  auto resize = resizeHook();
  if (!resize) return resize.error();
  o.resize = *resize;
  auto keys = keysHook();
  if (!keys) return keys.error();
  o.keys = std::move(*keys);
  if (const char* after = std::getenv("RTR_PLAY_AFTER_RELOAD"); after && *after) {
    if (!args.screenshot.empty())
      return makeError("RTR_PLAY_AFTER_RELOAD is for interactive runs, not --screenshot");
    RTR_TRY(checkWritableImagePath(after));
    o.afterReload = after;
  }
  if (!args.screenshot.empty()) RTR_TRY(checkWritableImagePath(args.screenshot));
  return o;
}

Result<PlaySurface> openPlaySurface(const PlayArgs& args, const WindowOptions& options) {
  PlaySurface s;
  s.mode = options.mode;
  auto window = platform::Window::create({"rtr play: " + args.input, args.width, args.height});
  if (!window) return window.error();
  s.window = std::move(*window);
  auto ctx = vk::Context::create({args.device,
                                  args.validate,
                                  platform::Window::requiredInstanceExtensions(),
                                  {VK_KHR_SWAPCHAIN_EXTENSION_NAME}});
  if (!ctx) return ctx.error();
  s.ctx = std::move(*ctx);
  auto presenter = platform::Presenter::create(*s.ctx, *s.window, {options.mode, 2});
  if (!presenter) return presenter.error();
  s.presenter = std::move(*presenter);
  s.presenter->setCaptureOverlay(args.screenshotUi);
  if (!args.noUi) {
    auto ui = platform::ImGuiLayer::create(*s.ctx, *s.window, *s.presenter);
    if (!ui) return ui.error();
    s.ui = std::move(*ui);
  }
  return s;
}

int printBuildErrors(const playground::ProgramBuild& b, const std::string& input) {
  if (!b.error.empty()) return badInput("play", b.error); // a one-line description or channel image problem
  std::fputs(b.messages().c_str(), stderr);
  const size_t n = b.errorCount();
  std::fprintf(stderr, "rtr play: %s: %zu error%s, nothing written\n", input.c_str(), n, n == 1 ? "" : "s");
  return kExitBadInput;
}

int validationResult(const vk::Context& ctx) {
  const auto messages = ctx.messages();
  if (messages.empty()) return kExitOk;
  for (const auto& m : messages) std::fprintf(stderr, "rtr play: %s\n", m.c_str());
  std::fprintf(stderr, "rtr play: failed: %zu validation message(s)\n", messages.size());
  return kExitFailure;
}

int finishAfterReload(const std::filesystem::path& path, const rtr::Image& shown, platform::Window& window) {
  if (shown.empty()) return kExitOk; // minimised: the next shown frame
  if (auto ok = writeImage(path, shown); !ok) return badInput("play", ok.error().message);
  std::printf("wrote %s (after a reload)\n", path.string().c_str());
  window.requestClose();
  return kExitOk;
}

std::string keyScreenshot(bool& requested, const rtr::Image& shown) {
  if (!requested || shown.empty()) return "";
  requested = false;
  const std::string name = nextFreeImageName("rtr-play");
  auto ok = writeImage(name, shown);
  std::string status = ok ? "wrote " + name : ok.error().message;
  std::printf("%s\n", status.c_str());
  return status;
}

Result<void> writeScreenshot(const std::filesystem::path& out, const rtr::Image& shown,
                             const rtr::Image& frameForFloat) {
  if (shown.width != frameForFloat.width || shown.height != frameForFloat.height)
    return makeError("the window shows " + std::to_string(shown.width) + "x" + std::to_string(shown.height) +
                     ", not the frame's " + std::to_string(frameForFloat.width) + "x" +
                     std::to_string(frameForFloat.height) + "; nothing written");
  return writeImage(out, eightBitFile(out) ? shown : frameForFloat);
}

} // namespace rtr::cli
