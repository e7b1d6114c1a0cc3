#pragma once
// Which playground mode a file asks for (rtr play FILE):
//   .glsl / .frag (any other non-JSON file too)  -> Shadertoy: one Image pass with mainImage
//   a directory, or JSON with "image"            -> Multipass (multipass_desc.h)
//   JSON with "vertex" / "fragment"              -> Effect: full-pipeline mode (an effect file)
// A JSON file is parsed (syntax errors are "file:line:column: message"); one with neither shape is an
// error naming the keys looked for. A missing path with a shader extension is Shadertoy (so its compile
// reports the missing file as a compile would); a missing JSON or other path is "path: no such file".
#include "core/result.h"

#include <filesystem>

namespace rtr::playground {

enum class PlayMode { Shadertoy, Multipass, Effect };
const char* playModeName(PlayMode mode); // "shadertoy", "multipass", "effect"

Result<PlayMode> detectPlayMode(const std::filesystem::path& path);

} // namespace rtr::playground
