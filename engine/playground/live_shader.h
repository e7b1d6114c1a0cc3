#pragma once
// Hot reload: a worker thread rebuilds when a watched file changes (file_watcher.h) and hands the result to
// the render thread, which swaps its pipeline only when the build succeeded. A failed build leaves the
// render thread's last good pipeline (and so its image) alone; its messages, printed as compilers print
// them (diagnostic_print.h), go to stderr and are kept for the overlay.
//
//   auto live = LiveShader::start(shadertoyBuild(path));      // builds once, now
//   for (;;) {                                                 // render thread
//     if (auto u = live->poll()) {
//       if (u->ok) pass = ImagePass::create(ctx, info, u->as<ShadertoyCompile>()->compilation.spirv.words);
//       overlayText = u->messages;                             // "" after a clean success
//     }
//     pass->render(...);
//   }
//
// The build function is the caller's (multipass and effect modes give their own): it reads the files,
// compiles, and names the files whose change should trigger the next build (for Shadertoy mode the main
// file, its #includes as far as parsing got, so fixing a broken include rebuilds).
// Handoff: the worker publishes each build under a mutex with a generation counter; poll() returns the
// newest one not yet returned (a build superseded before the render thread looked is dropped, never a
// newer one for an older one).
// Limits: builds run one at a time on the one worker; a change during a build starts another build after
// it (the watcher queues it), so a build never sees a half-saved file for longer than one build.
#include "core/result.h"
#include "playground/file_watcher.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace rtr::playground {

// One build's outcome.
struct Build {
  bool ok = false;
  std::string messages;                       // printed diagnostics (errors, or warnings when ok); may be ""
  std::vector<std::filesystem::path> watched; // files whose change triggers the next build
  std::shared_ptr<const void> value;          // the caller's product (e.g. a ShadertoyCompile); null if !ok
};
using BuildFunction = std::function<Build()>;

// Shadertoy mode: compileShadertoyFile(path); value is a ShadertoyCompile (kept on failure too, for the
// overlay's quoted lines), watched = path + its included files.
BuildFunction shadertoyBuild(const std::filesystem::path& path);

struct LiveShaderOptions {
  std::chrono::milliseconds debounce{30};
  bool printToStderr = true; // failed builds' messages (and warnings) to stderr, as they arrive
};

class LiveShader {
public:
  struct Update {
    uint64_t generation = 0; // 1 for the first build, +1 per build
    bool ok = false;
    std::string messages;
    std::shared_ptr<const void> value;
    std::chrono::steady_clock::time_point finished; // when the worker finished the build
    template <class T>
    std::shared_ptr<const T> as() const {
      return std::static_pointer_cast<const T>(value);
    }
  };

  // Runs the first build on the calling thread (so poll() returns it at once), then starts the worker.
  // Error only when files cannot be watched at all (inotify unavailable, or the main directory missing).
  static Result<std::unique_ptr<LiveShader>> start(BuildFunction build,
                                                   const LiveShaderOptions& options = {});
  ~LiveShader(); // stops the worker and joins it (waits for a build in progress)
  LiveShader(const LiveShader&) = delete;
  LiveShader& operator=(const LiveShader&) = delete;

  // The newest build not yet returned, or nothing. Never blocks on a build.
  std::optional<Update> poll();
  // Like poll(), waiting up to `timeout` for a build newer than the last one returned (tests, bench).
  std::optional<Update> waitForUpdate(std::chrono::milliseconds timeout);
  // The messages of the newest build when it failed, "" when it succeeded (what the overlay shows).
  std::string errors() const;
  uint64_t generation() const; // of the newest build

private:
  LiveShader() = default;
  void publish(Build b);
  void run();

  BuildFunction build_;
  LiveShaderOptions options_;
  std::unique_ptr<FileWatcher> watcher_;
  std::thread worker_;
  std::atomic<bool> stop_{false};

  mutable std::mutex mutex_;
  std::condition_variable published_;
  Update latest_;         // guarded by mutex_
  uint64_t returned_ = 0; // generation last handed out by poll()/waitForUpdate(); guarded by mutex_
};

} // namespace rtr::playground
