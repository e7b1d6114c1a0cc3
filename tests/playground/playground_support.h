#pragma once
// Shared by the playground tests: the Vulkan tests' fixture (support/vk_fixture.h: one validating
// vk::Context per suite, every test ends with zero validation messages) and rendering a Shadertoy source
// headless. The CLI runner is support/run_cli.h.
#include "core/image.h"
#include "playground/headless.h"
#include "support/run_cli.h" // runCli, scratchDir, writeText, readBytes
#include "support/vk_fixture.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <memory>
#include <string>
#include <vector>

namespace rtr::test {

class PlaygroundVkTest : public VkTest {
protected:
  // Compiles `source` (a mainImage) and returns the last frame of `clock` in a `format` target; a compile
  // or render failure is a test failure and returns an empty image.
  static Image render(const std::string& source, const playground::HeadlessClock& clock,
                      gfx::ColorFormat format = gfx::ColorFormat::RGBA16_SFLOAT);
};

} // namespace rtr::test
