#pragma once
// The user-declared input locations of a SPIR-V module (Input-storage variables with a Location
// decoration; built-ins excluded; a matrix or array input counts every location it occupies). The
// pipeline supplies exactly these vertex attributes, so a shader that ignores a vertex field costs no
// fetch and raises no "not consumed" warning (STYLE §11: derive interfaces from SPIR-V rather than
// restating them). Limits: whole-variable locations only (no per-member locations of input blocks), which
// is all vertex shaders may use for attributes; 64-bit types count one location per column.
#include <cstdint>
#include <set>
#include <span>

namespace rtr::vk {

std::set<uint32_t> spirvInputLocations(std::span<const uint32_t> words);

} // namespace rtr::vk
