#include "platform/present_record.h"

#include "core/image_convert.h"
#include "vk/allocation.h"
#include "vk/barriers.h"
#include "vk/check.h"

#include <algorithm>
#include <backends/imgui_impl_vulkan.h>
#include <cstring>
#include <imgui.h>

namespace rtr::platform {
namespace {

bool bgra(VkFormat f) {
  return f == VK_FORMAT_B8G8R8A8_UNORM;
}

constexpr VkPipelineStageFlags2 kTransfer = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
constexpr VkPipelineStageFlags2 kColorOut = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkAccessFlags2 kColorRW =
    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;

} // namespace

Result<void> fillStaging(const vk::Context& ctx, const rtr::Image& frame, VkFormat format,
                         vk::UniqueBuffer& staging) {
  if (frame.empty()) return {};
  const VkDeviceSize size = VkDeviceSize(frame.width) * VkDeviceSize(frame.height) * 4;
  if (!staging || staging->size < size) {
    staging.reset();
    auto made =
        vk::makeBuffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, /*hostVisible=*/true, "present staging");
    if (!made) return made.error();
    staging = std::move(*made);
  }
  auto* out = static_cast<uint8_t*>(staging->mapped);
  const size_t n = size_t(size);
  const int r = bgra(format) ? 2 : 0, b = bgra(format) ? 0 : 2;
  for (size_t i = 0; i < n; i += 4) {
    if (frame.type == PixelType::U8) {
      out[i + r] = frame.u8[i];
      out[i + 1] = frame.u8[i + 1];
      out[i + b] = frame.u8[i + 2];
      out[i + 3] = frame.u8[i + 3];
    } else {
      out[i + r] = quantizeUnorm8(frame.f32[i]);
      out[i + 1] = quantizeUnorm8(frame.f32[i + 1]);
      out[i + b] = quantizeUnorm8(frame.f32[i + 2]);
      out[i + 3] = quantizeUnorm8(frame.f32[i + 3]);
    }
  }
  return {};
}

Result<void> ensureReadback(const vk::Context& ctx, VkExtent2D extent, vk::UniqueBuffer& readback) {
  const VkDeviceSize size = VkDeviceSize(extent.width) * extent.height * 4;
  if (readback && readback->size >= size) return {};
  readback.reset();
  auto made = vk::makeBuffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, /*hostVisible=*/true,
                             "screenshot readback");
  if (!made) return made.error();
  readback = std::move(*made);
  return {};
}

// The whole swapchain image (in TRANSFER_SRC_OPTIMAL) into `readback`, visible to the host after the wait.
static void copyToReadback(VkCommandBuffer cmd, const PresentTarget& t, const vk::UniqueBuffer& readback) {
  VkBufferImageCopy copy{};
  copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  copy.imageExtent = {t.extent.width, t.extent.height, 1};
  vkCmdCopyImageToBuffer(cmd, t.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback->buffer, 1, &copy);
  vk::hostReadBarrier(cmd);
}

Result<void> recordPresent(VkCommandBuffer cmd, const PresentTarget& t, const rtr::Image& frame,
                           const vk::UniqueBuffer& staging, const vk::UniqueBuffer* readback,
                           ImDrawData* overlay, bool readbackAfterOverlay, VkQueryPool timestamps) {
  const vk::UniqueBuffer* before = readbackAfterOverlay ? nullptr : readback;
  const vk::UniqueBuffer* after = readbackAfterOverlay ? readback : nullptr;
  VkCommandBufferBeginInfo bi = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  RTR_TRY(vk::allocTry(vkBeginCommandBuffer(cmd, &bi), "vkBeginCommandBuffer", "the present commands"));
  if (timestamps) {
    vkCmdResetQueryPool(cmd, timestamps, 0, 2);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, timestamps, 0);
  }
  // srcStage = the acquire semaphore's wait stage, so the layout transition follows the acquire.
  vk::imageBarrier(cmd, t.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kTransfer,
                   0, kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  const uint32_t w = std::min(uint32_t(std::max(frame.width, 0)), t.extent.width);
  const uint32_t h = std::min(uint32_t(std::max(frame.height, 0)), t.extent.height);
  const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  if (w < t.extent.width || h < t.extent.height) { // letterbox: black where the frame does not reach
    const VkClearColorValue black{{0.0f, 0.0f, 0.0f, 1.0f}};
    vkCmdClearColorImage(cmd, t.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &range);
    vk::imageBarrier(cmd, t.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  }
  if (w > 0 && h > 0) {
    VkBufferImageCopy copy{};
    copy.bufferRowLength = uint32_t(frame.width); // clipping: rows keep the frame's stride
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {w, h, 1};
    vkCmdCopyBufferToImage(cmd, staging->buffer, t.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
  }
  if (before) {
    vk::imageBarrier(cmd, t.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, kTransfer, VK_ACCESS_2_TRANSFER_READ_BIT);
    copyToReadback(cmd, t, *before);
    // Write-after-read on the image: the overlay must not draw before the copy has read it.
    vk::imageBarrier(cmd, t.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kTransfer, VK_ACCESS_2_TRANSFER_READ_BIT,
                     kColorOut, kColorRW);
  } else {
    vk::imageBarrier(cmd, t.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     kColorOut, kColorRW);
  }
  VkRenderPassBeginInfo rp = {VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  rp.renderPass = t.pass;
  rp.framebuffer = t.framebuffer;
  rp.renderArea = {{0, 0}, t.extent};
  vkCmdBeginRenderPass(cmd, &rp, VK_SUBPASS_CONTENTS_INLINE);
  if (overlay) ImGui_ImplVulkan_RenderDrawData(overlay, cmd);
  vkCmdEndRenderPass(cmd);
  if (after) { // what the window shows, overlay included (README pictures): out of PRESENT_SRC and back
    vk::imageBarrier(cmd, t.image, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     kColorOut, kColorRW, kTransfer, VK_ACCESS_2_TRANSFER_READ_BIT);
    copyToReadback(cmd, t, *after);
    vk::imageBarrier(cmd, t.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                     kTransfer, VK_ACCESS_2_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_2_NONE, 0);
  }
  if (timestamps) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, timestamps, 1);
  return vk::allocTry(vkEndCommandBuffer(cmd), "vkEndCommandBuffer", "the present commands");
}

rtr::Image readCapture(const vk::UniqueBuffer& readback, VkExtent2D extent, VkFormat format, bool srgb) {
  rtr::Image im = rtr::Image::makeU8(int(extent.width), int(extent.height), srgb);
  const auto* in = static_cast<const uint8_t*>(readback->mapped);
  const int r = bgra(format) ? 2 : 0, b = bgra(format) ? 0 : 2;
  for (size_t i = 0; i < im.u8.size(); i += 4) {
    im.u8[i] = in[i + r];
    im.u8[i + 1] = in[i + 1];
    im.u8[i + 2] = in[i + b];
    im.u8[i + 3] = in[i + 3];
  }
  return im;
}

} // namespace rtr::platform
