#pragma once
// Two layers (STYLE §2.6): thin free functions over Vulkan (create*/destroy*), and a move-only Owned<T>
// on top that destroys on scope exit. Every object gets a debug name at creation.
// Memory: one VkDeviceMemory per buffer/image. Enough for offscreen rendering of small scenes (tens of
// objects); a sub-allocator is the known next step if allocation counts grow.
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

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr; // persistently mapped when host-visible
};
Buffer createBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible,
                    const std::string& name);
void destroyBuffer(const Context& ctx, Buffer& b);
using UniqueBuffer = Owned<Buffer, destroyBuffer>;
inline UniqueBuffer makeBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                               bool hostVisible, const std::string& name) {
  return UniqueBuffer(ctx, createBuffer(ctx, size, usage, hostVisible, name));
}
// Device-local buffer filled through a staging buffer (waits for the copy).
UniqueBuffer makeDeviceBuffer(const Context& ctx, const void* data, VkDeviceSize size,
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
struct ImageInfo {
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{0, 0};
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkImageUsageFlags usage = 0;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
};
Image createImage(const Context& ctx, const ImageInfo& info, const std::string& name);
void destroyImage(const Context& ctx, Image& im);
using UniqueImage = Owned<Image, destroyImage>;
inline UniqueImage makeImage(const Context& ctx, const ImageInfo& info, const std::string& name) {
  return UniqueImage(ctx, createImage(ctx, info, name));
}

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

UniqueFence makeFence(const Context& ctx, const std::string& name);
UniqueCommandBuffer makeCommandBuffer(const Context& ctx, const std::string& name);
UniqueSemaphore makeSemaphore(const Context& ctx, const std::string& name); // binary
// A pool of `count` timestamp queries; an empty owner when the queue family has no timestamps
// (timestampValidBits == 0), `validBits` tells the caller how many low bits count.
UniqueQueryPool makeTimestampPool(const Context& ctx, uint32_t count, const std::string& name,
                                  uint32_t& validBits);

} // namespace rtr::vk
