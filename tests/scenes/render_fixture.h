#pragma once
// Shared set-up for image tests: one renderer per backend per test process (the Vulkan one always under
// validation, synchronization validation included), and a check after every test that the renderer
// reported no validation message during it. The CPU backend's list is empty by construction, so the check
// is a no-op there; it runs anyway so both backends go through the same fixture.
//
// Two fixtures:
// - RenderTest: Vulkan only. For the goldens (reviewed lavapipe pictures; the cross-backend suite,
//   tests/cross, compares the CPU backend with them) and for anything the CPU backend cannot draw.
// - BackendRenderTest: a value-parameterised fixture over both backends, for properties whose expected
//   values are worked out independently of any renderer. Instantiate with RTR_ON_BOTH_BACKENDS(Suite);
//   tests are then named Suite.Test/vulkan and Suite.Test/cpu (filter with --gtest_filter='*/cpu').
#include "render/renderer.h"
#include "scene/load.h"
#include "support/golden.h"
#include "support/image_checks.h"
#include "support/paths.h"

#include <gtest/gtest.h>
#include <memory>
#include <ostream>
#include <string>

namespace rtr::render {
// gtest prints a Backend parameter as its name (found by argument-dependent lookup).
void PrintTo(Backend backend, std::ostream* os);
} // namespace rtr::render

namespace rtr::test {

// "vulkan" or "cpu": the parameter's name in test names and in messages.
std::string backendName(render::Backend backend);

class RenderFixture : public ::testing::Test {
protected:
  void SetUp() override;    // gets (creating on first use) the process's renderer for backend()
  void TearDown() override; // no validation message during this test

  virtual render::Backend backend() const = 0;
  render::Renderer& renderer() const { return *renderer_; }
  // "default" -> assets/scenes/default.json, loaded (a test failure if it does not load).
  static scene::Scene loadAsset(const std::string& relativePath);
  // Renders, asserts success and that the picture is not one flat colour.
  Image renderOk(const scene::Scene& s, const render::FrameOptions& f) const;
  // "device (driver, info)" recorded beside each golden.
  std::string provenance() const;

private:
  render::Renderer* renderer_ = nullptr; // owned by the process-wide set (render_fixture.cpp)
};

class RenderTest : public RenderFixture {
protected:
  render::Backend backend() const override { return render::Backend::Vulkan; }
};

class BackendRenderTest : public RenderFixture, public ::testing::WithParamInterface<render::Backend> {
protected:
  render::Backend backend() const override { return GetParam(); }
};

std::string backendParamName(const ::testing::TestParamInfo<render::Backend>& info);

// Runs every TEST_P of `suite` (a BackendRenderTest) on Vulkan and on the CPU reference backend.
#define RTR_ON_BOTH_BACKENDS(suite)                                                                          \
  INSTANTIATE_TEST_SUITE_P(, suite, ::testing::Values(render::Backend::Vulkan, render::Backend::Cpu),        \
                           backendParamName)

// One lit orange cube, turned so three faces show, in the middle of the frame; camera at +Z looking at it.
scene::Scene cubeScene();

// The image-test frame: small, so the suite stays fast on two cores.
inline render::FrameOptions smallFrame(int samples = 1) {
  render::FrameOptions f;
  f.width = 320;
  f.height = 180;
  f.samples = samples;
  return f;
}

} // namespace rtr::test
