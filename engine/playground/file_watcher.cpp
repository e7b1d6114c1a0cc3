#include "playground/file_watcher.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/inotify.h>
#include <unistd.h>

namespace rtr::playground {
namespace {

constexpr uint32_t kMask = IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_DELETE | IN_MOVED_FROM;

using Clock = std::chrono::steady_clock;

} // namespace

Result<std::unique_ptr<FileWatcher>> FileWatcher::create(const FileWatcherOptions& options) {
  std::unique_ptr<FileWatcher> w(new FileWatcher());
  w->options_ = options;
  w->inotify_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (w->inotify_ < 0) return makeError(std::string("cannot watch files: inotify: ") + std::strerror(errno));
  w->wake_ = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (w->wake_ < 0) return makeError(std::string("cannot watch files: eventfd: ") + std::strerror(errno));
  return w;
}

FileWatcher::~FileWatcher() {
  if (inotify_ >= 0) close(inotify_); // also drops every watch
  if (wake_ >= 0) close(wake_);
}

Result<void> FileWatcher::setFiles(const std::vector<std::filesystem::path>& files) {
  std::map<std::filesystem::path, std::set<std::string>> wanted; // directory -> names
  for (const auto& f : files) {
    const std::filesystem::path abs = std::filesystem::absolute(f).lexically_normal();
    wanted[abs.parent_path()].insert(abs.filename().string());
  }
  std::map<int, std::filesystem::path> dirs;
  std::map<int, std::set<std::string>> names;
  std::string firstError;
  for (const auto& [dir, set] : wanted) {
    const int wd = inotify_add_watch(inotify_, dir.c_str(), kMask);
    if (wd < 0) {
      if (firstError.empty()) firstError = dir.string() + ": cannot watch: " + std::strerror(errno);
      continue;
    }
    dirs[wd] = dir;
    names[wd].insert(set.begin(), set.end()); // two paths of one directory share its descriptor
  }
  for (const auto& [wd, dir] : dirs_)
    if (!dirs.count(wd)) inotify_rm_watch(inotify_, wd);
  dirs_ = std::move(dirs);
  names_ = std::move(names);
  if (!firstError.empty()) return makeError(firstError);
  return {};
}

void FileWatcher::drainEvents() {
  alignas(inotify_event) char buffer[16 * 1024];
  for (;;) {
    const ssize_t n = read(inotify_, buffer, sizeof buffer);
    if (n <= 0) return; // EAGAIN: the queue is empty (other errors: nothing more to read either)
    for (ssize_t at = 0; at < n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(buffer + at);
      at += ssize_t(sizeof(inotify_event) + e->len);
      if (e->mask & IN_Q_OVERFLOW) { // events were lost: take every watched file as changed
        for (const auto& [wd, set] : names_)
          for (const auto& name : set) pendingFiles_.insert(dirs_[wd] / name);
        pending_ = true;
        lastEvent_ = Clock::now();
        continue;
      }
      if (e->mask & IN_IGNORED) { // the directory went away (or was unwatched)
        dirs_.erase(e->wd);
        names_.erase(e->wd);
        continue;
      }
      if (e->len == 0) continue;
      auto it = names_.find(e->wd);
      if (it == names_.end()) continue;
      const std::string name(e->name); // NUL-padded to e->len
      if (!it->second.count(name)) continue;
      pendingFiles_.insert(dirs_[e->wd] / name);
      pending_ = true;
      lastEvent_ = Clock::now();
    }
  }
}

bool FileWatcher::takeIfDue(Clock::time_point now) {
  if (!pending_ || now - lastEvent_ < options_.debounce) return false;
  changed_.assign(pendingFiles_.begin(), pendingFiles_.end());
  pendingFiles_.clear();
  pending_ = false;
  return true;
}

bool FileWatcher::poll() {
  drainEvents();
  return takeIfDue(Clock::now());
}

bool FileWatcher::wait(std::chrono::milliseconds timeout) {
  const Clock::time_point deadline = Clock::now() + timeout;
  for (;;) {
    drainEvents();
    const Clock::time_point now = Clock::now();
    if (takeIfDue(now)) return true;
    if (now >= deadline) return false;
    const Clock::time_point until = pending_ ? std::min(deadline, lastEvent_ + options_.debounce) : deadline;
    const auto ms = std::chrono::ceil<std::chrono::milliseconds>(until - now).count();
    pollfd fds[2] = {{inotify_, POLLIN, 0}, {wake_, POLLIN, 0}};
    const int r = ::poll(fds, 2, int(std::clamp<long long>(ms, 0, 1 << 30)));
    if (r < 0 && errno != EINTR) return false;
    if (r > 0 && (fds[1].revents & POLLIN)) {
      uint64_t count = 0;
      [[maybe_unused]] const ssize_t got = read(wake_, &count, sizeof count);
      drainEvents();
      return takeIfDue(Clock::now());
    }
  }
}

void FileWatcher::interrupt() {
  const uint64_t one = 1;
  [[maybe_unused]] const ssize_t put = write(wake_, &one, sizeof one);
}

} // namespace rtr::playground
