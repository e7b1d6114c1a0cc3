#pragma once
// The shading library shaders/lib/shading.glsl compiled as C++ (with GLM standing in for GLSL's types):
// the very text the shaders run, so the application's per-model constants and the CPU reference use the
// same formulas as the GPU.
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace rtr::shading {
// GLSL has no `inline`: the functions get internal linkage instead, one copy per translation unit that
// uses them (they are small and meant to be inlined anyway); a unit that uses only some of them must not
// warn about the rest.
namespace {
using namespace glm;
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include "lib/shading.glsl"
#pragma GCC diagnostic pop
} // namespace
} // namespace rtr::shading
