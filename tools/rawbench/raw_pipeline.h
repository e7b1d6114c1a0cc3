#pragma once
// The spec's fixed state as one classic render pass and one graphics pipeline (all state static).
#include "raw_spheres.h"

#include <vulkan/vulkan.h>

namespace rtr::rawbench {

inline constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_SRGB;
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// Push-constant layout of both variants (the spec's byte ranges).
inline constexpr uint32_t kPushViewProjOffset = 0; // mat4, vertex stage
inline constexpr uint32_t kPushOffsetOffset = 64;  // vec4, vertex stage (used only by Variant::Draws)
inline constexpr uint32_t kPushEyeOffset = 80;     // vec4, fragment stage
inline constexpr uint32_t kPushSize = 96;

// One subpass; attachments 0 = colour (multisampled when samples > 1), 1 = depth, 2 = single-sample resolve
// target (only when samples > 1). Colour and depth use loadOp CLEAR. The single-sample colour target ends
// in COLOR_ATTACHMENT_OPTIMAL, which is where the readback expects it.
VkRenderPass createRenderPass(VkDevice device, VkSampleCountFlagBits samples);

VkPipelineLayout createPipelineLayout(VkDevice device);

VkPipeline createPipeline(VkDevice device, VkRenderPass pass, VkPipelineLayout layout, Variant variant,
                          VkSampleCountFlagBits samples, VkExtent2D extent);

} // namespace rtr::rawbench
