#pragma once
// The Presenter's per-frame work on the host and in its command buffer: the frame converted into the
// swapchain's channel order (staging), the transfer into the swapchain image, the optional screenshot copy
// taken BEFORE the overlay, and the overlay render pass. Internal to engine/platform.
#include "core/image.h"
#include "core/result.h"
#include "vk/resources.h"

#include <vulkan/vulkan.h>

struct ImDrawData;

namespace rtr::platform {

struct PresentTarget {
  VkImage image = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  VkRenderPass pass = VK_NULL_HANDLE;
  VkExtent2D extent{0, 0};
  VkFormat format = VK_FORMAT_UNDEFINED; // B8G8R8A8_UNORM or R8G8B8A8_UNORM
};

// `frame` as 8-bit texels in `format`'s order (floats quantised as core/image_convert's quantizeUnorm8:
// clamped, rounded, not encoded) in a host-visible buffer, grown when needed. Empty frame: nothing.
// Allocation failures are Failed-tier errors (vk/resources.h).
Result<void> fillStaging(const vk::Context& ctx, const rtr::Image& frame, VkFormat format,
                         vk::UniqueBuffer& staging);
// A host-visible buffer big enough for a copy of the whole swapchain image.
Result<void> ensureReadback(const vk::Context& ctx, VkExtent2D extent, vk::UniqueBuffer& readback);
// Records: image to TRANSFER_DST (contents discarded), black clear when the frame does not cover the
// image, the frame copied 1:1 at the top-left (clipped), the readback copy when `readback`, then the
// overlay pass (ImGui draw data when `overlay`), which leaves the image in PRESENT_SRC_KHR. With
// `readbackAfterOverlay` the readback copy is taken after the overlay instead (what the window shows).
// With `timestamps` (a pool of two), the whole recording is bracketed by timestamps 0 and 1.
Result<void> recordPresent(VkCommandBuffer cmd, const PresentTarget& target, const rtr::Image& frame,
                           const vk::UniqueBuffer& staging, const vk::UniqueBuffer* readback,
                           ImDrawData* overlay, bool readbackAfterOverlay, VkQueryPool timestamps);
// The readback buffer (after the submission completed) as RGBA8.
rtr::Image readCapture(const vk::UniqueBuffer& readback, VkExtent2D extent, VkFormat format, bool srgb);

} // namespace rtr::platform
