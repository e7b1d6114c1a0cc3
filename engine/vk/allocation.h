#pragma once
// Vulkan calls that allocate (memory, objects, command buffers, descriptor sets, pipelines) or that
// report allocation failure and device loss (submits, waits, binds) run through here, so that:
//  - their failures are ErrorTier::Failed results naming what ran out and what was asked, e.g.
//    "out of device memory: colour target 16384x16384 4x R8G8B8A8_SRGB needs 4.0 GiB
//     (vkAllocateMemory: VK_ERROR_OUT_OF_DEVICE_MEMORY)", never an abort;
//  - a test can make any one of them fail (the injection seam below) and so reach every error path.
//
// The seam is TEST-ONLY (environment variables read once per process; README, "Tests"):
//   RTR_TEST_FAIL_ALLOCATION=N    the Nth counted call of the process (1-based) returns
//                                 VK_ERROR_OUT_OF_DEVICE_MEMORY without calling Vulkan; every other
//                                 call runs normally.
//   RTR_TEST_ALLOCATION_LOG=FILE  appends one line "N file:line call: what" per counted call (to count a
//                                 run's calls and list its call sites: file:line is the source line that
//                                 called vkAlloc/countedCall).
// Without either variable the cost is one relaxed atomic increment per counted call.
#include "core/result.h"

#include <source_location>
#include <string>
#include <utility>
#include <vulkan/vulkan.h>

namespace rtr::vk {

// Counts one allocating call (`call` the Vulkan function, `what` the object it is for, `site` the source
// line making it) and tells whether the seam makes it fail. Thread-safe.
bool injectAllocationFailure(const char* call, const std::string& what, const std::source_location& site);

// Runs `fn` (returning VkResult) unless the seam fails this call, in which case it returns
// VK_ERROR_OUT_OF_DEVICE_MEMORY without running it.
template <class F>
VkResult countedCall(const char* call, const std::string& what, F&& fn,
                     const std::source_location& site = std::source_location::current()) {
  if (injectAllocationFailure(call, what, site)) return VK_ERROR_OUT_OF_DEVICE_MEMORY;
  return fn();
}

// A failed-request error for `r` (< 0) of `call` made for `what`: "out of device memory: WHAT (CALL:
// VK_ERROR_...)", "out of host memory: ...", "device lost: ...", else "WHAT: CALL failed: VK_ERROR_...".
Error allocationError(VkResult r, const char* call, const std::string& what);
inline Result<void> allocTry(VkResult r, const char* call, const std::string& what) {
  if (r >= 0) return {};
  return allocationError(r, call, what);
}

// The seam, the call and the error in one: vkAlloc("vkCreateFence", "frame fence", [&] { return
// vkCreateFence(...); }) is the Failed-tier error naming the fence when the call (or the seam) fails.
template <class F>
Result<void> vkAlloc(const char* call, const std::string& what, F&& fn,
                     const std::source_location& site = std::source_location::current()) {
  return allocTry(countedCall(call, what, std::forward<F>(fn), site), call, what);
}

// "512 B", "12.0 KiB", "4.0 GiB".
std::string byteSize(VkDeviceSize bytes);

} // namespace rtr::vk
