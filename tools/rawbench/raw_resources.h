#pragma once
// Thin free functions over buffers, images and one-shot submits; the caller destroys what it creates.
// Memory is one vkAllocateMemory per resource: this program makes about ten, so no suballocator.
#include "raw_context.h"

#include <functional>
#include <vulkan/vulkan.h>

namespace rtr::rawbench {

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr; // set for host-visible buffers (persistently mapped)
};

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
};

// Aborts if no memory type has all of `required`; prefers one that also has `preferred`.
Buffer createBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                    VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred = 0);
void destroyBuffer(VkDevice device, Buffer& buffer);

// A 2D, one-mip, one-layer, optimal-tiling image plus a view of `aspect`.
Image createImage(const Context& ctx, VkFormat format, VkExtent2D extent, VkSampleCountFlagBits samples,
                  VkImageUsageFlags usage, VkImageAspectFlags aspect);
void destroyImage(VkDevice device, Image& image);

// Records `record` into a fresh command buffer from `pool`, submits it and waits (setup only, never timed).
void submitOnce(const Context& ctx, VkCommandPool pool, const std::function<void(VkCommandBuffer)>& record);

// A device-local buffer filled through a host-visible staging buffer. The copy is followed by a barrier to
// VERTEX_INPUT (vertex-attribute and index reads), so later submissions may read it without one.
Buffer createDeviceLocalBuffer(const Context& ctx, VkCommandPool pool, const void* data, VkDeviceSize size,
                               VkBufferUsageFlags usage);

} // namespace rtr::rawbench
