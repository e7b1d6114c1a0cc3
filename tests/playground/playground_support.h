#pragma once
// Shared by the playground tests: one validating vk::Context per test suite (every test ends with zero
// validation messages) and rendering a Shadertoy source headless. The CLI runner is support/run_cli.h.
#include "core/image.h"
#include "playground/headless.h"
#include "support/run_cli.h" // runCli, scratchDir, writeText, readBytes
#include "vk/context.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <memory>
#include <string>
#include <vector>

namespace rtr::test {

class PlaygroundVkTest : public ::testing::Test {
protected:
  static void SetUpTestSuite();
  static void TearDownTestSuite();
  void SetUp() override;
  void TearDown() override;
  static vk::Context& ctx() { return *ctx_; }

  // Compiles `source` (a mainImage) and returns the last frame of `clock` in a `format` target; a compile
  // or render failure is a test failure and returns an empty image.
  static Image render(const std::string& source, const playground::HeadlessClock& clock,
                      gfx::ColorFormat format = gfx::ColorFormat::RGBA16_SFLOAT);

private:
  static std::unique_ptr<vk::Context> ctx_;
  static std::string createError_;
  size_t messagesBefore_ = 0;
};

} // namespace rtr::test
