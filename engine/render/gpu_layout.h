#pragma once
// C++ mirror of shaders/lib/interface.glsl (std140 frame block, std430 light and object records).
// Change both together; the asserts catch size and offset drift on this side.
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>

namespace rtr::render {

inline constexpr uint32_t kFlagUnlit = 1u; // RTR_FLAG_UNLIT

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

struct GpuObject {
  glm::mat4 model;
  glm::mat4 normalMatrix;
};
static_assert(sizeof(GpuObject) == 128);

// Push constants, one block per draw (the material).
struct GpuMaterial {
  glm::vec4 baseColor;
  glm::vec4 specular; // rgb c_spec, w shininess
  glm::vec4 emissive; // rgb emission, w alpha cutoff
  uint32_t flags[4];
};
static_assert(sizeof(GpuMaterial) == 64 && offsetof(GpuMaterial, flags) == 48);

} // namespace rtr::render
