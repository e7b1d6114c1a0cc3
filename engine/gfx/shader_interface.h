#pragma once
// C++ mirror of shaders/lib/interface.glsl, the interface between the engine and every effect's shaders:
// the std140 frame and light blocks, the push-constant material block, and the specialization
// constants (ShaderVariant). Both backends read these: the Vulkan backend uploads them, the CPU
// reference's shader twins (reference/lit_shaders.h) read them directly.
// Per-instance records are gfx::InstanceData (a vertex stream).
// Change both together; the asserts catch size and offset drift on this side.
#include <cstddef>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace rtr::gfx {

struct GpuFrame {
  glm::mat4 view;
  glm::mat4 proj;
  glm::mat4 viewProj;
  glm::vec4 eye; // xyz position, w = 1 (perspective); or direction toward the viewer, w = 0 (orthographic)
  glm::vec4 ambient;  // rgb
  uint32_t counts[4]; // x: light count
};
static_assert(sizeof(GpuFrame) == 240 && offsetof(GpuFrame, eye) == 192 && offsetof(GpuFrame, counts) == 224);

struct GpuLight {
  glm::vec4 toLight;
  glm::vec4 irradiance;
};
static_assert(sizeof(GpuLight) == 32);

// Push constants, one block per draw: the material's per-model constants (note §5.5.1) and where the draw's
// vertex blending and morphing data start in the storage buffers below.
struct GpuMaterial {
  glm::vec4 baseColor; // c_diff, alpha
  glm::vec4 Kd;        // rgb K_d = c_diff/π, w alpha cutoff
  glm::vec4 Ks;        // rgb K_s = (m+8)/(8π) c_spec, w m
  glm::vec4 Ka;        // rgb ambient ⊗ c_diff
  glm::vec4 emissive;  // rgb
  // x: first vec4 of the draw's joint palette in `skinning` (binding 2); y: first weight in `morphWeights`
  // (binding 4); z: first vec4 of the mesh's deltas in `morphDeltas` (binding 3); w: the mesh's vertex count.
  glm::uvec4 draw{0u};
};
static_assert(sizeof(GpuMaterial) == 96 && offsetof(GpuMaterial, draw) == 80);

// Set 0: 0 FrameBlock, 1 LightBlock (uniform); 2..4 vertex-stage storage buffers (std430) for vertex
// blending (note §4.4) and morphing (§4.5):
// - binding 2 `vec4 skinning[]`: joint palettes. Linear blend skinning: per joint 3 vec4, the rows of the
//   3x4 affine part of the joint matrix (skinning[x + 3j + r] = row r of joint j); dual-quaternion
//   skinning: per joint 2 vec4, the real and the dual part (quaternions as x, y, z, w), skinning[x + 2j]
//   and skinning[x + 2j + 1].
// - binding 3 `vec4 morphDeltas[]`: per mesh, per target k, per vertex v: Δp then Δn (xyz, w = 0) at
//   morphDeltas[z + 2 (k·w + v)] and [... + 1].
// - binding 4 `float morphWeights[]`: per draw, one weight per target at morphWeights[y + k].
// Each buffer holds at least one element (Vulkan buffers cannot be empty).
inline constexpr uint32_t kSkinningBinding = 2, kMorphDeltasBinding = 3, kMorphWeightsBinding = 4;
inline constexpr uint32_t kLbsVec4PerJoint = 3, kDqsVec4PerJoint = 2, kVec4PerMorphDelta = 2;

// Set 1, one descriptor set per material (note §6): bindings 0..4 the combined image samplers of the
// texture slots (sampler2D, scene::TextureSlotId order; an unbound slot holds a 1x1 white texture),
// binding 5 a samplerCube (the base colour texture when it is a cube map), binding 6 the TextureBlock.
inline constexpr uint32_t kTextureSet = 1, kTextureSlotCount = 5, kCubeTextureBinding = 5,
                          kTextureBlockBinding = 6;

// The corresponder function of one slot (std140): uv' = (dot(row0.xyz, (u, v, 1)), dot(row1.xyz, (u, v, 1))),
// the top two rows of the slot's 3x3 texture matrix. row0.w: the UV set (0 or 1); row1.w: the slot's scale
// (normal scale, occlusion strength).
struct GpuTextureSlot {
  glm::vec4 row0{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec4 row1{0.0f, 1.0f, 0.0f, 1.0f};
};
static_assert(sizeof(GpuTextureSlot) == 32);

struct GpuTextureBlock {
  GpuTextureSlot slot[kTextureSlotCount];
  glm::mat4 projector{1.0f};   // world -> projector space (projector functions, §6.1)
  glm::vec4 size{0.0f};        // xy: base colour level-0 size in texels, zw: 1 / size (bicubic, SAT)
  glm::vec4 tableOffset{0.0f}; // summed-area table: the mean subtracted before summing, added back
};
static_assert(sizeof(GpuTextureBlock) == 256 && offsetof(GpuTextureBlock, projector) == 160);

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
  int32_t skinning = 0;         // vertex blending (note §4.4): 0 none, 1 linear blend, 2 dual quaternion
  int32_t morphTargets = 0;     // morph targets (§4.5) of the mesh: 0 none, else their count (loop unrolled)
  int32_t textures = 0;         // bit i: texture slot i (scene::TextureSlotId) is bound and sampled (§6)
  int32_t projector = 0;        // scene::Projector of the base colour texture (§6.1): 0 uv, 1 planar, ...
  int32_t textureFilter = 0;    // scene::TextureFilter of the base colour texture: 0 sampler only, ...
  int32_t uvSets = 1;           // 2: some slot reads TEXCOORD_1 (the vertex stage passes both sets)
  bool operator==(const ShaderVariant&) const = default;
};
inline constexpr int kShaderVariantConstants = 15;
static_assert(sizeof(ShaderVariant) == kShaderVariantConstants * sizeof(int32_t));

} // namespace rtr::gfx
