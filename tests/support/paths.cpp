#include "support/paths.h"

#include <cstdlib>
#include <system_error>

namespace rtr::test {
namespace {

namespace fs = std::filesystem;

fs::path fromEnv(const char* name) {
  const char* v = std::getenv(name);
  return (v && *v) ? fs::path(v) : fs::path();
}

// First folder at or above `start` that contains `marker`; empty when there is none.
fs::path searchUp(fs::path start, const fs::path& marker) {
  std::error_code ec;
  for (fs::path p = fs::absolute(start, ec); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p / marker, ec)) return p;
    if (p == p.parent_path()) break;
  }
  return {};
}

} // namespace

fs::path sourceDir() {
  if (fs::path p = fromEnv("RTR_SOURCE_DIR"); !p.empty()) return p;
  if (fs::path p = searchUp(fs::current_path(), "engine/core/image.h"); !p.empty()) return p;
  return fs::current_path();
}

fs::path buildDir() {
  if (fs::path p = fromEnv("RTR_BUILD_DIR"); !p.empty()) return p;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    if (fs::path p = searchUp(exe.parent_path(), "CMakeCache.txt"); !p.empty()) return p;
  return fs::current_path();
}

fs::path sharedDir() {
  if (fs::path p = fromEnv("RTR_SHARED_DIR"); !p.empty()) return p;
  return (sourceDir() / ".." / "shared").lexically_normal();
}

fs::path testOutputDir() {
  const fs::path dir = buildDir() / "test-output";
  std::error_code ec;
  fs::create_directories(dir, ec);
  return dir;
}

} // namespace rtr::test
