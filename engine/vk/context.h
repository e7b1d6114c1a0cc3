#pragma once
// The Vulkan instance, the chosen physical device, the logical device and its one graphics queue.
// Device choice (lavapipe-friendly): `device` as an index or a substring of the device name; by default the
// first non-CPU device, else the first CPU device (lavapipe). With `validate`, VK_LAYER_KHRONOS_validation
// runs with synchronization validation and every message is recorded; callers treat any message as failure.
// Limits: one queue (graphics+transfer), no multi-device, no presentation here (platform/ adds surfaces).
#include "core/result.h"

#include <memory>
#include <mutex>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace rtr::vk {

struct ContextOptions {
  std::string device; // index or name substring; empty = default choice
  bool validate = false;
  std::vector<const char*> instanceExtensions; // e.g. surface extensions for windows
  std::vector<const char*> deviceExtensions;
};

struct DeviceFeatures {
  bool geometryShader = false, fillModeNonSolid = false, wideLines = false, largePoints = false;
  bool sampleRateShading = false, depthClamp = false, depthBounds = false, dualSrcBlend = false;
  bool alphaToOne = false, independentBlend = false, samplerAnisotropy = false, depthBiasClamp = false;
  // Texturing (issue 5): VkPhysicalDeviceVulkan12Features::samplerMirrorClampToEdge (address mode
  // mirror-clamp-to-edge), and VK_EXT_custom_border_color with both customBorderColors and
  // customBorderColorWithoutFormat (the sampler cache does not know the image format) — enabled only
  // when the device offers all three.
  bool samplerMirrorClampToEdge = false;
  bool customBorderColor = false;
};

class Context {
public:
  static Result<std::unique_ptr<Context>> create(const ContextOptions& options);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physicalDevice() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queueFamily() const { return queueFamily_; }
  const VkPhysicalDeviceProperties& properties() const { return props_; }
  const VkPhysicalDeviceDriverProperties& driverProperties() const { return driverProps_; }
  const DeviceFeatures& features() const { return features_; }
  bool validating() const { return messenger_ != VK_NULL_HANDLE; }

  // Memory type with all `required` property bits among `typeBits`; falls back to any type in typeBits
  // with `fallback` bits. Returns UINT32_MAX when none fits.
  uint32_t findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags required,
                          VkMemoryPropertyFlags fallback = 0) const;
  // VkPhysicalDeviceMaintenance3Properties::maxMemoryAllocationSize: a larger vkAllocateMemory is
  // refused up front (vk/resources.h).
  VkDeviceSize maxMemoryAllocationSize() const { return maxAllocationSize_; }
  // The size of the heap of memory type `type`.
  VkDeviceSize heapSize(uint32_t type) const {
    return memProps_.memoryHeaps[memProps_.memoryTypes[type].heapIndex].size;
  }
  // Sample counts the device supports for colour and depth framebuffers together (e.g. {1, 4} on lavapipe).
  std::vector<int> framebufferSampleCounts() const;

  // Debug name for any object (shows in validation messages); no-op without VK_EXT_debug_utils.
  void setName(VkObjectType type, uint64_t handle, const std::string& name) const;
  template <class H>
  void name(VkObjectType type, H handle, const std::string& n) const {
    setName(type, reinterpret_cast<uint64_t>(handle), n);
  }

  // Validation messages recorded so far (thread-safe; the callback may run on any thread).
  std::vector<std::string> messages() const;
  void recordMessage(std::string message);

  // One-shot command buffer on the queue: record with `fn`, submit, wait. Allocating, submitting or
  // waiting can fail for want of memory or a lost device: an ErrorTier::Failed result (vk/allocation.h).
  template <class F>
  [[nodiscard]] Result<void> submitNow(F&& fn) const {
    auto cmd = beginOneShot();
    if (!cmd) return cmd.error();
    fn(*cmd);
    return endOneShot(*cmd);
  }
  VkCommandPool commandPool() const { return pool_; }

private:
  Context() = default;
  Result<VkCommandBuffer> beginOneShot() const;
  Result<void> endOneShot(VkCommandBuffer cmd) const;

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queueFamily_ = 0;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties props_{};
  VkPhysicalDeviceDriverProperties driverProps_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceMemoryProperties memProps_{};
  VkDeviceSize maxAllocationSize_ = 0;
  DeviceFeatures features_;
  PFN_vkSetDebugUtilsObjectNameEXT setObjectName_ = nullptr;
  mutable std::mutex messagesMutex_;
  std::vector<std::string> messages_;
};

} // namespace rtr::vk
