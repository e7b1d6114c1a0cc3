#include "vk/check.h"

#include <cstdio>
#include <cstdlib>

namespace rtr::vk {

const char* resultName(VkResult r) {
  switch (r) {
#define RTR_CASE(x)                                                                                          \
  case x:                                                                                                    \
    return #x;
    RTR_CASE(VK_SUCCESS)
    RTR_CASE(VK_NOT_READY)
    RTR_CASE(VK_TIMEOUT)
    RTR_CASE(VK_EVENT_SET)
    RTR_CASE(VK_EVENT_RESET)
    RTR_CASE(VK_INCOMPLETE)
    RTR_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    RTR_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    RTR_CASE(VK_ERROR_INITIALIZATION_FAILED)
    RTR_CASE(VK_ERROR_DEVICE_LOST)
    RTR_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    RTR_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    RTR_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    RTR_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    RTR_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    RTR_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    RTR_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    RTR_CASE(VK_ERROR_FRAGMENTED_POOL)
    RTR_CASE(VK_ERROR_UNKNOWN)
    RTR_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    RTR_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    RTR_CASE(VK_ERROR_FRAGMENTATION)
    RTR_CASE(VK_PIPELINE_COMPILE_REQUIRED)
    RTR_CASE(VK_ERROR_SURFACE_LOST_KHR)
    RTR_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    RTR_CASE(VK_SUBOPTIMAL_KHR)
    RTR_CASE(VK_ERROR_OUT_OF_DATE_KHR)
    RTR_CASE(VK_ERROR_VALIDATION_FAILED_EXT)
#undef RTR_CASE
  default:
    return "VK_RESULT_UNKNOWN";
  }
}

void fatalVkError(const char* call, VkResult r, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: fatal Vulkan error: %s returned %s\n", file, line, call, resultName(r));
  std::fflush(stderr);
  std::abort();
}

} // namespace rtr::vk
