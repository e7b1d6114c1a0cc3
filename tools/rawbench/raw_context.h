#pragma once
// Instance (optionally with validation + synchronization validation), device choice, device and queue.
#include "raw_spheres.h"

#include <atomic>
#include <string>
#include <vulkan/vulkan.h>

namespace rtr::rawbench {

// Where the debug messenger counts; must outlive the context (it is the messenger's user data).
struct MessageSink {
  std::atomic<int> count{0};
};

int processMessageCount(); // all messages of all contexts so far

struct Context {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties{};
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queueFamily = 0;
};

// Returns false with one line in *error on an expected failure (no layer, no device, no graphics queue);
// whatever was created is destroyed again in that case.
bool createContext(const Config& config, MessageSink* sink, Context* ctx, std::string* error);
void destroyContext(Context& ctx);

} // namespace rtr::rawbench
