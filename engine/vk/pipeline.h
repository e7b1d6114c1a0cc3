#pragma once
// PipelineDesc -> VkPipeline (dynamic rendering; viewport and scissor are dynamic state). Thin: every
// field of the description maps onto its Vulkan field (see gfx/pipeline_desc.h), nothing is decided here.
// The state is checked against the device's features first, so an effect asking for wide lines on a
// device without them gets an Error, not a validation message.
#include "core/result.h"
#include "gfx/pipeline_desc.h"
#include "vk/resources.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace rtr::vk {

struct ShaderStage {
  VkShaderStageFlagBits stage = VK_SHADER_STAGE_VERTEX_BIT;
  std::span<const uint32_t> spirv;
  std::string name; // for debug names and messages
};

struct SpecConstant {
  uint32_t id = 0;
  int32_t value = 0;
};

struct VertexInput {
  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
};
// The engine's vertex streams (gfx::kVertexStreams) restricted to the locations the vertex shader declares;
// each binding appears once, and only if one of its locations is used. Without `skinnedMesh` the joint
// and weight streams (bindings 5, 6) get stride 0: every vertex reads element 0 of whatever is bound there
// (the renderer binds a small zeroed buffer), so an unskinned draw of a shader declaring them fetches
// nothing per vertex and still provides every declared input, as Vulkan requires. Likewise without
// `twoUvSets` (ShaderVariant::uvSets == 1) the TEXCOORD_1 stream (binding 7) gets stride 0.
VertexInput meshVertexInput(std::span<const uint32_t> vertexSpirv, bool skinnedMesh = false,
                            bool twoUvSets = false);

struct GraphicsPipelineInfo {
  std::vector<ShaderStage> stages;
  std::vector<SpecConstant> specialization; // applied to every stage
  VertexInput vertexInput;
  gfx::PipelineDesc desc;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  std::string name;
  // When set, colour target 0's format instead of desc.targets.color[0]: for targets outside
  // gfx::ColorFormat, e.g. the playground's R32G32B32A32_SFLOAT buffers.
  VkFormat colorFormatOverride = VK_FORMAT_UNDEFINED;
};

// Why the device cannot run `desc`, or empty when it can.
std::string unsupportedState(const Context& ctx, const gfx::PipelineDesc& desc);

Result<UniquePipeline> createGraphicsPipeline(const Context& ctx, const GraphicsPipelineInfo& info);

} // namespace rtr::vk
