#pragma once
// rtr play EFFECT.json: the playground's full-pipeline mode (an effect file's vertex, optional geometry and
// fragment shaders plus its whole PipelineDesc state, drawn on a built-in mesh or a scene through
// render::Renderer). cmd_play.cpp dispatches here when playground mode detection says "effect".
#include "cmd_play.h"
#include "playground/full_pipeline.h"
#include "playground/headless_clock.h"
#include "render/renderer.h"

#include <optional>

namespace rtr::cli {

// With -o headless (frame written like rtr render writes it); without, a window (play_pipeline_window.cpp).
// Exit codes as every subcommand: 0 ok, 1 validation messages, 2 bad input (one line naming the file and
// where, nothing written).
int runPlayPipeline(const PlayArgs& args);

// Shared by the headless and windowed paths (internal to rtr play).
struct EffectSetup {
  playground::HeadlessClock clock; // frame i at t = T + i/F
  render::FrameOptions frame;      // size and format from the options
  playground::EffectSubject subject;
  std::optional<playground::EffectCheck> check; // filled by loadEffect
};
// The options (Shadertoy-only ones refused, the clock checked, --format, --mesh); Error: the line to print.
Result<EffectSetup> effectOptions(const PlayArgs& args);
// The mesh name and the effect with its shaders: kExitOk, or the diagnostics printed and kExitBadInput.
// Warnings are printed.
int loadEffect(const PlayArgs& args, EffectSetup& setup);
// The window: an orbit camera, hot reload of the effect JSON and its shaders, --screenshot.
int runPlayPipelineWindow(const PlayArgs& args, EffectSetup& setup);

} // namespace rtr::cli
