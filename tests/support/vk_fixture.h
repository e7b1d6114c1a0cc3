#pragma once
// Shared set-up for the Vulkan backend tests: one vk::Context per test suite, on the default device
// (lavapipe here) with validation on, synchronization validation included. Every test ends with zero
// validation messages (TearDown), so a test that provokes one fails even when its own checks pass.
#include "vk/context.h"

#include <gtest/gtest.h>
#include <memory>
#include <string>

namespace rtr::test {

// Vulkan's loader and Mesa want XDG_RUNTIME_DIR; ctest does not set it. When unset, point it at a fresh
// private (0700) directory under /tmp.
void ensureXdgRuntimeDir();

class VkTest : public ::testing::Test {
protected:
  static void SetUpTestSuite();
  static void TearDownTestSuite();
  void SetUp() override;
  void TearDown() override;

  static vk::Context& ctx() { return *ctx_; }
  static bool haveContext() { return ctx_ != nullptr; }
  // Messages recorded since this test started (earlier tests' messages are reported by their own TearDown).
  std::vector<std::string> newMessages() const;
  // "N validation message(s), first: ..." for failure output.
  static std::string describe(const std::vector<std::string>& messages);

private:
  static std::unique_ptr<vk::Context> ctx_;
  static std::string createError_;
  size_t messagesBefore_ = 0;
};

} // namespace rtr::test
