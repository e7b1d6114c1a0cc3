#pragma once
// Shared set-up for image tests: one validating Vulkan renderer per test process, and a check after
// every test that the validation layer (with synchronization validation) reported nothing.
#include "render/renderer.h"
#include "scene/load.h"
#include "support/golden.h"
#include "support/image_checks.h"
#include "support/paths.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace rtr::test {

class RenderTest : public ::testing::Test {
protected:
  static void SetUpTestSuite();
  static void TearDownTestSuite() { renderer_.reset(); }
  void TearDown() override;

  static render::Renderer& renderer() { return *renderer_; }
  // "default" -> assets/scenes/default.json, loaded (a test failure if it does not load).
  static scene::Scene loadAsset(const std::string& relativePath);
  // Renders, asserts success and that the picture is not one flat colour.
  static Image renderOk(const scene::Scene& s, const render::FrameOptions& f);
  // "device (driver, info)" recorded beside each golden.
  static std::string provenance();

private:
  static std::unique_ptr<render::Renderer> renderer_;
};

// The image-test frame: small, so the suite stays fast on two cores.
inline render::FrameOptions smallFrame(int samples = 1) {
  render::FrameOptions f;
  f.width = 320;
  f.height = 180;
  f.samples = samples;
  return f;
}

} // namespace rtr::test
