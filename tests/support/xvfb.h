#pragma once
// A private X server for window tests: Xvfb started with -displayfd (it picks a free display number and
// writes it to a pipe, so parallel test processes never collide) and stopped (SIGTERM, then reaped) with
// the object. Child processes see it through DISPLAY, which ScopedDisplay sets in this process.
// Limits: no window manager (windows get exactly the size asked for; minimise does not happen).
#include <memory>
#include <optional>
#include <string>
#include <sys/types.h>

namespace rtr::test {

class Xvfb {
public:
  // Path of the Xvfb binary from PATH, or "" when it is not installed (tests skip, saying so).
  static std::string binary();
  // Starts a server with one screen of width x height x 24; nullptr and *why set on failure.
  static std::unique_ptr<Xvfb> start(std::string* why, int width = 1920, int height = 1080);
  ~Xvfb();
  Xvfb(const Xvfb&) = delete;
  Xvfb& operator=(const Xvfb&) = delete;

  const std::string& display() const { return display_; } // ":N"

private:
  Xvfb() = default;
  pid_t pid_ = -1;
  std::string display_;
};

// Sets DISPLAY for the scope (child processes inherit it); nullopt unsets it. Restores the old value.
class ScopedDisplay {
public:
  explicit ScopedDisplay(const std::optional<std::string>& display);
  ~ScopedDisplay();
  ScopedDisplay(const ScopedDisplay&) = delete;
  ScopedDisplay& operator=(const ScopedDisplay&) = delete;

private:
  std::optional<std::string> old_;
};

} // namespace rtr::test
