// FileWatcher on its own: a burst of saves within the debounce time is one change, the change names the
// file, interrupt() wakes a blocked wait, and a missing directory is an error naming it. The debounce here
// is 2 s so that the burst (a few writes in a row) lands inside it on any machine; nothing is timed.
#include "playground/file_watcher.h"
#include "support/run_cli.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <thread>

namespace rtr::test {
namespace {

namespace fs = std::filesystem;
using playground::FileWatcher;
using namespace std::chrono_literals;

TEST(FileWatcher, ABurstOfSavesIsOneChangeNamingTheFile) {
  const fs::path dir = scratchDir("reload_watcher", "burst");
  const fs::path file = dir / "a.glsl";
  writeText(file, "1");
  auto w = FileWatcher::create({2000ms});
  ASSERT_TRUE(w.ok()) << w.error().message;
  ASSERT_TRUE((*w)->setFiles({file}).ok());
  for (int i = 0; i < 5; ++i) writeText(file, std::to_string(i));
  EXPECT_FALSE((*w)->poll()) << "reported before the debounce time passed";
  ASSERT_TRUE((*w)->wait(20s));
  ASSERT_EQ((*w)->changed().size(), 1u);
  EXPECT_EQ((*w)->changed()[0], fs::absolute(file).lexically_normal());
  EXPECT_FALSE((*w)->poll()) << "the burst was reported twice";
}

TEST(FileWatcher, InterruptWakesAWait) {
  auto w = FileWatcher::create();
  ASSERT_TRUE(w.ok()) << w.error().message;
  ASSERT_TRUE((*w)->setFiles({scratchDir("reload_watcher", "interrupt") / "x.glsl"}).ok());
  bool result = true;
  std::thread t([&] { result = (*w)->wait(600s); });
  (*w)->interrupt();
  t.join(); // a missed wake-up would hang here for 10 minutes (ctest's timeout reports it)
  EXPECT_FALSE(result);
}

TEST(FileWatcher, AMissingDirectoryIsAnErrorNamingIt) {
  const fs::path dir = scratchDir("reload_watcher", "missing") / "nope";
  auto w = FileWatcher::create();
  ASSERT_TRUE(w.ok()) << w.error().message;
  auto r = (*w)->setFiles({dir / "a.glsl"});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message.rfind(fs::absolute(dir).lexically_normal().string() + ": cannot watch: ", 0),
            0u)
      << r.error().message;
}

} // namespace
} // namespace rtr::test
