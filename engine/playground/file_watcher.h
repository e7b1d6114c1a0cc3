#pragma once
// Change notification for hot reload: inotify on the DIRECTORIES of a set of files, filtered to the set.
// Watching the directory, not the file, is what makes editors' atomic saves work: they write a temporary
// file and rename it over the original (IN_MOVED_TO), which replaces the inode a file watch would follow.
// Events taken: IN_CLOSE_WRITE (written in place), IN_MOVED_TO (renamed over), IN_CREATE, IN_DELETE and
// IN_MOVED_FROM (gone: the rebuild reports the missing file, and its reappearance triggers again).
//
// Debounce: a change is reported once no event has arrived for `debounce` (default 30 ms), so an editor's
// burst (truncate, write, close, rename, chmod) gives one rebuild.
//
// Threading: one thread uses the watcher (setFiles, poll, wait); interrupt() may be called from any thread
// to wake a blocked wait() (LiveShader's stop). Linux only.
// Limits: a watched directory that is itself removed or renamed is not followed; files are matched by the
// name inside the watched directory, so two paths to one file through different links both match.
#include "core/result.h"

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace rtr::playground {

struct FileWatcherOptions {
  std::chrono::milliseconds debounce{30};
};

class FileWatcher {
public:
  // Error (one line) when inotify is unavailable (e.g. the per-user instance limit).
  static Result<std::unique_ptr<FileWatcher>> create(const FileWatcherOptions& options = {});
  ~FileWatcher();
  FileWatcher(const FileWatcher&) = delete;
  FileWatcher& operator=(const FileWatcher&) = delete;

  // Watches exactly `files` from now on (directories no longer needed are unwatched). A file need not
  // exist, its directory must: "dir: cannot watch: reason" otherwise (the other files stay watched).
  Result<void> setFiles(const std::vector<std::filesystem::path>& files);

  // True when a watched file changed and the debounce time has passed since the last event; the change
  // is consumed. Never blocks.
  bool poll();
  // Like poll(), waiting up to `timeout` for a debounced change. False on timeout or interrupt().
  bool wait(std::chrono::milliseconds timeout);
  // Wakes the thread blocked in wait() (it returns false unless a change was also due). Thread-safe.
  void interrupt();

  // The watched files that changed in the change poll()/wait() last reported (absolute paths).
  const std::vector<std::filesystem::path>& changed() const { return changed_; }

private:
  FileWatcher() = default;
  void drainEvents(); // reads every queued inotify event, marks watched ones pending
  bool takeIfDue(std::chrono::steady_clock::time_point now);

  FileWatcherOptions options_;
  int inotify_ = -1;
  int wake_ = -1;                              // eventfd written by interrupt()
  std::map<int, std::filesystem::path> dirs_;  // watch descriptor -> directory
  std::map<int, std::set<std::string>> names_; // watch descriptor -> watched names in it
  std::set<std::filesystem::path> pendingFiles_;
  bool pending_ = false;
  std::chrono::steady_clock::time_point lastEvent_{};
  std::vector<std::filesystem::path> changed_;
};

} // namespace rtr::playground
