#include "vk/offscreen.h"

#include "vk/barriers.h"
#include "vk/check.h"
#include "vk/pipeline_tables.h"

#include <cstring>
#include <glm/gtc/packing.hpp>

namespace rtr::vk {
namespace {

bool formatSupports(const Context& ctx, VkFormat format, VkImageUsageFlags usage, int samples) {
  VkImageFormatProperties props{};
  VkResult r = vkGetPhysicalDeviceImageFormatProperties(ctx.physicalDevice(), format, VK_IMAGE_TYPE_2D,
                                                        VK_IMAGE_TILING_OPTIMAL, usage, 0, &props);
  return r == VK_SUCCESS && (props.sampleCounts & VkSampleCountFlags(samples));
}

constexpr VkPipelineStageFlags2 kColorStages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkPipelineStageFlags2 kDepthStages =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;

// One level, one layer of `aspect`.
VkImageSubresourceRange aspectRange(VkImageAspectFlags aspect) {
  return {aspect, 0, 1, 0, 1};
}

} // namespace

Result<OffscreenTarget> OffscreenTarget::create(const Context& ctx, const OffscreenInfo& info) {
  const uint32_t maxDim = ctx.properties().limits.maxImageDimension2D;
  if (info.width == 0 || info.height == 0 || info.width > maxDim || info.height > maxDim)
    return makeError("image size " + std::to_string(info.width) + "x" + std::to_string(info.height) +
                     " is out of range: width and height must be 1.." + std::to_string(maxDim) +
                     " on this device");
  bool countOffered = false;
  std::string offered;
  for (int s : ctx.framebufferSampleCounts()) {
    countOffered |= s == info.samples;
    offered += (offered.empty() ? "" : ", ") + std::to_string(s);
  }
  if (!countOffered)
    return makeError(std::to_string(info.samples) +
                     " samples per pixel are not offered by this device (offered: " + offered + ")");
  const VkFormat colorFormat = toVk(kColorFormat, info.color);
  const VkSampleCountFlagBits samples = VkSampleCountFlagBits(info.samples);
  VkImageUsageFlags colorUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  if (info.samples == 1) colorUsage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  if (!formatSupports(ctx, colorFormat, colorUsage, info.samples))
    return makeError(std::string("colour format '") + gfx::name(info.color) + "' with " +
                     std::to_string(info.samples) +
                     " samples is not supported as a render target on this device");

  OffscreenTarget t;
  t.ctx_ = &ctx;
  t.info_ = info;
  const VkExtent2D extent{info.width, info.height};
  // The names are what an out-of-memory error names ("colour target 16384x16384 4x R8G8B8A8_SRGB needs
  // 4.0 GiB ...").
  auto color =
      makeImage(ctx, {colorFormat, extent, samples, colorUsage, VK_IMAGE_ASPECT_COLOR_BIT}, "colour target");
  if (!color) return color.error();
  t.color_ = std::move(*color);
  if (info.samples > 1) {
    auto resolve = makeImage(ctx,
                             {colorFormat, extent, VK_SAMPLE_COUNT_1_BIT,
                              VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                              VK_IMAGE_ASPECT_COLOR_BIT},
                             "resolve target");
    if (!resolve) return resolve.error();
    t.resolve_ = std::move(*resolve);
  }
  if (info.depth != gfx::DepthFormat::None) {
    const VkFormat depthFormat = toVk(kDepthFormat, info.depth);
    if (!formatSupports(ctx, depthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, info.samples))
      return makeError(std::string("depth format '") + gfx::name(info.depth) +
                       "' is not supported on this device");
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
    if (info.depth == gfx::DepthFormat::D32_SFLOAT_S8_UINT) aspect |= VK_IMAGE_ASPECT_STENCIL_BIT;
    auto depth =
        makeImage(ctx, {depthFormat, extent, samples, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, aspect},
                  "depth target");
    if (!depth) return depth.error();
    t.depth_ = std::move(*depth);
  }
  const size_t texel = info.color == gfx::ColorFormat::RGBA16_SFLOAT ? 8 : 4;
  auto readback = makeBuffer(ctx, VkDeviceSize(info.width) * info.height * texel,
                             VK_BUFFER_USAGE_TRANSFER_DST_BIT, true, "readback buffer");
  if (!readback) return readback.error();
  t.readback_ = std::move(*readback);
  return t;
}

void OffscreenTarget::begin(VkCommandBuffer cmd, const glm::vec4& clearColor, float clearDepth) const {
  // Every frame starts from UNDEFINED (contents discarded). The source scope covers the previous frame's
  // attachment writes and readback copy, so repeated submissions of one command buffer are ordered.
  const VkPipelineStageFlags2 prevColor = kColorStages | VK_PIPELINE_STAGE_2_COPY_BIT;
  imageBarrier(cmd, color_->image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
               prevColor, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kColorStages,
               VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
               aspectRange(VK_IMAGE_ASPECT_COLOR_BIT));
  if (resolve_)
    imageBarrier(cmd, resolve_->image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 prevColor, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kColorStages,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  if (depth_)
    imageBarrier(
        cmd, depth_->image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
        kDepthStages, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kDepthStages,
        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
        aspectRange(depth_->aspect));

  VkRenderingAttachmentInfo color = {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = color_->view;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = resolve_ ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = {{clearColor.r, clearColor.g, clearColor.b, clearColor.a}};
  if (resolve_) {
    color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT; // the box filter over the pixel's samples (note §5.6.2)
    color.resolveImageView = resolve_->view;
    color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  }
  VkRenderingAttachmentInfo depth = {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  if (depth_) {
    depth.imageView = depth_->view;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil = {clearDepth, 0};
  }
  VkRenderingInfo ri = {VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, {info_.width, info_.height}};
  ri.layerCount = 1;
  ri.colorAttachmentCount = 1;
  ri.pColorAttachments = &color;
  ri.pDepthAttachment = depth_ ? &depth : nullptr;
  ri.pStencilAttachment = depth_ && info_.depth == gfx::DepthFormat::D32_SFLOAT_S8_UINT ? &depth : nullptr;
  vkCmdBeginRendering(cmd, &ri);

  VkViewport viewport = {0.0f, 0.0f, float(info_.width), float(info_.height), 0.0f, 1.0f};
  VkRect2D scissor = {{0, 0}, {info_.width, info_.height}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void OffscreenTarget::end(VkCommandBuffer cmd) const {
  vkCmdEndRendering(cmd);
}

void OffscreenTarget::recordReadback(VkCommandBuffer cmd) const {
  const Image& src = resolve_ ? resolve_.get() : color_.get();
  imageBarrier(cmd, src.image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
               kColorStages, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
               VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {info_.width, info_.height, 1};
  vkCmdCopyImageToBuffer(cmd, src.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_->buffer, 1, &region);
  VkBufferMemoryBarrier2 bb = {VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
  bb.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  bb.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  bb.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  bb.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  bb.srcQueueFamilyIndex = bb.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  bb.buffer = readback_->buffer;
  bb.size = VK_WHOLE_SIZE;
  VkDependencyInfo dep = {VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.bufferMemoryBarrierCount = 1;
  dep.pBufferMemoryBarriers = &bb;
  vkCmdPipelineBarrier2(cmd, &dep);
}

rtr::Image OffscreenTarget::readback() const {
  const int w = int(info_.width), h = int(info_.height);
  if (info_.color == gfx::ColorFormat::RGBA16_SFLOAT) {
    rtr::Image im = rtr::Image::makeF32(w, h);
    const auto* halves = static_cast<const uint16_t*>(readback_->mapped);
    for (size_t i = 0; i < im.f32.size(); ++i) im.f32[i] = glm::unpackHalf1x16(halves[i]);
    return im;
  }
  rtr::Image im = rtr::Image::makeU8(w, h, info_.color == gfx::ColorFormat::RGBA8_SRGB);
  std::memcpy(im.u8.data(), readback_->mapped, im.u8.size());
  return im;
}

} // namespace rtr::vk
