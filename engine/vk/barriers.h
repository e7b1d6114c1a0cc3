#pragma once
// Synchronization2 barriers as rtr records them: one image layout transition with its execution and memory
// dependency, and one global memory dependency. Every queue-family index is IGNORED (one queue, see
// context.h). The stage/access pairs stay explicit at each call: they are the part worth reading.
#include <vulkan/vulkan.h>

namespace rtr::vk {

inline constexpr VkImageSubresourceRange kColorLevel0 = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};

// `image` from layout `from` to `to`: work in srcStage doing srcAccess happens before work in dstStage
// doing dstAccess, and the transition between them.
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess, const VkImageSubresourceRange& range = kColorLevel0);

// A global memory dependency (buffers, host reads of copies).
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

// Transfer writes (copies into host-visible buffers) made visible to host reads after the fence wait.
inline void hostReadBarrier(VkCommandBuffer cmd) {
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

} // namespace rtr::vk
