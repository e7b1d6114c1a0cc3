#pragma once
// C++ mirror of shaders/lib/interface.glsl (std140 frame block, std430 lights, push-constant material).
// Per-instance records are gfx::InstanceData (a vertex stream).
// Change both together; the asserts catch size and offset drift on this side.
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>

namespace rtr::render {


struct GpuFrame {
  glm::mat4 view;
  glm::mat4 proj;
  glm::mat4 viewProj;
  glm::vec4 eye;     // xyz position, w = 1 (perspective); or direction toward the viewer, w = 0 (orthographic)
  glm::vec4 ambient; // rgb
  uint32_t counts[4]; // x: light count
};
static_assert(sizeof(GpuFrame) == 240 && offsetof(GpuFrame, eye) == 192 && offsetof(GpuFrame, counts) == 224);

struct GpuLight {
  glm::vec4 toLight;
  glm::vec4 irradiance;
};
static_assert(sizeof(GpuLight) == 32);

// Push constants, one block per draw: the material's per-model constants (note §5.5.1).
struct GpuMaterial {
  glm::vec4 baseColor; // c_diff, alpha
  glm::vec4 Kd;        // rgb K_d = c_diff/π, w alpha cutoff
  glm::vec4 Ks;        // rgb K_s = (m+8)/(8π) c_spec, w m
  glm::vec4 Ka;        // rgb ambient ⊗ c_diff
  glm::vec4 emissive;  // rgb
};
static_assert(sizeof(GpuMaterial) == 80);

} // namespace rtr::render
