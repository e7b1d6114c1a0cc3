#pragma once
// The engine interface of every effect's shaders (gfx/shader_interface.h, shaders/lib/interface.glsl and
// textures.glsl) as Vulkan objects: set 0 (frame and light blocks, the vertex-blending and morphing
// storage buffers), set 1 (a material's texture units) and the push-constant material block. One pipeline
// layout serves every effect, so pipelines of different effects share bound descriptor sets.
#include "core/result.h"
#include "vk/resources.h"

namespace rtr::vk {

struct EngineLayout {
  UniqueDescriptorSetLayout frameSet;   // set 0
  UniqueDescriptorSetLayout textureSet; // set 1
  UniquePipelineLayout pipeline;
};

Result<EngineLayout> createEngineLayout(const Context& ctx);

} // namespace rtr::vk
