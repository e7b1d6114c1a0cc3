#include "support/xvfb.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <poll.h>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace rtr::test {

std::string Xvfb::binary() {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const auto p = std::filesystem::path(dir.empty() ? "." : dir) / "Xvfb";
    if (::access(p.c_str(), X_OK) == 0) return p.string();
  }
  return "";
}

std::unique_ptr<Xvfb> Xvfb::start(std::string* why, int width, int height) {
  const std::string bin = binary();
  if (bin.empty()) {
    *why = "Xvfb is not installed (Debian: xvfb)";
    return nullptr;
  }
  int fds[2];
  if (::pipe(fds) != 0) {
    *why = std::string("pipe: ") + std::strerror(errno);
    return nullptr;
  }
  ::fcntl(fds[0], F_SETFD, FD_CLOEXEC); // only the write end goes to Xvfb
  const std::string fd = std::to_string(fds[1]);
  const std::string screen = std::to_string(width) + "x" + std::to_string(height) + "x24";
  std::vector<std::string> args = {bin,    "-displayfd", fd,    "-screen", "0",
                                   screen, "-nolisten",  "tcp", "-noreset"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  std::unique_ptr<Xvfb> x(new Xvfb());
  const int rc = posix_spawn(&x->pid_, bin.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (rc != 0) {
    ::close(fds[0]);
    x->pid_ = -1;
    *why = "cannot start " + bin + ": " + std::strerror(rc);
    return nullptr;
  }
  // Xvfb writes "N\n" once it accepts connections; give it 15 s on a loaded machine.
  std::string number;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  while (number.find('\n') == std::string::npos && std::chrono::steady_clock::now() < deadline) {
    pollfd p{fds[0], POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    char buf[16];
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n <= 0) break; // Xvfb exited
    number.append(buf, size_t(n));
  }
  ::close(fds[0]);
  if (number.find('\n') == std::string::npos) {
    *why = "Xvfb did not report a display within 15 s";
    return nullptr; // the destructor stops it
  }
  x->display_ = ":" + number.substr(0, number.find('\n'));
  return x;
}

Xvfb::~Xvfb() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  int status = 0;
  for (int i = 0; i < 50; ++i) { // up to 5 s, then SIGKILL
    if (::waitpid(pid_, &status, WNOHANG) == pid_) return;
    ::usleep(100000);
  }
  ::kill(pid_, SIGKILL);
  ::waitpid(pid_, &status, 0);
}

ScopedDisplay::ScopedDisplay(const std::optional<std::string>& display) {
  if (const char* d = std::getenv("DISPLAY")) old_ = d;
  if (display)
    ::setenv("DISPLAY", display->c_str(), 1);
  else
    ::unsetenv("DISPLAY");
}

ScopedDisplay::~ScopedDisplay() {
  if (old_)
    ::setenv("DISPLAY", old_->c_str(), 1);
  else
    ::unsetenv("DISPLAY");
}

} // namespace rtr::test
