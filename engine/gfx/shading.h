#pragma once
// The shading library shaders/lib/shading.glsl compiled as C++ (with GLM standing in for GLSL's types):
// the very text the shaders run, so the application's per-model constants and the CPU reference use the
// same formulas as the GPU.
#include <glm/geometric.hpp>
#include <glm/exponential.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace rtr::shading {
using namespace glm;
#include "lib/shading.glsl"
} // namespace rtr::shading
