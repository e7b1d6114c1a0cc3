#include "vk/resources.h"

#include "vk/allocation.h"
#include "vk/barriers.h"
#include "vk/check.h"

#include <cstring>
#include <vector>

namespace rtr::vk {
namespace {

// One VkDeviceMemory for `req`, bound by the caller. `what` names the object and its size for errors. A
// size over maxMemoryAllocationSize or over the whole heap is refused before Vulkan is asked: drivers
// may accept it and fail later (lavapipe fails the bind), or take the machine's memory.
Result<VkDeviceMemory> allocate(const Context& ctx, const VkMemoryRequirements& req, bool hostVisible,
                                const std::string& what) {
  VkMemoryPropertyFlags want =
      hostVisible ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                  : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  const uint32_t type = ctx.findMemoryType(req.memoryTypeBits, want, hostVisible ? want : 0);
  if (type == UINT32_MAX)
    return makeFailure(what + ": no " + (hostVisible ? "host-visible coherent" : "device") +
                       " memory type fits (vkGetMemoryRequirements)");
  const std::string asked = what + " needs " + byteSize(req.size);
  const VkDeviceSize maxSize = ctx.maxMemoryAllocationSize();
  if (maxSize > 0 && req.size > maxSize)
    return makeFailure("out of device memory: " + asked + ", over the device's maxMemoryAllocationSize of " +
                       byteSize(maxSize));
  if (req.size > ctx.heapSize(type))
    return makeFailure("out of device memory: " + asked + ", more than its whole memory heap (" +
                       byteSize(ctx.heapSize(type)) + ")");
  VkMemoryAllocateInfo ai = {VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = type;
  VkDeviceMemory mem = VK_NULL_HANDLE;
  RTR_TRY(
      vkAlloc("vkAllocateMemory", asked, [&] { return vkAllocateMemory(ctx.device(), &ai, nullptr, &mem); }));
  return mem;
}

std::string imageWhat(const ImageInfo& info, const std::string& name) {
  std::string s = name + " " + std::to_string(info.extent.width) + "x" + std::to_string(info.extent.height);
  if (info.arrayLayers > 1) s += "x" + std::to_string(info.arrayLayers) + " layers";
  if (info.mipLevels > 1) s += " " + std::to_string(info.mipLevels) + " levels";
  if (info.samples > 1) s += " " + std::to_string(int(info.samples)) + "x";
  std::string format = vkFormatName(info.format);
  if (format.starts_with("VK_FORMAT_")) format = format.substr(10);
  return s + " " + format;
}

} // namespace

std::string vkFormatName(VkFormat format) {
  switch (format) {
#define RTR_CASE(x)                                                                                          \
  case x:                                                                                                    \
    return #x;
    RTR_CASE(VK_FORMAT_R8G8B8A8_SRGB)
    RTR_CASE(VK_FORMAT_R8G8B8A8_UNORM)
    RTR_CASE(VK_FORMAT_B8G8R8A8_SRGB)
    RTR_CASE(VK_FORMAT_B8G8R8A8_UNORM)
    RTR_CASE(VK_FORMAT_R16G16B16A16_SFLOAT)
    RTR_CASE(VK_FORMAT_R32G32B32A32_SFLOAT)
    RTR_CASE(VK_FORMAT_D32_SFLOAT)
    RTR_CASE(VK_FORMAT_D32_SFLOAT_S8_UINT)
#undef RTR_CASE
  default:
    return "VkFormat(" + std::to_string(int(format)) + ")";
  }
}

Result<Buffer> createBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible,
                            const std::string& name) {
  Buffer b;
  b.size = size;
  VkBufferCreateInfo ci = {VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  ci.size = size;
  ci.usage = usage;
  ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  const std::string what = name + " (" + byteSize(size) + ")";
  auto fail = [&](const Error& e) -> Result<Buffer> {
    destroyBuffer(ctx, b);
    return e;
  };
  if (auto r = vkAlloc("vkCreateBuffer", what,
                       [&] { return vkCreateBuffer(ctx.device(), &ci, nullptr, &b.buffer); });
      !r)
    return fail(r.error());
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(ctx.device(), b.buffer, &req);
  auto memory = allocate(ctx, req, hostVisible, name);
  if (!memory) return fail(memory.error());
  b.memory = *memory;
  if (auto r = vkAlloc("vkBindBufferMemory", what,
                       [&] { return vkBindBufferMemory(ctx.device(), b.buffer, b.memory, 0); });
      !r)
    return fail(r.error());
  if (hostVisible)
    if (auto r = vkAlloc("vkMapMemory", what,
                         [&] { return vkMapMemory(ctx.device(), b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped); });
        !r)
      return fail(r.error());
  ctx.name(VK_OBJECT_TYPE_BUFFER, b.buffer, name);
  ctx.name(VK_OBJECT_TYPE_DEVICE_MEMORY, b.memory, name + " memory");
  return b;
}

void destroyBuffer(const Context& ctx, Buffer& b) {
  if (b.buffer) vkDestroyBuffer(ctx.device(), b.buffer, nullptr);
  if (b.memory) vkFreeMemory(ctx.device(), b.memory, nullptr); // unmaps implicitly
  b = Buffer{};
}

Result<UniqueBuffer> makeBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                                bool hostVisible, const std::string& name) {
  auto b = createBuffer(ctx, size, usage, hostVisible, name);
  if (!b) return b.error();
  return UniqueBuffer(ctx, *b);
}

Result<UniqueBuffer> makeDeviceBuffer(const Context& ctx, const void* data, VkDeviceSize size,
                                      VkBufferUsageFlags usage, const std::string& name) {
  auto staging = makeBuffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true, name + " staging");
  if (!staging) return staging.error();
  std::memcpy((*staging)->mapped, data, size_t(size));
  auto dst = makeBuffer(ctx, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false, name);
  if (!dst) return dst.error();
  RTR_TRY(ctx.submitNow([&](VkCommandBuffer cmd) {
    VkBufferCopy region = {0, 0, size};
    vkCmdCopyBuffer(cmd, (*staging)->buffer, (*dst)->buffer, 1, &region);
    // Make the copy visible to every later read; the queue wait orders the submission itself.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT);
  }));
  return dst;
}

