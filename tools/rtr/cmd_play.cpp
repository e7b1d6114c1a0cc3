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
#include "play_window_common.h"
#include "playground/channel_textures.h"
#include "playground/diagnostic_print.h"
#include "playground/headless.h"
#include "playground/multipass_compile.h"
#include "playground/play_mode.h"
#include "playground/program_load.h"
#include "playground/shadertoy_mouse.h"
#include "playground/shadertoy_source.h"
#include "vk/context.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace rtr::cli {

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
      "Colour target: unorm (R8G8B8A8_UNORM, as Shadertoy; the default), srgb (R8G8B8A8_SRGB, encodes; "
      "the default for effect files) or float (R16G16B16A16_SFLOAT)");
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
  cmd->add_flag("--screenshot-ui", args.screenshotUi,
                "Windowed: screenshots (--screenshot, F12) include the overlay, for documentation pictures");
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
    auto mouse = playground::parseMouseOption(args.mouse);
    if (!mouse) return reportError("play", mouse.error());
    clock.mouse = *mouse;
  }
  if (!args.date.empty()) {
    auto date = playground::parseDate(args.date);
    if (!date) return reportError("play", date.error());
    clock.date = *date;
  }
  if (auto ok = playground::check(clock); !ok) return reportError("play", ok.error());
  gfx::ColorFormat format = gfx::ColorFormat::RGBA8_UNORM;
  if (!gfx::parse(args.format, format))
    return badInput("play", "--format " + args.format + ": expected unorm, srgb or float");
  const bool sequence = args.output.find('%') != std::string::npos;
  if (sequence)
    if (auto ok = checkFramePattern(args.output); !ok) return reportError("play", ok.error());
  const std::string firstPath = sequence ? framePath(args.output, 0) : args.output;
  if (auto ok = checkWritableImagePath(firstPath); !ok) return reportError("play", ok.error());

  // The same load as the window's (playground/program_load.h): description, compile, channel images.
  const playground::ProgramBuild built = playground::buildProgram(args.input, mode, args.channels);
  if (!built.ok()) return printBuildErrors(built, args.input);
  std::fputs(built.warnings().c_str(), stderr);
  playground::ProgramUniforms uniforms; // the files' defaults for the user uniforms
  uniforms.update(built.compiled);

  auto ctx = vk::Context::create({args.device, args.validate, {}, {}});
  if (!ctx) return reportError("play", ctx.error());
  auto program = playground::Multipass::create(**ctx, built.program(),
                                               {uint32_t(clock.width), uint32_t(clock.height), format});
  if (!program) return reportError("play", program.error());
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
  auto run = playground::runHeadless(**program, clock, sequence, sink, uniforms.bytes());
  if (rc != kExitOk) return rc;
  if (!run) return reportError("play", run.error());
  return kExitOk;
}

} // namespace

int runPlay(const PlayArgs& given) {
  auto mode = playground::detectPlayMode(given.input);
  if (!mode) return reportError("play", mode.error());
  PlayArgs args = given;
  // Shadertoy shows the Image pass's values unencoded; an effect computes linear radiance, which an sRGB
  // target encodes, as `rtr render` does.
  if (args.format.empty()) args.format = *mode == playground::PlayMode::Effect ? "srgb" : "unorm";
  if (!args.output.empty()) {
    for (const auto* windowOnly : {&args.screenshot, &args.present})
      if (!windowOnly->empty())
        return badInput("play", "--screenshot and --present are for the window; with -o the run is headless");
    if (args.screenshotUi) // --no-ui is accepted: a headless run has no overlay anyway
      return badInput("play", "--screenshot-ui is for the window; with -o the run is headless");
  }
  if (*mode == playground::PlayMode::Effect) return runPlayPipeline(args);
  if (args.output.empty()) return runPlayWindow(args);
  return runPlayHeadless(args, *mode);
}

} // namespace rtr::cli
