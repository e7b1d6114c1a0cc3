// rtr play FILE -o OUT.png: the shader playground, headless (Shadertoy mode, Image pass only so far).
// Frames 0..N-1 run at iTime = T + i/F; the last frame is written, or every frame for a %04d pattern.
// Order, for the "nothing half-written" rule: options, output path, shader compile, device, then pixels;
// each image goes to a temporary file that is renamed (core/image_io.h). A compile error prints the
// compiler's messages with the source line and a caret (lines of the user's file) and exits 2, no file.
#include "cmd_play.h"

#include "core/image_io.h"
#include "frame_sequence.h"
#include "playground/diagnostic_print.h"
#include "playground/headless.h"
#include "playground/shadertoy_source.h"
#include "vk/context.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace rtr::cli {
namespace {

Result<glm::vec4> parseMouse(const std::string& text) {
  glm::vec4 m(0.0f);
  std::stringstream ss(text);
  std::string part;
  int n = 0;
  while (std::getline(ss, part, ',')) {
    char* end = nullptr;
    const float v = std::strtof(part.c_str(), &end);
    if (n >= 4 || part.empty() || *end != '\0' || !std::isfinite(v)) n = 5;
    if (n < 4) m[n] = v;
    ++n;
  }
  if (n != 4 || text.back() == ',')
    return makeError("--mouse " + text + ": expected x,y,cx,cy (pixels, as Shadertoy's iMouse)");
  return m;
}

int printCompileErrors(const playground::ShadertoyCompile& c) {
  std::fputs(playground::printDiagnostics(c.compilation.errors, c.fileName, c.source).c_str(), stderr);
  const size_t n = c.compilation.errors.size();
  std::fprintf(stderr, "rtr play: %s: %zu error%s, nothing written\n", c.fileName.c_str(), n,
               n == 1 ? "" : "s");
  return kExitBadInput;
}

} // namespace

CLI::App* addPlayCommand(CLI::App& app, PlayArgs& args) {
  CLI::App* cmd =
      app.add_subcommand("play", "Shader playground: run a Shadertoy shader (mainImage) headless");
  cmd->add_option("file", args.input, "Shadertoy shader (.glsl/.frag with mainImage)")->required();
  cmd->add_option(
         "-o,--output", args.output,
         "Output image: .png (8-bit) or .exr (float); a pattern such as out_%04d.png writes every frame")
      ->required();
  cmd->add_option("--width", args.width, "Image width in pixels")->capture_default_str();
  cmd->add_option("--height", args.height, "Image height in pixels")->capture_default_str();
  cmd->add_option("--time", args.time, "iTime of frame 0 in seconds")->capture_default_str();
  cmd->add_option("--frames", args.frames, "Number of frames N to run (iFrame 0..N-1)")
      ->capture_default_str();
  cmd->add_option("--fps", args.fps, "Frames per second F: iTime = T + i/F, iTimeDelta = 1/F")
      ->capture_default_str();
  cmd->add_option("--mouse", args.mouse,
                  "iMouse as x,y,cx,cy (pixels from the bottom-left; default 0,0,0,0)");
  cmd->add_option(
      "--date", args.date,
      "iDate at iTime 0 as YYYY-MM-DD[THH:MM[:SS]] (default 2000-01-01T00:00:00; advances with iTime)");
  cmd->add_option(
         "--format", args.format,
         "Colour target: unorm (R8G8B8A8_UNORM, as Shadertoy), srgb (R8G8B8A8_SRGB, encodes) or float "
         "(R16G16B16A16_SFLOAT)")
      ->capture_default_str();
  cmd->add_option("--device", args.device,
                  "Vulkan device: index or name substring (default: first non-CPU, else lavapipe)");
  cmd->add_flag("--validate", args.validate,
                "Run under VK_LAYER_KHRONOS_validation; any message fails the command");
  return cmd;
}

int runPlay(const PlayArgs& args) {
  playground::HeadlessClock clock;
  clock.width = args.width;
  clock.height = args.height;
  clock.startTime = args.time;
  clock.frames = args.frames;
  clock.fps = args.fps;
  if (!args.mouse.empty()) {
    auto mouse = parseMouse(args.mouse);
    if (!mouse) return badInput("play", mouse.error().message);
    clock.mouse = *mouse;
  }
  if (!args.date.empty()) {
    auto date = playground::parseDate(args.date);
    if (!date) return badInput("play", date.error().message);
    clock.date = *date;
  }
  if (auto ok = playground::check(clock); !ok) return badInput("play", ok.error().message);
  gfx::ColorFormat format = gfx::ColorFormat::RGBA8_UNORM;
  if (!gfx::parse(args.format, format))
    return badInput("play", "--format " + args.format + ": expected unorm, srgb or float");
  const bool sequence = args.output.find('%') != std::string::npos;
  if (sequence)
    if (auto ok = checkFramePattern(args.output); !ok) return badInput("play", ok.error().message);
  const std::string firstPath = sequence ? framePath(args.output, 0) : args.output;
  if (auto ok = checkWritableImagePath(firstPath); !ok) return badInput("play", ok.error().message);

  const playground::ShadertoyCompile compiled = playground::compileShadertoyFile(args.input);
  if (!compiled.ok()) return printCompileErrors(compiled);
  for (const auto& w : compiled.compilation.spirv.warnings)
    std::fprintf(stderr, "%s\n", playground::printDiagnostic(w, compiled.fileName, compiled.source).c_str());

  auto ctx = vk::Context::create({args.device, args.validate, {}, {}});
  if (!ctx) return badInput("play", ctx.error().message);
  int rc = kExitOk;
  auto sink = [&](int frame, const Image& image) -> Result<void> {
    auto messages = (*ctx)->messages();
    if (!messages.empty()) {
      for (const auto& m : messages) std::fprintf(stderr, "rtr play: %s\n", m.c_str());
      std::fprintf(stderr, "rtr play: failed: %zu validation message(s)\n", messages.size());
      rc = kExitFailure;
      return makeError("validation");
    }
    const std::string path = sequence ? framePath(args.output, frame) : args.output;
    RTR_TRY(writeImage(path, playground::imageForFile(image, path)));
    std::printf("wrote %s (%dx%d, %s, frame %d, iTime = %g s)\n", path.c_str(), image.width, image.height,
                args.format.c_str(), frame, double(playground::inputsForFrame(clock, frame).time));
    return {};
  };
  auto run = playground::runHeadless(**ctx, compiled.compilation.spirv.words, clock, format, sequence, sink);
  if (rc != kExitOk) return rc;
  if (!run) return badInput("play", run.error().message);
  return kExitOk;
}

} // namespace rtr::cli
