#include "vk/resources.h"

#include "vk/barriers.h"
#include "vk/check.h"

#include <cstring>
#include <vector>

namespace rtr::vk {
namespace {

VkDeviceMemory allocate(const Context& ctx, const VkMemoryRequirements& req, bool hostVisible) {
  VkMemoryPropertyFlags want =
      hostVisible ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                  : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  uint32_t type = ctx.findMemoryType(req.memoryTypeBits, want, hostVisible ? want : 0);
  if (type == UINT32_MAX) fatalVkError("findMemoryType", VK_ERROR_OUT_OF_DEVICE_MEMORY, __FILE__, __LINE__);
  VkMemoryAllocateInfo ai = {VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = type;
  VkDeviceMemory mem = VK_NULL_HANDLE;
  RTR_VK_CHECK(vkAllocateMemory(ctx.device(), &ai, nullptr, &mem));
  return mem;
}

} // namespace

Buffer createBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible,
                    const std::string& name) {
  Buffer b;
  b.size = size;
  VkBufferCreateInfo ci = {VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  ci.size = size;
  ci.usage = usage;
  ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  RTR_VK_CHECK(vkCreateBuffer(ctx.device(), &ci, nullptr, &b.buffer));
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(ctx.device(), b.buffer, &req);
  b.memory = allocate(ctx, req, hostVisible);
  RTR_VK_CHECK(vkBindBufferMemory(ctx.device(), b.buffer, b.memory, 0));
  if (hostVisible) RTR_VK_CHECK(vkMapMemory(ctx.device(), b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
  ctx.name(VK_OBJECT_TYPE_BUFFER, b.buffer, name);
  ctx.name(VK_OBJECT_TYPE_DEVICE_MEMORY, b.memory, name + " memory");
  return b;
}

void destroyBuffer(const Context& ctx, Buffer& b) {
  if (b.buffer) vkDestroyBuffer(ctx.device(), b.buffer, nullptr);
  if (b.memory) vkFreeMemory(ctx.device(), b.memory, nullptr); // unmaps implicitly
  b = Buffer{};
}

UniqueBuffer makeDeviceBuffer(const Context& ctx, const void* data, VkDeviceSize size,
                              VkBufferUsageFlags usage, const std::string& name) {
  UniqueBuffer staging = makeBuffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true, name + " staging");
  std::memcpy(staging->mapped, data, size_t(size));
  UniqueBuffer dst = makeBuffer(ctx, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false, name);
  ctx.submitNow([&](VkCommandBuffer cmd) {
    VkBufferCopy region = {0, 0, size};
    vkCmdCopyBuffer(cmd, staging->buffer, dst->buffer, 1, &region);
    // Make the copy visible to every later read; the queue wait orders the submission itself.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT);
  });
  return dst;
}

Image createImage(const Context& ctx, const ImageInfo& info, const std::string& name) {
  Image im;
  im.format = info.format;
  im.extent = info.extent;
  im.samples = info.samples;
  im.aspect = info.aspect;
  VkImageCreateInfo ci = {VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ci.imageType = VK_IMAGE_TYPE_2D;
  ci.format = info.format;
  ci.extent = {info.extent.width, info.extent.height, 1};
  ci.mipLevels = 1;
  ci.arrayLayers = 1;
  ci.samples = info.samples;
  ci.tiling = VK_IMAGE_TILING_OPTIMAL;
  ci.usage = info.usage;
  ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  RTR_VK_CHECK(vkCreateImage(ctx.device(), &ci, nullptr, &im.image));
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(ctx.device(), im.image, &req);
  im.memory = allocate(ctx, req, false);
  RTR_VK_CHECK(vkBindImageMemory(ctx.device(), im.image, im.memory, 0));
  VkImageViewCreateInfo vi = {VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vi.image = im.image;
  vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
  vi.format = info.format;
  vi.subresourceRange = {info.aspect, 0, 1, 0, 1};
  RTR_VK_CHECK(vkCreateImageView(ctx.device(), &vi, nullptr, &im.view));
  ctx.name(VK_OBJECT_TYPE_IMAGE, im.image, name);
  ctx.name(VK_OBJECT_TYPE_IMAGE_VIEW, im.view, name + " view");
  ctx.name(VK_OBJECT_TYPE_DEVICE_MEMORY, im.memory, name + " memory");
  return im;
}

void destroyImage(const Context& ctx, Image& im) {
  if (im.view) vkDestroyImageView(ctx.device(), im.view, nullptr);
  if (im.image) vkDestroyImage(ctx.device(), im.image, nullptr);
  if (im.memory) vkFreeMemory(ctx.device(), im.memory, nullptr);
  im = Image{};
}

void destroyHandle(const Context& ctx, VkPipeline& h) {
  if (h) vkDestroyPipeline(ctx.device(), h, nullptr);
  h = VK_NULL_HANDLE;
}
void destroyHandle(const Context& ctx, VkPipelineLayout& h) {
  if (h) vkDestroyPipelineLayout(ctx.device(), h, nullptr);
  h = VK_NULL_HANDLE;
}
void destroyHandle(const Context& ctx, VkDescriptorSetLayout& h) {
  if (h) vkDestroyDescriptorSetLayout(ctx.device(), h, nullptr);
  h = VK_NULL_HANDLE;
}
void destroyHandle(const Context& ctx, VkDescriptorPool& h) {
  if (h) vkDestroyDescriptorPool(ctx.device(), h, nullptr);
  h = VK_NULL_HANDLE;
}
void destroyHandle(const Context& ctx, VkShaderModule& h) {
  if (h) vkDestroyShaderModule(ctx.device(), h, nullptr);
  h = VK_NULL_HANDLE;
}
void destroyHandle(const Context& ctx, VkFence& h) {
  if (h) vkDestroyFence(ctx.device(), h, nullptr);
  h = VK_NULL_HANDLE;
}
void destroyHandle(const Context& ctx, VkCommandBuffer& h) {
  if (h) vkFreeCommandBuffers(ctx.device(), ctx.commandPool(), 1, &h);
  h = VK_NULL_HANDLE;
}

void destroyHandle(const Context& ctx, VkSemaphore& h) {
  if (h) vkDestroySemaphore(ctx.device(), h, nullptr);
  h = VK_NULL_HANDLE;
}
void destroyHandle(const Context& ctx, VkQueryPool& h) {
  if (h) vkDestroyQueryPool(ctx.device(), h, nullptr);
  h = VK_NULL_HANDLE;
}

UniqueSemaphore makeSemaphore(const Context& ctx, const std::string& name) {
  VkSemaphoreCreateInfo ci = {VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore s = VK_NULL_HANDLE;
  RTR_VK_CHECK(vkCreateSemaphore(ctx.device(), &ci, nullptr, &s));
  ctx.name(VK_OBJECT_TYPE_SEMAPHORE, s, name);
  return UniqueSemaphore(ctx, s);
}

UniqueQueryPool makeTimestampPool(const Context& ctx, uint32_t count, const std::string& name,
                                  uint32_t& validBits) {
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(ctx.physicalDevice(), &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(ctx.physicalDevice(), &n, families.data());
  validBits = ctx.queueFamily() < n ? families[ctx.queueFamily()].timestampValidBits : 0;
  if (validBits == 0) return {};
  VkQueryPoolCreateInfo ci = {VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  ci.queryType = VK_QUERY_TYPE_TIMESTAMP;
  ci.queryCount = count;
  VkQueryPool pool = VK_NULL_HANDLE;
  RTR_VK_CHECK(vkCreateQueryPool(ctx.device(), &ci, nullptr, &pool));
  ctx.name(VK_OBJECT_TYPE_QUERY_POOL, pool, name);
  return UniqueQueryPool(ctx, pool);
}

UniqueFence makeFence(const Context& ctx, const std::string& name) {
  VkFenceCreateInfo ci = {VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence f = VK_NULL_HANDLE;
  RTR_VK_CHECK(vkCreateFence(ctx.device(), &ci, nullptr, &f));
  ctx.name(VK_OBJECT_TYPE_FENCE, f, name);
  return UniqueFence(ctx, f);
}

UniqueCommandBuffer makeCommandBuffer(const Context& ctx, const std::string& name) {
  VkCommandBufferAllocateInfo ai = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = ctx.commandPool();
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  RTR_VK_CHECK(vkAllocateCommandBuffers(ctx.device(), &ai, &cmd));
  ctx.name(VK_OBJECT_TYPE_COMMAND_BUFFER, cmd, name);
  return UniqueCommandBuffer(ctx, cmd);
}

} // namespace rtr::vk
