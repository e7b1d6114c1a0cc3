#pragma once
// The raw program's only error tier for Vulkan calls: print file:line, the call and the VkResult name, then
// abort. Acceptable here because rawbench is a measuring instrument, not user-facing code; the expected
// failures (no device, unsupported format) are checked before any call that could hit them.
#include <vulkan/vulkan.h>

namespace rtr::rawbench {

const char* vkResultName(VkResult result);
[[noreturn]] void vkCheckFailed(const char* file, int line, const char* call, VkResult result);

} // namespace rtr::rawbench

#define RAW_VK_CHECK(call)                                                                                   \
  do {                                                                                                       \
    VkResult raw_vk_check_result_ = (call);                                                                  \
    if (raw_vk_check_result_ != VK_SUCCESS)                                                                  \
      ::rtr::rawbench::vkCheckFailed(__FILE__, __LINE__, #call, raw_vk_check_result_);                       \
  } while (0)