Result<Image> createImage(const Context& ctx, const ImageInfo& info, const std::string& name) {
  Image im;
  im.format = info.format;
  im.extent = info.extent;
  im.samples = info.samples;
  im.aspect = info.aspect;
  VkImageCreateInfo ci = {VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ci.flags = info.flags;
  ci.imageType = VK_IMAGE_TYPE_2D;
  ci.format = info.format;
  ci.extent = {info.extent.width, info.extent.height, 1};
  ci.mipLevels = info.mipLevels;
  ci.arrayLayers = info.arrayLayers;
  ci.samples = info.samples;
  ci.tiling = VK_IMAGE_TILING_OPTIMAL;
  ci.usage = info.usage;
  ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  const std::string what = imageWhat(info, name);
  auto fail = [&](const Error& e) -> Result<Image> {
    destroyImage(ctx, im);
    return e;
  };
  if (auto r = vkAlloc("vkCreateImage", what,
                       [&] { return vkCreateImage(ctx.device(), &ci, nullptr, &im.image); });
      !r)
    return fail(r.error());
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(ctx.device(), im.image, &req);
  auto memory = allocate(ctx, req, false, what);
  if (!memory) return fail(memory.error());
  im.memory = *memory;
  const std::string asked = what + " needs " + byteSize(req.size);
  if (auto r = vkAlloc("vkBindImageMemory", asked,
                       [&] { return vkBindImageMemory(ctx.device(), im.image, im.memory, 0); });
      !r)
    return fail(r.error());
  VkImageViewCreateInfo vi = {VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vi.image = im.image;
  vi.viewType = info.viewType;
  vi.format = info.format;
  vi.subresourceRange = {info.aspect, 0, info.mipLevels, 0, info.arrayLayers};
  if (auto r = vkAlloc("vkCreateImageView", what + " view",
                       [&] { return vkCreateImageView(ctx.device(), &vi, nullptr, &im.view); });
      !r)
    return fail(r.error());
  ctx.name(VK_OBJECT_TYPE_IMAGE, im.image, name);
  ctx.name(VK_OBJECT_TYPE_IMAGE_VIEW, im.view, name + " view");
  ctx.name(VK_OBJECT_TYPE_DEVICE_MEMORY, im.memory, name + " memory");
  return im;
}

Result<UniqueImage> makeImage(const Context& ctx, const ImageInfo& info, const std::string& name) {
  auto im = createImage(ctx, info, name);
  if (!im) return im.error();
  return UniqueImage(ctx, *im);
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

Result<UniqueSemaphore> makeSemaphore(const Context& ctx, const std::string& name) {
  VkSemaphoreCreateInfo ci = {VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore s = VK_NULL_HANDLE;
  RTR_TRY(
      vkAlloc("vkCreateSemaphore", name, [&] { return vkCreateSemaphore(ctx.device(), &ci, nullptr, &s); }));
  ctx.name(VK_OBJECT_TYPE_SEMAPHORE, s, name);
  return UniqueSemaphore(ctx, s);
}

Result<UniqueQueryPool> makeTimestampPool(const Context& ctx, uint32_t count, const std::string& name,
                                          uint32_t& validBits) {
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(ctx.physicalDevice(), &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(ctx.physicalDevice(), &n, families.data());
  validBits = ctx.queueFamily() < n ? families[ctx.queueFamily()].timestampValidBits : 0;
  if (validBits == 0) return UniqueQueryPool{};
  VkQueryPoolCreateInfo ci = {VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  ci.queryType = VK_QUERY_TYPE_TIMESTAMP;
  ci.queryCount = count;
  VkQueryPool pool = VK_NULL_HANDLE;
  RTR_TRY(vkAlloc("vkCreateQueryPool", name,
                  [&] { return vkCreateQueryPool(ctx.device(), &ci, nullptr, &pool); }));
  ctx.name(VK_OBJECT_TYPE_QUERY_POOL, pool, name);
  return UniqueQueryPool(ctx, pool);
}

Result<UniqueFence> makeFence(const Context& ctx, const std::string& name) {
  VkFenceCreateInfo ci = {VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence f = VK_NULL_HANDLE;
  RTR_TRY(vkAlloc("vkCreateFence", name, [&] { return vkCreateFence(ctx.device(), &ci, nullptr, &f); }));
  ctx.name(VK_OBJECT_TYPE_FENCE, f, name);
  return UniqueFence(ctx, f);
}

Result<UniqueCommandBuffer> makeCommandBuffer(const Context& ctx, const std::string& name) {
  VkCommandBufferAllocateInfo ai = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = ctx.commandPool();
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  RTR_TRY(vkAlloc("vkAllocateCommandBuffers", name,
                  [&] { return vkAllocateCommandBuffers(ctx.device(), &ai, &cmd); }));
  ctx.name(VK_OBJECT_TYPE_COMMAND_BUFFER, cmd, name);
  return UniqueCommandBuffer(ctx, cmd);
}

Result<UniqueDescriptorPool> makeDescriptorPool(const Context& ctx, const VkDescriptorPoolCreateInfo& info,
                                                const std::string& name) {
  VkDescriptorPool pool = VK_NULL_HANDLE;
  RTR_TRY(vkAlloc("vkCreateDescriptorPool", name,
                  [&] { return vkCreateDescriptorPool(ctx.device(), &info, nullptr, &pool); }));
  ctx.name(VK_OBJECT_TYPE_DESCRIPTOR_POOL, pool, name);
  return UniqueDescriptorPool(ctx, pool);
}

Result<void> allocateDescriptorSets(const Context& ctx, VkDescriptorPool pool,
                                    const VkDescriptorSetLayout* layouts, uint32_t count,
                                    VkDescriptorSet* sets, const std::string& name) {
  if (count == 0) return {};
  VkDescriptorSetAllocateInfo ai = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = pool;
  ai.descriptorSetCount = count;
  ai.pSetLayouts = layouts;
  return vkAlloc("vkAllocateDescriptorSets", name,
                 [&] { return vkAllocateDescriptorSets(ctx.device(), &ai, sets); });
}

Result<void> submitAndWait(const Context& ctx, VkCommandBuffer cmd, VkFence fence, const std::string& what) {
  VkCommandBufferSubmitInfo cbi = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cbi.commandBuffer = cmd;
  VkSubmitInfo2 si = {VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  si.commandBufferInfoCount = 1;
  si.pCommandBufferInfos = &cbi;
  RTR_TRY(vkAlloc("vkQueueSubmit2", what, [&] { return vkQueueSubmit2(ctx.queue(), 1, &si, fence); }));
  RTR_TRY(allocTry(vkWaitForFences(ctx.device(), 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences", what));
  // Resetting a signalled fence fails only for want of memory (no device loss: the wait returned).
  return allocTry(vkResetFences(ctx.device(), 1, &fence), "vkResetFences", what);
}

} // namespace rtr::vk
