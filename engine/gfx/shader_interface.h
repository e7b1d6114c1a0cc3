#pragma once
// C++ mirror of shaders/lib/interface.glsl, the interface between the engine and every effect's shaders:
// the std140 frame and light blocks, the push-constant material block, and the specialization
// constants (ShaderVariant). Both backends read these: the Vulkan backend uploads them, the CPU
// reference's shader twins (reference/lit_shaders.h) read them directly.
// Per-instance records are gfx::InstanceData (a vertex stream).
// Change both together; the asserts catch size and offset drift on this side.
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>

namespace rtr::gfx {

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

// The specialization constants of the engine interface, constant_id = field index: static flow control
// (note §3.2), so each combination is its own pipeline. Plain int32 values.
struct ShaderVariant {
  int32_t shadingFrequency = 2; // 0: flat, 1: Gouraud, 2: Phong
  int32_t vertexColor = 0;      // the mesh has colours other than white
  int32_t lightCount = 1;       // the sum over lights is unrolled for this count
  int32_t alphaMask = 0;        // alpha mode "mask": the pixel shader may discard
  int32_t doubleSided = 0;      // back faces are drawn, shaded with the flipped normal
  int32_t unlit = 0;            // L_o = base colour (KHR_materials_unlit)
  int32_t orthographic = 0;     // the camera is orthographic: v is constant
  int32_t normalMatrix = 1;     // some instance has non-uniform scale or shear (else mat3(model) serves)
  int32_t alphaBlend = 0;       // alpha mode "blend": alpha is written (else 1)
  bool operator==(const ShaderVariant&) const = default;
};
inline constexpr int kShaderVariantConstants = 9;
static_assert(sizeof(ShaderVariant) == kShaderVariantConstants * sizeof(int32_t));

} // namespace rtr::gfx
