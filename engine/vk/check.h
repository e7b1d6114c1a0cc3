#pragma once
// Tier (a) of error handling: every Vulkan call's VkResult is checked. RTR_VK_CHECK is only for calls
// whose every failure code means a bug in rtr (a wrong argument or state; e.g. enumerations, debug names):
// it prints file:line, the call and the VkResult name and aborts, in every build type. Calls that valid
// input can make fail use vkTry() (expected reasons: no device, an unsupported format) or, when they
// allocate, submit or wait, vkAlloc()/allocTry() of vk/allocation.h (out of memory, a lost device), which
// turn the result into an rtr::Error naming the call.
#include "core/result.h"

#include <string>
#include <vulkan/vulkan.h>

namespace rtr::vk {

const char* resultName(VkResult r);
[[noreturn]] void fatalVkError(const char* call, VkResult r, const char* file, int line);

// The tier follows the code: running out of memory and losing the device or surface are failed requests
// (ErrorTier::Failed), any other failure is the request's (ErrorTier::BadInput).
inline Result<void> vkTry(VkResult r, const char* call) {
  if (r >= 0) return {};
  std::string message = std::string(call) + " failed: " + resultName(r);
  const bool failed = r == VK_ERROR_OUT_OF_HOST_MEMORY || r == VK_ERROR_OUT_OF_DEVICE_MEMORY ||
                      r == VK_ERROR_DEVICE_LOST || r == VK_ERROR_SURFACE_LOST_KHR;
  return failed ? makeFailure(std::move(message)) : makeError(std::move(message));
}

} // namespace rtr::vk

#define RTR_VK_CHECK(call)                                                                                   \
  do {                                                                                                       \
    VkResult rtr_vk_result_ = (call);                                                                        \
    if (rtr_vk_result_ < 0) ::rtr::vk::fatalVkError(#call, rtr_vk_result_, __FILE__, __LINE__);              \
  } while (0)
