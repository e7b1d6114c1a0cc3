#include "play_window_common.h"

#include "core/image_io.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>

namespace rtr::cli {
namespace {

bool eightBitFile(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

// The environment's test hooks (see PlayWindowOptions).
Result<void> testHooks(const PlayArgs& args, app::LoopOptions& loop) {
  if (const char* env = std::getenv("RTR_PLAY_RESIZE_AT"); env && *env) {
    auto resize = app::parseResizeAt(env, std::string("RTR_PLAY_RESIZE_AT=") + env);
    if (!resize) return resize.error();
    loop.resize = *resize;
  }
  if (const char* env = std::getenv("RTR_PLAY_KEYS"); env && *env) {
    auto keys = app::parseKeyScript(env, std::string("RTR_PLAY_KEYS=") + env);
    if (!keys) return keys.error();
    loop.keys = std::move(*keys);
  }
  if (const char* after = std::getenv("RTR_PLAY_AFTER_RELOAD"); after && *after) {
    if (!args.screenshot.empty())
      return makeError("RTR_PLAY_AFTER_RELOAD is for interactive runs, not --screenshot");
    RTR_TRY(checkWritableImagePath(after));
    loop.afterReload = after;
  }
  return {};
}

} // namespace

Result<PlayWindowOptions> windowOptions(const PlayArgs& args) {
  PlayWindowOptions o;
  o.shell = {"rtr play: " + args.input,   args.width,        args.height, args.device, args.validate,
             platform::PresentMode::Fifo, args.screenshotUi, !args.noUi};
  if (!args.present.empty()) {
    auto mode = platform::parsePresentMode(args.present);
    if (!mode) return mode.error();
    o.shell.mode = *mode;
  }
  RTR_TRY(testHooks(args, o.loop));
  if (!args.screenshot.empty()) {
    RTR_TRY(checkWritableImagePath(args.screenshot));
    o.loop.fixedFrames = args.frames;
  }
  o.loop.name = "rtr play";
  o.loop.screenshotPrefix = "rtr-play";
  return o;
}

int printBuildErrors(const playground::ProgramBuild& b, const std::string& input) {
  if (!b.error.empty()) return badInput("play", b.error); // a one-line description or channel image problem
  std::fputs(b.messages().c_str(), stderr);
  const size_t n = b.errorCount();
  std::fprintf(stderr, "rtr play: %s: %zu error%s, nothing written\n", input.c_str(), n, n == 1 ? "" : "s");
  return kExitBadInput;
}

int loopResult(const vk::Context& ctx, const Result<app::LoopEnd>& end, bool fixed) {
  if (int rc = reportValidation("play", ctx.messages()); rc != kExitOk) return rc;
  if (!end) return reportError("play", end.error());
  if (fixed && end->finalCapture.empty())
    return badInput("play", "the window closed or was minimised before the screenshot frame");
  return kExitOk;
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
