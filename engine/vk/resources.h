#pragma once
// Two layers (STYLE §2.6): thin free functions over Vulkan (create*/destroy*), and a move-only Owned<T>
// on top that destroys on scope exit. Every object gets a debug name at creation.
// Memory: one VkDeviceMemory per buffer/image. Enough for offscreen rendering of small scenes (tens of
// objects); a sub-allocator is the known next step if allocation counts grow.
#include "core/result.h"
#include "vk/context.h"

#include <string>
#include <utility>

namespace rtr::vk {

template <class T, void (*Destroy)(const Context&, T&)>
class Owned {
public:
  Owned() = default;
  Owned(const Context& ctx, T value) : ctx_(&ctx), value_(std::move(value)) {}
  Owned(Owned&& o) noexcept : ctx_(std::exchange(o.ctx_, nullptr)), value_(std::exchange(o.value_, T{})) {}
  Owned& operator=(Owned&& o) noexcept {
    if (this != &o) {
      reset();
      ctx_ = std::exchange(o.ctx_, nullptr);
      value_ = std::exchange(o.value_, T{});
    }
    return *this;
  }
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  ~Owned() { reset(); }

  void reset() {
    if (ctx_) Destroy(*ctx_, value_);
    ctx_ = nullptr;
    value_ = T{};
  }
  T& get() { return value_; }
  const T& get() const { return value_; }
  T* operator->() { return &value_; }
  const T* operator->() const { return &value_; }
  explicit operator bool() const { return ctx_ != nullptr; }

private:
  const Context* ctx_ = nullptr;
  T value_{};
};

// Every function that allocates returns a Result: running out of device or host memory, an allocation
// over maxMemoryAllocationSize or its heap (refused up front, before Vulkan is asked) and a lost device are
// ErrorTier::Failed errors naming the object and the size asked for (vk/allocation.h), never an abort.
// On failure nothing is left allocated.

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr; // persistently mapped when host-visible
};
Result<Buffer> createBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible,
                            const std::string& name);
void destroyBuffer(const Context& ctx, Buffer& b);
using UniqueBuffer = Owned<Buffer, destroyBuffer>;
Result<UniqueBuffer> makeBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                                bool hostVisible, const std::string& name);
// Device-local buffer filled through a staging buffer (waits for the copy).
Result<UniqueBuffer> makeDeviceBuffer(const Context& ctx, const void* data, VkDeviceSize size,
                                      VkBufferUsageFlags usage, const std::string& name);

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{0, 0};
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkImageAspectFlags aspect = 0;
};
// A 2D image (optionally layered, mipmapped, cube-compatible), optimal tiling, device-local, with one view
// over every level and layer.
struct ImageInfo {
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{0, 0};
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkImageUsageFlags usage = 0;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  uint32_t mipLevels = 1;
  uint32_t arrayLayers = 1;
  VkImageCreateFlags flags = 0; // e.g. VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT
  VkImageViewType viewType = VK_IMAGE_VIEW_TYPE_2D;
};
// `name` is the debug name and, with the size, samples and format, what an error names
// ("colour target 16384x16384 4x R8G8B8A8_SRGB needs 4.0 GiB").
Result<Image> createImage(const Context& ctx, const ImageInfo& info, const std::string& name);
void destroyImage(const Context& ctx, Image& im);
using UniqueImage = Owned<Image, destroyImage>;
Result<UniqueImage> makeImage(const Context& ctx, const ImageInfo& info, const std::string& name);

// "VK_FORMAT_R8G8B8A8_SRGB" etc. for the formats rtr uses (messages); "VkFormat(N)" for others.
std::string vkFormatName(VkFormat format);

// Plain handles with their destroy functions.
#define RTR_VK_HANDLE_OWNER(Type, Alias)                                                                     \
  void destroyHandle(const Context& ctx, Type& h);                                                           \
  using Alias = Owned<Type, static_cast<void (*)(const Context&, Type&)>(destroyHandle)>;
RTR_VK_HANDLE_OWNER(VkPipeline, UniquePipeline)
RTR_VK_HANDLE_OWNER(VkPipelineLayout, UniquePipelineLayout)
RTR_VK_HANDLE_OWNER(VkDescriptorSetLayout, UniqueDescriptorSetLayout)
RTR_VK_HANDLE_OWNER(VkDescriptorPool, UniqueDescriptorPool)
RTR_VK_HANDLE_OWNER(VkShaderModule, UniqueShaderModule)
RTR_VK_HANDLE_OWNER(VkFence, UniqueFence)
RTR_VK_HANDLE_OWNER(VkCommandBuffer, UniqueCommandBuffer)
RTR_VK_HANDLE_OWNER(VkSemaphore, UniqueSemaphore)
RTR_VK_HANDLE_OWNER(VkQueryPool, UniqueQueryPool)
#undef RTR_VK_HANDLE_OWNER

Result<UniqueFence> makeFence(const Context& ctx, const std::string& name);
Result<UniqueCommandBuffer> makeCommandBuffer(const Context& ctx, const std::string& name);
Result<UniqueSemaphore> makeSemaphore(const Context& ctx, const std::string& name); // binary
Result<UniqueDescriptorPool> makeDescriptorPool(const Context& ctx, const VkDescriptorPoolCreateInfo& info,
                                                const std::string& name);
// `count` sets of `layouts` from `pool` into `sets` (freed with the pool).
Result<void> allocateDescriptorSets(const Context& ctx, VkDescriptorPool pool,
                                    const VkDescriptorSetLayout* layouts, uint32_t count,
                                    VkDescriptorSet* sets, const std::string& name);
// A pool of `count` timestamp queries; an empty owner when the queue family has no timestamps
// (timestampValidBits == 0), `validBits` tells the caller how many low bits count.
Result<UniqueQueryPool> makeTimestampPool(const Context& ctx, uint32_t count, const std::string& name,
                                          uint32_t& validBits);
// Submits `cmd` (one primary command buffer) signalling `fence`, waits for the fence and resets it.
// Out of memory and a lost device are Failed-tier errors naming `what`.
Result<void> submitAndWait(const Context& ctx, VkCommandBuffer cmd, VkFence fence, const std::string& what);

} // namespace rtr::vk
