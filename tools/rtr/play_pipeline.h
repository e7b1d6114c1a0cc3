#pragma once
// rtr play EFFECT.json: the playground's full-pipeline mode (an effect file's vertex, optional geometry and
// fragment shaders plus its whole PipelineDesc state, drawn on a built-in mesh or a scene through
// render::Renderer). cmd_play.cpp dispatches here when playground mode detection says "effect".
#include "cmd_play.h"

namespace rtr::cli {

// Headless with -o (frame written like rtr render writes it); exit codes as every subcommand: 0 ok,
// 1 validation messages, 2 bad input (one line naming the file and where, nothing written).
int runPlayPipeline(const PlayArgs& args);

} // namespace rtr::cli
