// rtr play FILE [-o OUT.png]: the shader playground. The file picks the mode (playground/play_mode.h):
// a Shadertoy shader (.glsl/.frag, channels from --channel0..3), a multipass program (a JSON or a
// directory: Common, Buffers A-D, Image), or an effect (full-pipeline mode, play_pipeline.h). With -o it
// runs headless: frames 0..N-1 at iTime = T + i/F; the last frame is written, or every frame for a %04d
// pattern. Without -o it opens a window (play_window.h).
// Order, for the "nothing half-written" rule: options, output path, program files (JSON, shaders,
// channel images), device, then pixels; each image goes to a temporary file that is renamed
// (core/image_io.h). A compile error prints the compiler's messages with the source line and a caret
// (lines of the user's file) and exits 2, no file.
#include "cmd_play.h"

#include "core/image_io.h"
#include "frame_sequence.h"
#include "play_pipeline.h"
#include "play_window.h"
#include "playground/channel_textures.h"
#include "playground/diagnostic_print.h"
#include "playground/headless.h"
#include "playground/multipass_compile.h"
#include "playground/play_mode.h"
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

int printCompileErrors(const playground::MultipassCompile& c, const std::string& input) {
  std::fputs(c.diagnostics().c_str(), stderr);
  const size_t n = c.errorCount();
  std::fprintf(stderr, "rtr play: %s: %zu error%s, nothing written\n", input.c_str(), n, n == 1 ? "" : "s");
  return kExitBadInput;
}

void printWarnings(const playground::MultipassCompile& c) {
  for (const auto& p : c.passes)
    if (p)
      for (const auto& w : p->compilation.spirv.warnings)
        std::fprintf(stderr, "%s\n", playground::printDiagnostic(w, p->fileName, p->source).c_str());
}

// The program's description: the file as a single Shadertoy pass with --channelN images, or a
// multipass JSON/directory (which names its own channels).
Result<playground::MultipassDesc> describe(const PlayArgs& args, playground::PlayMode mode) {
  bool channelGiven = false;
  for (const auto& c : args.channels) channelGiven |= !c.empty();
  if (mode == playground::PlayMode::Shadertoy) return playground::singlePassDesc(args.input, args.channels);
  if (channelGiven)
    return makeError("--channel0..3 apply to a single Shadertoy shader; " + args.input +
                     " is a multipass program: name its channels in its JSON");
  std::error_code ec;
  if (std::filesystem::is_directory(args.input, ec)) return playground::loadMultipassDirectory(args.input);
  return playground::loadMultipassJson(args.input);
}

} // namespace

CLI::App* addPlayCommand(CLI::App& app, PlayArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "play",
      "Shader playground: a Shadertoy shader, a multipass program or an effect, windowed or headless");
  cmd->add_option(
         "file", args.input,
         "Shadertoy shader (.glsl/.frag with mainImage), multipass JSON or directory, or effect JSON")
      ->required();
  cmd->add_option("-o,--output", args.output,
                  "Run headless and write the image: .png (8-bit) or .exr (float); a pattern such as "
                  "out_%04d.png writes every frame. Without -o a window opens");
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
  for (int c = 0; c < 4; ++c)
    cmd->add_option("--channel" + std::to_string(c), args.channels[c],
                    "iChannel" + std::to_string(c) +
                        " of a Shadertoy shader: an image file (mipmapped, repeat, flipped upright) or a "
                        "directory of cube faces px nx py ny pz nz");
  cmd->add_option("--mesh", args.mesh, "Full-pipeline mode: the built-in mesh (default sphere)");
  cmd->add_option("--screenshot", args.screenshot,
                  "Windowed: run --frames frames on the headless clock, write the last as presented, exit");
  cmd->add_option("--present", args.present, "Windowed: present mode fifo (default), mailbox or immediate");
  cmd->add_flag("--no-ui", args.noUi, "Windowed: no overlay");
  return cmd;
}

namespace {

int runPlayHeadless(const PlayArgs& args, playground::PlayMode mode) {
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

  auto desc = describe(args, mode);
  if (!desc) return badInput("play", desc.error().message);
  const playground::MultipassCompile compiled = playground::compileMultipass(*desc);
  if (!compiled.ok()) return printCompileErrors(compiled, args.input);
  printWarnings(compiled);
  if (auto ok = playground::loadChannelTextures(*desc); !ok) return badInput("play", ok.error().message);

  auto ctx = vk::Context::create({args.device, args.validate, {}, {}});
  if (!ctx) return badInput("play", ctx.error().message);
  auto program = playground::Multipass::create(**ctx, playground::makeProgram(*desc, compiled),
                                               {uint32_t(clock.width), uint32_t(clock.height), format});
  if (!program) return badInput("play", program.error().message);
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
  auto run = playground::runHeadless(**program, clock, sequence, sink);
  if (rc != kExitOk) return rc;
  if (!run) return badInput("play", run.error().message);
  return kExitOk;
}

} // namespace

int runPlay(const PlayArgs& args) {
  auto mode = playground::detectPlayMode(args.input);
  if (!mode) return badInput("play", mode.error().message);
  if (*mode == playground::PlayMode::Effect) return runPlayPipeline(args);
  if (args.output.empty()) return runPlayWindow(args);
  for (const auto* windowOnly : {&args.screenshot, &args.present})
    if (!windowOnly->empty())
      return badInput("play", "--screenshot and --present are for the window; with -o the run is headless");
  return runPlayHeadless(args, *mode);
}

} // namespace rtr::cli
