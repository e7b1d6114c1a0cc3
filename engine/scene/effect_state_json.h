#pragma once
// Internal: reads an effect file's "state" object into a PipelineDesc (effect_state_json.cpp).
#include "gfx/pipeline_desc.h"
#include "scene/json_reader.h"

namespace rtr::scene::detail {

// Keys absent from the JSON keep the values already in `desc` (the PipelineDesc defaults for a new effect).
bool readPipelineState(const json::Value& v, gfx::PipelineDesc& desc);

} // namespace rtr::scene::detail
