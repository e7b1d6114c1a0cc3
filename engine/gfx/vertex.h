#pragma once
// The engine's one mesh vertex, shared by every built-in effect and by the CPU reference.
// Shader side: shaders/lib/interface.glsl declares the same locations.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstddef>

namespace rtr::gfx {

struct Vertex {
  glm::vec3 position{0.0f};        // location 0
  glm::vec3 normal{0.0f, 0.0f, 1.0f}; // location 1
  glm::vec4 color{1.0f};           // location 2: COLOR_0 (linear RGBA), white when the mesh has none
  glm::vec2 uv0{0.0f};             // location 3: TEXCOORD_0 (textures arrive later; carried already)
};
static_assert(sizeof(Vertex) == 48 && offsetof(Vertex, normal) == 12 && offsetof(Vertex, color) == 24 &&
              offsetof(Vertex, uv0) == 40);

} // namespace rtr::gfx
