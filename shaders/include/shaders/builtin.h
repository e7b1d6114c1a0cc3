#pragma once
// The built-in shaders, compiled at build time and embedded, and the text of the shading library and the
// built-in effect files. Keys are paths relative to shaders/: "lit.vert.glsl", "lib/shading.glsl",
// "effects/lit.json".
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace rtr::shaders {

std::span<const uint32_t> builtinSpirv(std::string_view file); // empty when unknown
std::string_view builtinText(std::string_view file);          // empty when unknown
std::vector<std::string_view> builtinTextFiles();

} // namespace rtr::shaders
