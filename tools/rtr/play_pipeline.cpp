// rtr play EFFECT.json -o OUT.png: the playground's full-pipeline mode, headless (the window is
// play_pipeline_window.cpp). Frames are rendered as rtr render renders scenes (same renderer, same file
// writing: an sRGB target is encoded, a float target goes to .exr as it is); frame i is at t = T + i/F
// (the scene's animations with --mesh FILE), the last frame is written, or every frame for a %04d pattern.
// Order, for the "nothing half-written" rule: options, output path, mesh, effect JSON and shader compile,
// device, then pixels; images go to a temporary file that is renamed (core/image_io.h).
#include "play_pipeline.h"

#include "core/image_io.h"
#include "frame_sequence.h"
#include "playground/full_pipeline.h"
#include "playground/headless_clock.h"

#include <cstdio>

namespace rtr::cli {
namespace {

// --mesh NAME picks a built-in mesh; a scene or glTF file name shows the effect on that scene instead.
playground::EffectSubject subjectFor(const std::string& mesh) {
  playground::EffectSubject s;
  const std::filesystem::path p(mesh);
  const std::string ext = p.extension().string();
  if (ext == ".json" || ext == ".gltf" || ext == ".glb")
    s.scene = p;
  else if (!mesh.empty())
    s.mesh = mesh;
  return s;
}

int printCompileErrors(const playground::EffectPlayer::Load& load, const std::string& file) {
  std::fputs(load.message.c_str(), stderr);
  std::fprintf(stderr, "rtr play: %s: %zu error%s, nothing written\n", file.c_str(), load.errors,
               load.errors == 1 ? "" : "s");
  return kExitBadInput;
}

} // namespace

Result<EffectSetup> effectOptions(const PlayArgs& args) {
  if (!args.mouse.empty() || !args.date.empty())
    return makeError("--mouse and --date are Shadertoy inputs; " + args.input +
                     " is an effect file (full-pipeline mode)");
  EffectSetup s;
  s.clock.width = args.width; // the same checks and time rule as Shadertoy mode
  s.clock.height = args.height;
  s.clock.startTime = args.time;
  s.clock.frames = args.frames;
  s.clock.fps = args.fps;
  RTR_TRY(playground::check(s.clock));
  s.frame.width = args.width;
  s.frame.height = args.height;
  if (!gfx::parse(args.format, s.frame.format))
    return makeError("--format " + args.format + ": expected unorm, srgb or float");
  s.subject = subjectFor(args.mesh);
  return s;
}

int loadEffect(const PlayArgs& args, EffectSetup& setup) {
  if (setup.subject.scene.empty())
    if (auto mesh = playground::builtinMesh(setup.subject.mesh); !mesh)
      return reportError("play", mesh.error());
  auto check = playground::checkEffect(args.input);
  if (check && !check->ok()) {
    playground::EffectPlayer::Load failed;
    failed.errors = check->errorCount();
    failed.message = check->diagnostics();
    return printCompileErrors(failed, args.input);
  }
  if (!check) return reportError("play", check.error());
  for (const auto& s : check->stages)
    for (const auto& w : s.compilation.spirv.warnings)
      std::fprintf(stderr, "%s\n", shader::formatDiagnostic(w).c_str());
  setup.check = std::move(*check);
  return kExitOk;
}

int runPlayPipeline(const PlayArgs& args) {
  auto setup = effectOptions(args);
  if (!setup) return reportError("play", setup.error());
  if (args.output.empty()) return runPlayPipelineWindow(args, *setup);
  const playground::HeadlessClock& clock = setup->clock;
  const bool sequence = args.output.find('%') != std::string::npos;
  if (sequence)
    if (auto ok = checkFramePattern(args.output); !ok) return reportError("play", ok.error());
  const std::string firstPath = sequence ? framePath(args.output, 0) : args.output;
  if (auto ok = checkWritableImagePath(firstPath); !ok) return reportError("play", ok.error());
  if (int rc = loadEffect(args, *setup); rc != kExitOk) return rc;

  render::RendererOptions options;
  options.device = args.device;
  options.validate = args.validate;
  auto renderer = render::Renderer::create(options);
  if (!renderer) return reportError("play", renderer.error());
  playground::EffectPlayer player(**renderer, args.input, setup->subject);
  if (auto load = player.apply(std::move(*setup->check)); !load.ok) return badInput("play", load.errorLine);

  // Effects have no feedback between frames: only the frames that are written are rendered.
  for (int i = sequence ? 0 : clock.frames - 1; i < clock.frames; ++i) {
    const double t = clock.startTime + double(i) / clock.fps;
    auto image = player.render(setup->frame, float(t));
    if (!image) return reportError("play", image.error());
    if (int rc = reportValidation("play", **renderer); rc != kExitOk) return rc;
    const std::string path = sequence ? framePath(args.output, i) : args.output;
    if (auto written = writeImage(path, *image); !written) return reportError("play", written.error());
    std::printf("wrote %s (%dx%d, %s, frame %d, t = %g s)\n", path.c_str(), image->width, image->height,
                args.format.c_str(), i, t);
  }
  return kExitOk;
}

} // namespace rtr::cli
