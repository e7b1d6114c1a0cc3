#include "vk/allocation.h"

#include "vk/check.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

namespace rtr::vk {
namespace {

struct Seam {
  long long failAt = 0; // 0: never
  std::FILE* log = nullptr;
  std::mutex logMutex;
  std::atomic<long long> count{0};

  Seam() {
    if (const char* n = std::getenv("RTR_TEST_FAIL_ALLOCATION"); n && *n) failAt = std::atoll(n);
    if (const char* path = std::getenv("RTR_TEST_ALLOCATION_LOG"); path && *path) log = std::fopen(path, "a");
  }
};

Seam& seam() {
  static Seam s; // read once, on the first counted call
  return s;
}

} // namespace

bool injectAllocationFailure(const char* call, const std::string& what, const std::source_location& site) {
  Seam& s = seam();
  const long long n = s.count.fetch_add(1, std::memory_order_relaxed) + 1;
  if (s.log) {
    std::lock_guard lock(s.logMutex);
    const char* file = std::strrchr(site.file_name(), '/');
    std::fprintf(s.log, "%lld %s:%u %s: %s\n", n, file ? file + 1 : site.file_name(), unsigned(site.line()),
                 call, what.c_str());
    std::fflush(s.log); // the run may end in any way; every line must be on disk
  }
  return n == s.failAt;
}

Error allocationError(VkResult r, const char* call, const std::string& what) {
  const std::string tail = std::string(" (") + call + ": " + resultName(r) + ")";
  switch (r) {
  case VK_ERROR_OUT_OF_DEVICE_MEMORY:
    return makeFailure("out of device memory: " + what + tail);
  case VK_ERROR_OUT_OF_HOST_MEMORY:
    return makeFailure("out of host memory: " + what + tail);
  case VK_ERROR_OUT_OF_POOL_MEMORY:
  case VK_ERROR_FRAGMENTED_POOL:
    return makeFailure("out of descriptor pool memory: " + what + tail);
  case VK_ERROR_DEVICE_LOST:
    return makeFailure("device lost: " + what + tail);
  case VK_ERROR_MEMORY_MAP_FAILED:
    return makeFailure("cannot map memory: " + what + tail);
  default:
    return makeFailure(what + ": " + call + " failed: " + resultName(r));
  }
}

std::string byteSize(VkDeviceSize bytes) {
  if (bytes < 1024) return std::to_string(bytes) + " B";
  const char* units[] = {"KiB", "MiB", "GiB", "TiB"};
  double v = double(bytes) / 1024.0;
  int u = 0;
  while (v >= 1024.0 && u < 3) v /= 1024.0, ++u;
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %s", v, units[u]);
  return text;
}

} // namespace rtr::vk
