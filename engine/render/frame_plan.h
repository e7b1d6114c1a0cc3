#pragma once
// What a frame draws, decided once and shared by both backends: per-instance object records (model and
// normal matrices, material constants), the lights, and an ordered list of draws, each naming its effect,
// shading frequency and final PipelineDesc. Order follows the note's merger rule (§2.4.4): opaque and
// masked objects first, then blended ones back to front (sorted per instance by view depth of the
// instance's bounds centre).
#include "core/result.h"
#include "render/camera_setup.h"
#include "render/gpu_layout.h"
#include "render/renderer.h"
#include "scene/scene.h"

#include <string>
#include <vector>

namespace rtr::render {

// The specialization constants of the engine interface (shaders/lib/interface.glsl), constant_id = field
// index: static flow control (note §3.2), so each combination is its own pipeline. Plain int32 values.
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

struct PlannedDraw {
  int mesh = -1;
  std::string effect; // built-in effect name ("lit", "lit-flat") or an effect file path
  ShaderVariant variant;
  GpuMaterial material{}; // push constants
  gfx::PipelineDesc desc;   // the effect's state with alpha mode, sidedness, samples and formats applied
  uint32_t firstInstance = 0; // index of the first instance record
  uint32_t instanceCount = 1;
};

struct FramePlan {
  CameraSetup camera;
  GpuFrame frame{};
  std::vector<GpuLight> lights;
  std::vector<gfx::InstanceData> instances;
  std::vector<PlannedDraw> draws;
  glm::vec4 clear{0.0f};
};

// Effect state lookup: the renderer supplies the base state of an effect by name/path.
using EffectStateFn = Result<gfx::PipelineDesc> (*)(void* user, const std::string& effect);

Result<FramePlan> planFrame(const scene::Scene& scene, const FrameOptions& options, EffectStateFn effectState,
                            void* user);

// The light used when a scene has none: from above, front-right; E_L = π so a white Lambertian surface
// facing it has radiance 1 (L = c_diff/π · E_L cos θ_i).
scene::DirectionalLight defaultLight();

} // namespace rtr::render
