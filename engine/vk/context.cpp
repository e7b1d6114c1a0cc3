#include "vk/context.h"

#include "vk/allocation.h"
#include "vk/check.h"

#include <algorithm>
#include <cctype>
#include <cstring>

namespace rtr::vk {
namespace {

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  const char* level = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
  std::string text =
      std::string("validation ") + level + ": " + (data && data->pMessage ? data->pMessage : "?");
  static_cast<Context*>(user)->recordMessage(std::move(text));
  return VK_FALSE; // never abort the call: the message is reported and the command fails afterwards
}

// The enumerations fail only for want of host memory (a Failed-tier error), never for their arguments.
Result<bool> hasLayer(const char* name) {
  uint32_t n = 0;
  RTR_TRY(vkTry(vkEnumerateInstanceLayerProperties(&n, nullptr), "vkEnumerateInstanceLayerProperties"));
  std::vector<VkLayerProperties> layers(n);
  RTR_TRY(vkTry(vkEnumerateInstanceLayerProperties(&n, layers.data()), "vkEnumerateInstanceLayerProperties"));
  return std::any_of(layers.begin(), layers.end(),
                     [&](const auto& l) { return std::strcmp(l.layerName, name) == 0; });
}

Result<bool> hasInstanceExtension(const char* name, const char* layer = nullptr) {
  uint32_t n = 0;
  RTR_TRY(vkTry(vkEnumerateInstanceExtensionProperties(layer, &n, nullptr),
                "vkEnumerateInstanceExtensionProperties"));
  std::vector<VkExtensionProperties> exts(n);
  RTR_TRY(vkTry(vkEnumerateInstanceExtensionProperties(layer, &n, exts.data()),
                "vkEnumerateInstanceExtensionProperties"));
  return std::any_of(exts.begin(), exts.end(),
                     [&](const auto& e) { return std::strcmp(e.extensionName, name) == 0; });
}

Result<bool> hasDeviceExtension(VkPhysicalDevice physical, const char* name) {
  uint32_t n = 0;
  RTR_TRY(vkTry(vkEnumerateDeviceExtensionProperties(physical, nullptr, &n, nullptr),
                "vkEnumerateDeviceExtensionProperties"));
  std::vector<VkExtensionProperties> exts(n);
  RTR_TRY(vkTry(vkEnumerateDeviceExtensionProperties(physical, nullptr, &n, exts.data()),
                "vkEnumerateDeviceExtensionProperties"));
  return std::any_of(exts.begin(), exts.end(),
                     [&](const auto& e) { return std::strcmp(e.extensionName, name) == 0; });
}

std::string versionString(uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

// The index of the device `want` names (a number or a case-insensitive name substring), or the default:
// the first non-CPU device, else the first one.
Result<size_t> chooseDevice(const std::vector<VkPhysicalDevice>& devices, const std::string& want) {
  std::vector<VkPhysicalDeviceProperties> props(devices.size());
  for (size_t i = 0; i < devices.size(); ++i) vkGetPhysicalDeviceProperties(devices[i], &props[i]);
  std::string list;
  for (size_t i = 0; i < props.size(); ++i)
    list += (i ? ", " : "") + std::to_string(i) + ": " + props[i].deviceName;
  if (want.empty()) {
    for (size_t i = 0; i < props.size(); ++i)
      if (props[i].deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU) return i;
    return size_t(0);
  }
  if (std::all_of(want.begin(), want.end(), [](unsigned char c) { return std::isdigit(c); })) {
    size_t index = std::stoul(want);
    if (index < devices.size()) return index;
    return makeError("--device " + want + ": no such device index (devices: " + list + ")");
  }
  auto lower = [](std::string s) {
    for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  for (size_t i = 0; i < props.size(); ++i)
    if (lower(props[i].deviceName).find(lower(want)) != std::string::npos) return i;
  return makeError("--device " + want + ": no device name contains it (devices: " + list + ")");
}

} // namespace

Result<std::unique_ptr<Context>> Context::create(const ContextOptions& options) {
  std::unique_ptr<Context> ctx(new Context());

  // --- instance -----------------------------------------------------------------------------------
  std::vector<const char*> layers;
  std::vector<const char*> extensions = options.instanceExtensions;
  bool debugUtils = false;
  if (options.validate) {
    auto layer = hasLayer("VK_LAYER_KHRONOS_validation");
    if (!layer) return layer.error();
    if (!*layer)
      return makeError(
          "--validate: VK_LAYER_KHRONOS_validation is not installed (Debian: vulkan-validationlayers)");
    layers.push_back("VK_LAYER_KHRONOS_validation");
    debugUtils = true;
  } else {
    auto has = hasInstanceExtension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (!has) return has.error();
    debugUtils = *has;
  }
  if (debugUtils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

  VkApplicationInfo app = {VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "rtr";
  app.pEngineName = "rtr";
  app.apiVersion = VK_API_VERSION_1_3;

  VkDebugUtilsMessengerCreateInfoEXT messengerInfo = {
      VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messengerInfo.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messengerInfo.pfnUserCallback = onDebugMessage;
  messengerInfo.pUserData = ctx.get();

  VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features = {VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = enables;
  features.pNext = &messengerInfo; // also report messages from vkCreateInstance/vkDestroyInstance

  VkInstanceCreateInfo ici = {VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pApplicationInfo = &app;
  ici.enabledLayerCount = uint32_t(layers.size());
  ici.ppEnabledLayerNames = layers.data();
  ici.enabledExtensionCount = uint32_t(extensions.size());
  ici.ppEnabledExtensionNames = extensions.data();
  if (options.validate) ici.pNext = &features;
  VkResult r = vkCreateInstance(&ici, nullptr, &ctx->instance_);
  if (r != VK_SUCCESS)
    return makeError(
        std::string("vkCreateInstance failed: ") + resultName(r) +
        (r == VK_ERROR_INCOMPATIBLE_DRIVER ? " (no Vulkan 1.3 driver; Debian: mesa-vulkan-drivers)" : ""));

  if (options.validate) {
    auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(ctx->instance_, "vkCreateDebugUtilsMessengerEXT"));
    RTR_TRY(vkAlloc("vkCreateDebugUtilsMessengerEXT", "the validation messenger", [&] {
      return createMessenger(ctx->instance_, &messengerInfo, nullptr, &ctx->messenger_);
    }));
  }
  if (debugUtils)
    ctx->setObjectName_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        vkGetInstanceProcAddr(ctx->instance_, "vkSetDebugUtilsObjectNameEXT"));

  // --- physical device ----------------------------------------------------------------------------
  uint32_t count = 0;
  RTR_TRY(vkTry(vkEnumeratePhysicalDevices(ctx->instance_, &count, nullptr), "vkEnumeratePhysicalDevices"));
  if (count == 0)
    return makeError("no Vulkan device found (Debian: install mesa-vulkan-drivers for lavapipe)");
  std::vector<VkPhysicalDevice> devices(count);
  RTR_TRY(vkTry(vkEnumeratePhysicalDevices(ctx->instance_, &count, devices.data()),
                "vkEnumeratePhysicalDevices"));
  auto chosen = chooseDevice(devices, options.device);
  if (!chosen) return chosen.error();
  ctx->physical_ = devices[*chosen];

  VkPhysicalDeviceProperties2 props2 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  VkPhysicalDeviceMaintenance3Properties maintenance3 = {
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
  props2.pNext = &ctx->driverProps_;
  ctx->driverProps_.pNext = &maintenance3;
  vkGetPhysicalDeviceProperties2(ctx->physical_, &props2);
  ctx->props_ = props2.properties;
  ctx->driverProps_.pNext = nullptr;
  ctx->maxAllocationSize_ = maintenance3.maxMemoryAllocationSize;
  if (ctx->props_.apiVersion < VK_API_VERSION_1_3)
    return makeError(std::string("device '") + ctx->props_.deviceName + "' offers Vulkan " +
                     versionString(ctx->props_.apiVersion) + "; rtr needs 1.3");
  vkGetPhysicalDeviceMemoryProperties(ctx->physical_, &ctx->memProps_);

  uint32_t familyCount = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(ctx->physical_, &familyCount, nullptr);
  std::vector<VkQueueFamilyProperties> families(familyCount);
  vkGetPhysicalDeviceQueueFamilyProperties(ctx->physical_, &familyCount, families.data());
  bool found = false;
  for (uint32_t i = 0; i < familyCount && !found; ++i)
    if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) ctx->queueFamily_ = i, found = true;
  if (!found) return makeError(std::string("device '") + ctx->props_.deviceName + "' has no graphics queue");

  // --- logical device: enable the optional features the device has ---------------------------------
  VkPhysicalDeviceFeatures have{};
  vkGetPhysicalDeviceFeatures(ctx->physical_, &have);
  VkPhysicalDeviceFeatures enable{};
  auto& f = ctx->features_;
  auto take = [](VkBool32 has, VkBool32& on, bool& flag) {
    on = has;
    flag = has == VK_TRUE;
  };
  take(have.geometryShader, enable.geometryShader, f.geometryShader);
  take(have.fillModeNonSolid, enable.fillModeNonSolid, f.fillModeNonSolid);
  take(have.wideLines, enable.wideLines, f.wideLines);
  take(have.largePoints, enable.largePoints, f.largePoints);
  take(have.sampleRateShading, enable.sampleRateShading, f.sampleRateShading);
  take(have.depthClamp, enable.depthClamp, f.depthClamp);
  take(have.depthBounds, enable.depthBounds, f.depthBounds);
  take(have.dualSrcBlend, enable.dualSrcBlend, f.dualSrcBlend);
  take(have.alphaToOne, enable.alphaToOne, f.alphaToOne);
  take(have.independentBlend, enable.independentBlend, f.independentBlend);
  take(have.samplerAnisotropy, enable.samplerAnisotropy, f.samplerAnisotropy);
  take(have.depthBiasClamp, enable.depthBiasClamp, f.depthBiasClamp);

  VkPhysicalDeviceCustomBorderColorFeaturesEXT haveBorder = {
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_CUSTOM_BORDER_COLOR_FEATURES_EXT};
  VkPhysicalDeviceVulkan12Features have12 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan13Features have13 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 have2 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  auto hasBorderExt = hasDeviceExtension(ctx->physical_, VK_EXT_CUSTOM_BORDER_COLOR_EXTENSION_NAME);
  if (!hasBorderExt) return hasBorderExt.error();
  const bool borderExt = *hasBorderExt;
  have2.pNext = &have13;
  have13.pNext = &have12;
  if (borderExt) have12.pNext = &haveBorder; // chaining an unsupported extension's struct is not allowed
  vkGetPhysicalDeviceFeatures2(ctx->physical_, &have2);
  if (!have13.dynamicRendering || !have13.synchronization2)
    return makeError(std::string("device '") + ctx->props_.deviceName +
                     "' lacks dynamicRendering or synchronization2");
  VkPhysicalDeviceVulkan13Features v13 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  v13.dynamicRendering = VK_TRUE;
  v13.synchronization2 = VK_TRUE;
  v13.maintenance4 = have13.maintenance4; // relaxed stage-interface matching (an unread output is fine)
  VkPhysicalDeviceVulkan12Features v12 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  v12.pNext = &v13;
  take(have12.samplerMirrorClampToEdge, v12.samplerMirrorClampToEdge, f.samplerMirrorClampToEdge);
  // Custom border colours: only with customBorderColorWithoutFormat too, since samplers are created
  // without knowing the image they will sample.
  VkPhysicalDeviceCustomBorderColorFeaturesEXT border = {
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_CUSTOM_BORDER_COLOR_FEATURES_EXT};
  std::vector<const char*> deviceExtensions = options.deviceExtensions;
  if (borderExt && haveBorder.customBorderColors && haveBorder.customBorderColorWithoutFormat) {
    border.customBorderColors = VK_TRUE;
    border.customBorderColorWithoutFormat = VK_TRUE;
    border.pNext = v12.pNext;
    v12.pNext = &border;
    f.customBorderColor = true;
    if (std::none_of(deviceExtensions.begin(), deviceExtensions.end(), [](const char* e) {
          return std::strcmp(e, VK_EXT_CUSTOM_BORDER_COLOR_EXTENSION_NAME) == 0;
        }))
      deviceExtensions.push_back(VK_EXT_CUSTOM_BORDER_COLOR_EXTENSION_NAME);
  }

  float priority = 1.0f;
  VkDeviceQueueCreateInfo qci = {VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = ctx->queueFamily_;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  VkDeviceCreateInfo dci = {VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.pNext = &v12;
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.pEnabledFeatures = &enable;
  dci.enabledExtensionCount = uint32_t(deviceExtensions.size());
  dci.ppEnabledExtensionNames = deviceExtensions.data();
  r = vkCreateDevice(ctx->physical_, &dci, nullptr, &ctx->device_);
  if (r != VK_SUCCESS)
    return makeError(std::string("vkCreateDevice failed on '") + ctx->props_.deviceName +
                     "': " + resultName(r));
  vkGetDeviceQueue(ctx->device_, ctx->queueFamily_, 0, &ctx->queue_);

  VkCommandPoolCreateInfo pci = {VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = ctx->queueFamily_;
  RTR_TRY(vkAlloc("vkCreateCommandPool", "the command pool",
                  [&] { return vkCreateCommandPool(ctx->device_, &pci, nullptr, &ctx->pool_); }));
  ctx->name(VK_OBJECT_TYPE_COMMAND_POOL, ctx->pool_, "rtr main pool");
  return ctx;
}

Context::~Context() {
  if (device_) {
    vkDeviceWaitIdle(device_);
    if (pool_) vkDestroyCommandPool(device_, pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    destroy(instance_, messenger_, nullptr);
  }
  if (instance_) vkDestroyInstance(instance_, nullptr);
}

uint32_t Context::findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags required,
                                 VkMemoryPropertyFlags fallback) const {
  for (int pass = 0; pass < 2; ++pass) {
    VkMemoryPropertyFlags want = pass == 0 ? required : fallback;
    for (uint32_t i = 0; i < memProps_.memoryTypeCount; ++i)
      if ((typeBits & (1u << i)) && (memProps_.memoryTypes[i].propertyFlags & want) == want) return i;
  }
  return UINT32_MAX;
}

std::vector<int> Context::framebufferSampleCounts() const {
  VkSampleCountFlags flags =
      props_.limits.framebufferColorSampleCounts & props_.limits.framebufferDepthSampleCounts;
  std::vector<int> out;
  for (int s = 1; s <= 64; s *= 2)
    if (flags & VkSampleCountFlags(s)) out.push_back(s);
  return out;
}

void Context::setName(VkObjectType type, uint64_t handle, const std::string& n) const {
  if (!setObjectName_ || handle == 0) return;
  VkDebugUtilsObjectNameInfoEXT info = {VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = n.c_str();
  // Fails only for want of host memory; a missing debug name changes no result, so it is not an error.
  (void)setObjectName_(device_, &info);
}

std::vector<std::string> Context::messages() const {
  std::lock_guard lock(messagesMutex_);
  return messages_;
}

void Context::recordMessage(std::string message) {
  std::lock_guard lock(messagesMutex_);
  messages_.push_back(std::move(message));
}

Result<VkCommandBuffer> Context::beginOneShot() const {
  VkCommandBufferAllocateInfo ai = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = pool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  RTR_TRY(vkAlloc("vkAllocateCommandBuffers", "a one-shot command buffer",
                  [&] { return vkAllocateCommandBuffers(device_, &ai, &cmd); }));
  VkCommandBufferBeginInfo bi = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  if (auto begun =
          allocTry(vkBeginCommandBuffer(cmd, &bi), "vkBeginCommandBuffer", "a one-shot command buffer");
      !begun) {
    vkFreeCommandBuffers(device_, pool_, 1, &cmd);
    return begun.error();
  }
  return cmd;
}

Result<void> Context::endOneShot(VkCommandBuffer cmd) const {
  VkResult r = vkEndCommandBuffer(cmd);
  const char* call = "vkEndCommandBuffer";
  if (r == VK_SUCCESS) {
    VkCommandBufferSubmitInfo cbi = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cbi.commandBuffer = cmd;
    VkSubmitInfo2 si = {VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &cbi;
    call = "vkQueueSubmit2";
    r = countedCall(call, "a one-shot submission",
                    [&] { return vkQueueSubmit2(queue_, 1, &si, VK_NULL_HANDLE); });
    if (r == VK_SUCCESS) {
      call = "vkQueueWaitIdle";
      r = vkQueueWaitIdle(queue_);
    }
  }
  // A failed wait leaves nothing pending that could still use the buffer (device lost, or never submitted).
  vkFreeCommandBuffers(device_, pool_, 1, &cmd);
  return allocTry(r, call, "a one-shot submission");
}

} // namespace rtr::vk
