#pragma once
// Shader stages of the graphics and compute pipelines (seed §3.1) and how a file name names one.
// Files are called `name.<stage>.glsl` or `name.<stage>` with the glslang stage suffixes
// vert, tesc, tese, geom, frag, comp. A name without one of them is an error: no stage is ever guessed.
#include "core/result.h"

#include <cstdint>
#include <filesystem>
#include <string_view>

namespace rtr::shader {

enum class Stage : uint8_t { Vertex, TessControl, TessEvaluation, Geometry, Fragment, Compute, Count };

// The file-name suffix of a stage ("vert", "tesc", ...); "?" for Stage::Count.
std::string_view stageSuffix(Stage stage);
// A readable stage name for messages ("vertex", "tessellation control", ...).
std::string_view stageName(Stage stage);

// "lit.frag.glsl" and "lit.frag" -> Fragment. The suffix is matched case-insensitively.
// Unknown or missing suffix -> Error "path: cannot tell the shader stage ...".
Result<Stage> stageFromPath(const std::filesystem::path& path);

} // namespace rtr::shader
