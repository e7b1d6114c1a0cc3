#pragma once
// What a frame draws, decided once and shared by both backends: per-instance object records (model and
// normal matrices, material constants), the lights, and an ordered list of draws, each naming its effect,
// shading frequency and final PipelineDesc. Order follows the note's merger rule (§2.4.4): opaque and
// masked objects first, then blended ones back to front (sorted per instance by view depth of the
// instance's bounds centre). Vertex blending and morphing (render/deformation.h) choose each draw's variant
// and fill the storage buffers both backends bind; a skinned object is drawn once with an identity instance
// record (its joint matrices are in world space; extra transforms are ignored, glTF 2.0 §3.7.3.3).
#include "core/result.h"
#include "gfx/shader_interface.h"
#include "render/camera_setup.h"
#include "render/renderer.h"
#include "render/texture_plan.h"
#include "scene/scene.h"

#include <string>
#include <vector>

namespace rtr::render {

using gfx::GpuFrame;
using gfx::GpuLight;
using gfx::GpuMaterial;
using gfx::kShaderVariantConstants;
using gfx::ShaderVariant;

struct PlannedDraw {
  int mesh = -1;
  std::string effect; // built-in effect name ("lit", "lit-flat") or an effect file path
  ShaderVariant variant;
  GpuMaterial material{};     // push constants
  gfx::PipelineDesc desc;     // the effect's state with alpha mode, sidedness, samples and formats applied
  uint32_t firstInstance = 0; // index of the first instance record
  uint32_t instanceCount = 1;
  int textureSet = 0; // index into FramePlan::textureSets (set 1)
};

struct FramePlan {
  CameraSetup camera;
  GpuFrame frame{};
  std::vector<GpuLight> lights;
  std::vector<gfx::InstanceData> instances;
  std::vector<PlannedDraw> draws;
  glm::vec4 clear{0.0f};
  // Set 0 bindings 2..4 (gfx/shader_interface.h): joint palettes, morph deltas, morph weights (each
  // non-empty).
  std::vector<glm::vec4> skinning, morphDeltas;
  std::vector<float> morphWeights;
  // Set 1 per material (render/texture_plan.h); textureSets[0] is the empty set (no textures).
  std::vector<TextureSet> textureSets{TextureSet{}};
};

// Effect state lookup: the renderer supplies the base state of an effect by name/path.
using EffectStateFn = Result<gfx::PipelineDesc> (*)(void* user, const std::string& effect);

Result<FramePlan> planFrame(const scene::Scene& scene, const FrameOptions& options, EffectStateFn effectState,
                            void* user);

// The light used when a scene has none: from above, front-right; E_L = π so a white Lambertian surface
// facing it has radiance 1 (L = c_diff/π · E_L cos θ_i).
scene::DirectionalLight defaultLight();

} // namespace rtr::render
