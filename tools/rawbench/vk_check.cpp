#include "vk_check.h"

#include <cstdio>
#include <cstdlib>

namespace rtr::rawbench {

const char* vkResultName(VkResult result) {
  switch (result) {
#define RAW_CASE(r)                                                                                          \
  case r:                                                                                                    \
    return #r;
    RAW_CASE(VK_SUCCESS)
    RAW_CASE(VK_NOT_READY)
    RAW_CASE(VK_TIMEOUT)
    RAW_CASE(VK_EVENT_SET)
    RAW_CASE(VK_EVENT_RESET)
    RAW_CASE(VK_INCOMPLETE)
    RAW_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    RAW_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    RAW_CASE(VK_ERROR_INITIALIZATION_FAILED)
    RAW_CASE(VK_ERROR_DEVICE_LOST)
    RAW_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    RAW_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    RAW_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    RAW_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    RAW_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    RAW_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    RAW_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    RAW_CASE(VK_ERROR_FRAGMENTED_POOL)
    RAW_CASE(VK_ERROR_UNKNOWN)
    RAW_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    RAW_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    RAW_CASE(VK_ERROR_FRAGMENTATION)
    RAW_CASE(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
    RAW_CASE(VK_PIPELINE_COMPILE_REQUIRED)
#undef RAW_CASE
  default:
    return "VK_RESULT_UNKNOWN";
  }
}

void vkCheckFailed(const char* file, int line, const char* call, VkResult result) {
  std::fprintf(stderr, "%s:%d: %s failed: %s (%d)\n", file, line, call, vkResultName(result), int(result));
  std::fflush(stderr);
  std::abort();
}

} // namespace rtr::rawbench
