#pragma once
// The texturing library shaders/lib/texturing.glsl compiled as C++ (GLM standing in for GLSL's types), as
// gfx/shading.h does for the shading library: projector and corresponder functions, bicubic weights, the
// distance-field and summed-area helpers, the derivative tangent frame.
#include "gfx/shading.h"

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec2.hpp>

namespace rtr::shading {
namespace {
using namespace glm;
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include "lib/texturing.glsl"
#pragma GCC diagnostic pop
} // namespace
} // namespace rtr::shading
