#pragma once
// Tier (a) of error handling: every Vulkan call's VkResult is checked. RTR_VK_CHECK is for calls that can
// only fail through a bug or device loss: it prints file:line, the call and the VkResult name and aborts,
// in every build type. Calls that fail for expected reasons (no device, unsupported format) use vkTry(),
// which turns the result into an rtr::Error naming the call.
#include "core/result.h"

#include <string>
#include <vulkan/vulkan.h>

namespace rtr::vk {

const char* resultName(VkResult r);
[[noreturn]] void fatalVkError(const char* call, VkResult r, const char* file, int line);

inline Result<void> vkTry(VkResult r, const char* call) {
  if (r >= 0) return {};
  return makeError(std::string(call) + " failed: " + resultName(r));
}

} // namespace rtr::vk

#define RTR_VK_CHECK(call)                                                                                   \
  do {                                                                                                       \
    VkResult rtr_vk_result_ = (call);                                                                        \
    if (rtr_vk_result_ < 0) ::rtr::vk::fatalVkError(#call, rtr_vk_result_, __FILE__, __LINE__);              \
  } while (0)
