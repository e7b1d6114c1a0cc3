#pragma once
// The vertex blending library shaders/lib/skinning.glsl compiled as C++ (GLM standing in for GLSL's types),
// as gfx/shading.h does for the shading library: the CPU reference's vertex twin blends joints with the very
// text the vertex shader runs.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace rtr::skinning {
namespace {
using namespace glm;
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include "lib/skinning.glsl"
#pragma GCC diagnostic pop
} // namespace
} // namespace rtr::skinning
