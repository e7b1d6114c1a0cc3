#include "vk/texture.h"

#include "vk/allocation.h"
#include "vk/barriers.h"
#include "vk/check.h"

#include <cstring>
#include <vector>

namespace rtr::vk {
namespace {

constexpr VkPipelineStageFlags2 kShaderStages = VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                                                VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                                                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkImageUsageFlags kUsage =
    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

std::string sizeText(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

// The optimal-tiling features a texture needs: sampling and copies in and out, and for the blit chain
// blits both ways with a linear filter.
VkFormatFeatureFlags requiredFeatures(bool gpuMips) {
  VkFormatFeatureFlags f = VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT |
                           VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
  if (gpuMips)
    f |= VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT |
         VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  return f;
}

std::string missingFeatures(VkFormatFeatureFlags have, VkFormatFeatureFlags want) {
  static const std::pair<VkFormatFeatureFlags, const char*> names[] = {
      {VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT, "SAMPLED_IMAGE"},
      {VK_FORMAT_FEATURE_TRANSFER_SRC_BIT, "TRANSFER_SRC"},
      {VK_FORMAT_FEATURE_TRANSFER_DST_BIT, "TRANSFER_DST"},
      {VK_FORMAT_FEATURE_BLIT_SRC_BIT, "BLIT_SRC"},
      {VK_FORMAT_FEATURE_BLIT_DST_BIT, "BLIT_DST"},
      {VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT, "SAMPLED_IMAGE_FILTER_LINEAR"}};
  std::string out;
  for (const auto& [bit, n] : names)
    if ((want & bit) && !(have & bit)) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

// Everything that can be wrong with the request, before any Vulkan object exists.
Result<void> validate(const Context& ctx, const TextureImage& im, bool gpuMips, const std::string& prefix) {
  const VkPhysicalDeviceLimits& lim = ctx.properties().limits;
  if (im.width <= 0 || im.height <= 0) return makeError(prefix + "has size " + sizeText(im.width, im.height));
  if (im.layers < 1) return makeError(prefix + "has " + std::to_string(im.layers) + " layers");
  if (im.cube && im.layers != 6)
    return makeError(prefix + "a cube map needs 6 layers, not " + std::to_string(im.layers));
  if (im.cube && im.width != im.height)
    return makeError(prefix + "cube map faces must be square, not " + sizeText(im.width, im.height));
  const uint32_t maxDim = im.cube ? lim.maxImageDimensionCube : lim.maxImageDimension2D;
  if (uint32_t(im.width) > maxDim || uint32_t(im.height) > maxDim)
    return makeError(prefix + sizeText(im.width, im.height) + " exceeds the device's " +
                     (im.cube ? "maxImageDimensionCube " : "maxImageDimension2D ") + std::to_string(maxDim));
  if (uint32_t(im.layers) > lim.maxImageArrayLayers)
    return makeError(prefix + std::to_string(im.layers) + " layers exceed the device's maxImageArrayLayers " +
                     std::to_string(lim.maxImageArrayLayers));
  const VkFormat format = vkFormat(im.format);
  if (format == VK_FORMAT_UNDEFINED) return makeError(prefix + "unknown texel format");

  const int full = mipLevelCount(im.width, im.height);
  if (im.levels.empty()) return makeError(prefix + "has no levels");
  if (int(im.levels.size()) > full)
    return makeError(prefix + "has " + std::to_string(im.levels.size()) + " levels; a " +
                     sizeText(im.width, im.height) + " image has at most " + std::to_string(full));
  const size_t uploaded = gpuMips ? 1 : im.levels.size();
  for (size_t i = 0; i < uploaded; ++i) {
    const MipLevel& l = im.levels[i];
    const int w = mipSize(im.width, int(i)), h = mipSize(im.height, int(i));
    if (l.width != w || l.height != h)
      return makeError(prefix + "level " + std::to_string(i) + " is " + sizeText(l.width, l.height) +
                       "; level " + std::to_string(i) + " of " + sizeText(im.width, im.height) + " is " +
                       sizeText(w, h));
    const size_t want = size_t(w) * size_t(h) * size_t(im.layers) * size_t(texelBytes(im.format));
    if (l.bytes.size() != want)
      return makeError(prefix + "level " + std::to_string(i) + " holds " + std::to_string(l.bytes.size()) +
                       " bytes, expected " + std::to_string(want));
  }

  VkFormatProperties fp;
  vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), format, &fp);
  const std::string missing = missingFeatures(fp.optimalTilingFeatures, requiredFeatures(gpuMips));
  if (!missing.empty())
    return makeError(prefix + vkFormatName(format) + " lacks the optimal-tiling feature(s) " + missing +
                     (gpuMips ? " (GPU mipmaps blit with a linear filter)" : ""));
  VkImageFormatProperties ifp;
  VkResult r = vkGetPhysicalDeviceImageFormatProperties(
      ctx.physicalDevice(), format, VK_IMAGE_TYPE_2D, VK_IMAGE_TILING_OPTIMAL, kUsage,
      im.cube ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0, &ifp);
  if (r == VK_ERROR_FORMAT_NOT_SUPPORTED)
    return makeError(prefix + vkFormatName(format) + " is not supported for sampled " +
                     (im.cube ? "cube maps" : "images"));
  RTR_TRY(vkTry(r, "vkGetPhysicalDeviceImageFormatProperties"));
  const uint32_t levels = gpuMips ? uint32_t(full) : uint32_t(im.levels.size());
  if (uint32_t(im.width) > ifp.maxExtent.width || uint32_t(im.height) > ifp.maxExtent.height ||
      levels > ifp.maxMipLevels || uint32_t(im.layers) > ifp.maxArrayLayers)
    return makeError(
        prefix + sizeText(im.width, im.height) + " with " + std::to_string(levels) + " levels and " +
        std::to_string(im.layers) + " layers exceeds what the device allows for " + vkFormatName(format) +
        " (" + std::to_string(ifp.maxExtent.width) + "x" + std::to_string(ifp.maxExtent.height) + ", " +
        std::to_string(ifp.maxMipLevels) + " levels, " + std::to_string(ifp.maxArrayLayers) + " layers)");
  return {};
}

Result<UniqueImage> makeTextureImage(const Context& ctx, const TextureImage& im, uint32_t levels,
                                     const std::string& name) {
  ImageInfo info;
  info.format = vkFormat(im.format);
  info.extent = {uint32_t(im.width), uint32_t(im.height)};
  info.usage = kUsage;
  info.mipLevels = levels;
  info.arrayLayers = uint32_t(im.layers);
  info.flags = im.cube ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0;
  info.viewType = im.cube         ? VK_IMAGE_VIEW_TYPE_CUBE
                  : im.layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY
                                  : VK_IMAGE_VIEW_TYPE_2D;
  return makeImage(ctx, info, name);
}

struct Transition {
  uint32_t baseLevel, levelCount;
  VkImageLayout from, to;
  VkPipelineStageFlags2 srcStage;
  VkAccessFlags2 srcAccess;
  VkPipelineStageFlags2 dstStage;
  VkAccessFlags2 dstAccess;
};

void transition(VkCommandBuffer cmd, VkImage image, uint32_t layers, const Transition& t) {
  imageBarrier(cmd, image, t.from, t.to, t.srcStage, t.srcAccess, t.dstStage, t.dstAccess,
               {VK_IMAGE_ASPECT_COLOR_BIT, t.baseLevel, t.levelCount, 0, layers});
}

// One primary command buffer, submitted with a fence and waited on.
template <class F>
Result<void> recordAndWait(const Context& ctx, const std::string& name, F&& record) {
  auto cmd = makeCommandBuffer(ctx, name + " commands");
  if (!cmd) return cmd.error();
  auto fence = makeFence(ctx, name + " fence");
  if (!fence) return fence.error();
  VkCommandBufferBeginInfo bi = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  RTR_TRY(allocTry(vkBeginCommandBuffer(cmd->get(), &bi), "vkBeginCommandBuffer", name));
  record(cmd->get());
  RTR_TRY(allocTry(vkEndCommandBuffer(cmd->get()), "vkEndCommandBuffer", name));
  return submitAndWait(ctx, cmd->get(), fence->get(), name);
}

// Buffer regions of `levels` levels, each holding all layers (layer-major, tightly packed: TextureImage's
// layout and Vulkan's for bufferRowLength = bufferImageHeight = 0).
std::vector<VkBufferImageCopy> levelRegions(const TextureImage& im, uint32_t levels, VkDeviceSize& total) {
  std::vector<VkBufferImageCopy> regions;
  total = 0;
  for (uint32_t i = 0; i < levels; ++i) {
    const uint32_t w = uint32_t(mipSize(im.width, int(i))), h = uint32_t(mipSize(im.height, int(i)));
    VkBufferImageCopy r{};
    r.bufferOffset = total;
    r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, i, 0, uint32_t(im.layers)};
    r.imageExtent = {w, h, 1};
    regions.push_back(r);
    total += VkDeviceSize(w) * h * uint32_t(im.layers) * uint32_t(texelBytes(im.format));
  }
  return regions;
}

// Levels 1..levels-1 from the one above, all layers at once. On entry every level is TRANSFER_DST with
// level 0 written by a copy; on exit every level is SHADER_READ_ONLY.
void recordBlitChain(VkCommandBuffer cmd, const Texture& t) {
  const uint32_t n = t.levels(), layers = t.layers();
  for (uint32_t i = 1; i < n; ++i) {
    transition(cmd, t.image(), layers,
               {i - 1, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                i == 1 ? VK_PIPELINE_STAGE_2_COPY_BIT : VK_PIPELINE_STAGE_2_BLIT_BIT,
                VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
    VkImageBlit blit{};
    blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, i - 1, 0, layers};
    blit.srcOffsets[1] = {mipSize(int(t.width()), int(i - 1)), mipSize(int(t.height()), int(i - 1)), 1};
    blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, i, 0, layers};
    blit.dstOffsets[1] = {mipSize(int(t.width()), int(i)), mipSize(int(t.height()), int(i)), 1};
    vkCmdBlitImage(cmd, t.image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, t.image(),
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
  }
  if (n > 1)
    transition(cmd, t.image(), layers,
               {0, n - 1, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_NONE, kShaderStages,
                VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
  transition(cmd, t.image(), layers,
             {n - 1, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
              n > 1 ? VK_PIPELINE_STAGE_2_BLIT_BIT : VK_PIPELINE_STAGE_2_COPY_BIT,
              VK_ACCESS_2_TRANSFER_WRITE_BIT, kShaderStages, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
}

} // namespace

VkFormat vkFormat(TexelFormat format) {
  switch (format) {
  case TexelFormat::RGBA8_SRGB:
    return VK_FORMAT_R8G8B8A8_SRGB;
  case TexelFormat::RGBA8_UNORM:
    return VK_FORMAT_R8G8B8A8_UNORM;
  case TexelFormat::RGBA16_SFLOAT:
    return VK_FORMAT_R16G16B16A16_SFLOAT;
  case TexelFormat::RGBA32_SFLOAT:
    return VK_FORMAT_R32G32B32A32_SFLOAT;
  }
  return VK_FORMAT_UNDEFINED;
}

Result<Texture> uploadTexture(const Context& ctx, const TextureImage& image,
                              const TextureUploadOptions& options) {
  const std::string name = options.name.empty() ? "texture" : options.name;
  RTR_TRY(validate(ctx, image, options.gpuMips, "texture '" + name + "': "));
  const uint32_t levels =
      options.gpuMips ? uint32_t(mipLevelCount(image.width, image.height)) : uint32_t(image.levels.size());

  Texture t;
  auto created = makeTextureImage(ctx, image, levels, name);
  if (!created) return created.error();
  t.image_ = std::move(*created);
  t.texelFormat_ = image.format;
  t.levels_ = levels;
  t.layers_ = uint32_t(image.layers);
  t.cube_ = image.cube;
  t.name_ = name;
  VkFormatProperties fp;
  vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), t.format(), &fp);
  t.linearFilterable_ = (fp.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT) != 0;

  const uint32_t uploaded = options.gpuMips ? 1 : levels;
  VkDeviceSize total = 0;
  const std::vector<VkBufferImageCopy> regions = levelRegions(image, uploaded, total);
  auto staging = makeBuffer(ctx, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true, name + " staging");
  if (!staging) return staging.error();
  for (uint32_t i = 0; i < uploaded; ++i)
    std::memcpy(static_cast<uint8_t*>((*staging)->mapped) + regions[i].bufferOffset,
                image.levels[i].bytes.data(), image.levels[i].bytes.size());

  RTR_TRY(recordAndWait(ctx, name + " upload", [&](VkCommandBuffer cmd) {
    // Host writes to the staging buffer are visible to the device through the submission itself.
    transition(cmd, t.image(), t.layers(),
               {0, levels, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
    vkCmdCopyBufferToImage(cmd, (*staging)->buffer, t.image(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           uint32_t(regions.size()), regions.data());
    if (options.gpuMips)
      recordBlitChain(cmd, t);
    else
      transition(cmd, t.image(), t.layers(),
                 {0, levels, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                  VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, kShaderStages,
                  VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
  }));
  return t;
}

Result<TextureImage> readbackTexture(const Context& ctx, const Texture& texture) {
  if (texture.levels() == 0)
    return makeError("readbackTexture: the texture is empty (moved from or default)");
  TextureImage out;
  out.width = int(texture.width());
  out.height = int(texture.height());
  out.format = texture.texelFormat();
  out.layers = int(texture.layers());
  out.cube = texture.cube();
  VkDeviceSize total = 0;
  const std::vector<VkBufferImageCopy> regions = levelRegions(out, texture.levels(), total);
  auto buffer = makeBuffer(ctx, total, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true, texture.name() + " readback");
  if (!buffer) return buffer.error();

  RTR_TRY(recordAndWait(ctx, texture.name() + " readback", [&](VkCommandBuffer cmd) {
    // Earlier work on the texture only read it (shader stages) after the upload's final transition.
    transition(cmd, texture.image(), texture.layers(),
               {0, texture.levels(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kShaderStages, VK_ACCESS_2_NONE,
                VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
    vkCmdCopyImageToBuffer(cmd, texture.image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, (*buffer)->buffer,
                           uint32_t(regions.size()), regions.data());
    transition(cmd, texture.image(), texture.layers(),
               {0, texture.levels(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
                kShaderStages, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    VkBufferMemoryBarrier2 bb = {VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    bb.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    bb.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    bb.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    bb.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    bb.srcQueueFamilyIndex = bb.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    bb.buffer = (*buffer)->buffer;
    bb.size = VK_WHOLE_SIZE;
    VkDependencyInfo dep = {VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.bufferMemoryBarrierCount = 1;
    dep.pBufferMemoryBarriers = &bb;
    vkCmdPipelineBarrier2(cmd, &dep);
  }));

  const auto* bytes = static_cast<const uint8_t*>((*buffer)->mapped);
  for (uint32_t i = 0; i < texture.levels(); ++i) {
    MipLevel l;
    l.width = int(regions[i].imageExtent.width);
    l.height = int(regions[i].imageExtent.height);
    const VkDeviceSize end = i + 1 < regions.size() ? regions[i + 1].bufferOffset : total;
    l.bytes.assign(bytes + regions[i].bufferOffset, bytes + end);
    out.levels.push_back(std::move(l));
  }
  return out;
}

} // namespace rtr::vk
