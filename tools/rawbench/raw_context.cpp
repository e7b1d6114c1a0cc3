#include "raw_context.h"

#include "vk_check.h"

#include <cstdio>
#include <cstring>
#include <vector>

namespace rtr::rawbench {
namespace {

std::atomic<int> gProcessMessages{0};

const char* const kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  static_cast<MessageSink*>(user)->count.fetch_add(1);
  gProcessMessages.fetch_add(1);
  const char* level = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
  std::fprintf(stderr, "rawbench validation %s: %s\n", level, data->pMessage ? data->pMessage : "");
  return VK_FALSE; // never abort the call: the count is the verdict
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo(MessageSink* sink) {
  VkDebugUtilsMessengerCreateInfoEXT info = {VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = onDebugMessage;
  info.pUserData = sink;
  return info;
}

bool hasLayer(const char* name) {
  uint32_t count = 0;
  RAW_VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
  std::vector<VkLayerProperties> layers(count);
  RAW_VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
  for (const VkLayerProperties& l : layers)
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}

bool createInstance(const Config& config, MessageSink* sink, Context* ctx, std::string* error) {
  VkApplicationInfo app = {VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "rtr_rawbench";
  app.apiVersion = VK_API_VERSION_1_3;

  VkInstanceCreateInfo info = {VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;

  // Synchronization validation is off by default in the layer; it is what catches a missing barrier
  // between the pre-recorded frames and the readback copy.
  VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features = {VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  VkDebugUtilsMessengerCreateInfoEXT messenger = messengerInfo(sink);
  const char* extensions[] = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME};
  if (config.validate) {
    if (!hasLayer(kValidationLayer)) {
      *error = std::string("validation requested but ") + kValidationLayer + " is not installed";
      return false;
    }
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;
    features.pNext = &messenger; // also reports during vkCreateInstance / vkDestroyInstance
    info.pNext = &features;
    info.enabledLayerCount = 1;
    info.ppEnabledLayerNames = &kValidationLayer;
    info.enabledExtensionCount = 2;
    info.ppEnabledExtensionNames = extensions;
  }
  VkResult result = vkCreateInstance(&info, nullptr, &ctx->instance);
  if (result == VK_ERROR_INCOMPATIBLE_DRIVER || result == VK_ERROR_EXTENSION_NOT_PRESENT ||
      result == VK_ERROR_LAYER_NOT_PRESENT) {
    *error = std::string("vkCreateInstance failed: ") + vkResultName(result);
    return false;
  }
  RAW_VK_CHECK(result);
  if (config.validate) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(ctx->instance, "vkCreateDebugUtilsMessengerEXT"));
    RAW_VK_CHECK(create ? create(ctx->instance, &messenger, nullptr, &ctx->messenger)
                        : VK_ERROR_EXTENSION_NOT_PRESENT);
  }
  return true;
}

// The spec's choice: the device whose name contains config.device, else the first non-CPU device, else the
// first (lavapipe on this machine). SPIR-V is built for Vulkan 1.3, so older devices are skipped.
bool pickDevice(const Config& config, Context* ctx, std::string* error) {
  uint32_t count = 0;
  RAW_VK_CHECK(vkEnumeratePhysicalDevices(ctx->instance, &count, nullptr));
  std::vector<VkPhysicalDevice> devices(count);
  RAW_VK_CHECK(vkEnumeratePhysicalDevices(ctx->instance, &count, devices.data()));
  std::string names;
  VkPhysicalDevice chosen = VK_NULL_HANDLE;
  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(d, &p);
    names += (names.empty() ? "" : ", ") + std::string(p.deviceName);
    if (p.apiVersion < VK_API_VERSION_1_3) continue;
    bool matches = config.device.empty() || std::strstr(p.deviceName, config.device.c_str()) != nullptr;
    if (!matches) continue;
    if (chosen == VK_NULL_HANDLE) chosen = d;
    if (config.device.empty() && p.deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU) {
      chosen = d;
      break;
    }
  }
  if (chosen == VK_NULL_HANDLE) {
    if (devices.empty())
      *error = "no Vulkan device found";
    else if (config.device.empty())
      *error = "no Vulkan 1.3 device (devices: " + names + ")";
    else
      *error = "no Vulkan 1.3 device matches '" + config.device + "' (devices: " + names + ")";
    return false;
  }
  ctx->physical = chosen;
  vkGetPhysicalDeviceProperties(chosen, &ctx->properties);
  return true;
}

bool createDevice(Context* ctx, std::string* error) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(ctx->physical, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(ctx->physical, &count, families.data());
  uint32_t family = UINT32_MAX;
  for (uint32_t i = 0; i < count && family == UINT32_MAX; ++i)
    if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) family = i;
  if (family == UINT32_MAX) {
    *error = std::string("device '") + ctx->properties.deviceName + "' has no graphics queue";
    return false;
  }
  float priority = 1.0f;
  VkDeviceQueueCreateInfo queue = {VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue.queueFamilyIndex = family;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  VkDeviceCreateInfo info = {VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue;
  RAW_VK_CHECK(vkCreateDevice(ctx->physical, &info, nullptr, &ctx->device));
  vkGetDeviceQueue(ctx->device, family, 0, &ctx->queue);
  ctx->queueFamily = family;
  return true;
}

} // namespace

int processMessageCount() {
  return gProcessMessages.load();
}

bool createContext(const Config& config, MessageSink* sink, Context* ctx, std::string* error) {
  if (createInstance(config, sink, ctx, error) && pickDevice(config, ctx, error) && createDevice(ctx, error))
    return true;
  destroyContext(*ctx);
  return false;
}

void destroyContext(Context& ctx) {
  if (ctx.device) vkDestroyDevice(ctx.device, nullptr);
  if (ctx.messenger) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(ctx.instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(ctx.instance, ctx.messenger, nullptr);
  }
  if (ctx.instance) vkDestroyInstance(ctx.instance, nullptr);
  ctx = Context{};
}

} // namespace rtr::rawbench
