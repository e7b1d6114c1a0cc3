#pragma once
// Shared by the playground tests: one validating vk::Context per test suite (every test ends with zero
// validation messages), rendering a Shadertoy source headless, and running the built rtr CLI.
#include "core/image.h"
#include "playground/headless.h"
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

struct CliRun {
  int exitCode = -1;
  std::string out, err;
};
// Runs $RTR_CLI (else buildDir()/rtr) with `args`, capturing exit code, stdout and stderr.
CliRun runCli(const std::vector<std::string>& args);
// A fresh empty folder under testOutputDir()/playground.
std::filesystem::path scratchDir(const std::string& name);
void writeText(const std::filesystem::path& p, const std::string& text);
std::string readBytes(const std::filesystem::path& p);

} // namespace rtr::test
