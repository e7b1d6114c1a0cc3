#pragma once
// Shared by the full-pipeline tests: one validating render::Renderer per test suite (every test ends with
// zero new validation messages) and helpers to write small effects into a scratch folder.
#include "core/image.h"
#include "playground/full_pipeline.h"
#include "render/renderer.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <memory>
#include <string>

namespace rtr::test {

class FullPipelineTest : public ::testing::Test {
protected:
  static void SetUpTestSuite();
  static void TearDownTestSuite();
  void SetUp() override;
  void TearDown() override;
  static render::Renderer& renderer() { return *renderer_; }

  // Loads `effectFile` on `mesh` and renders one frame (sRGB target, 1 sample); a load or render failure
  // is a test failure and returns an empty image.
  static Image renderEffect(const std::filesystem::path& effectFile, int width, int height,
                            const std::string& mesh = "sphere");

private:
  static std::unique_ptr<render::Renderer> renderer_;
  static std::string createError_;
  size_t messagesBefore_ = 0;
};

// A fragment shader that writes `body` (GLSL statements setting outColor) with the engine interface.
std::string fragmentShader(const std::string& body);
// A vertex shader: world position through frame.viewProj, nothing else.
std::string plainVertexShader();
// Writes name.json (with the given "state" object text) plus name.vert.glsl/name.frag.glsl into `dir`;
// returns the JSON's path.
std::filesystem::path writeEffect(const std::filesystem::path& dir, const std::string& name,
                                  const std::string& stateJson, const std::string& fragmentBody);

} // namespace rtr::test
