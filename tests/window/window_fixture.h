#pragma once
// One private Xvfb per test suite (tests/support/xvfb.h), DISPLAY pointing at it while a test runs.
// Tests skip, naming the reason, only when the Xvfb binary is missing; a server that fails to start fails.
#include "support/xvfb.h"

#include <gtest/gtest.h>
#include <memory>
#include <optional>

namespace rtr::test {

class XvfbSuite : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    if (Xvfb::binary().empty()) return;
    server_ = Xvfb::start(&why_);
  }
  static void TearDownTestSuite() { server_.reset(); }
  void SetUp() override {
    if (Xvfb::binary().empty()) GTEST_SKIP() << "Xvfb is not installed (Debian package xvfb)";
    ASSERT_TRUE(server_) << why_;
    display_.emplace(server_->display());
  }
  void TearDown() override { display_.reset(); }

  static inline std::unique_ptr<Xvfb> server_;
  static inline std::string why_;
  std::optional<ScopedDisplay> display_;
};

} // namespace rtr::test
