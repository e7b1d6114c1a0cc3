#include "full_pipeline_support.h"

#include "support/run_cli.h"

#include <cstdlib>
#include <sys/stat.h>
#include <unistd.h>

namespace rtr::test {

std::unique_ptr<render::Renderer> FullPipelineTest::renderer_;
std::string FullPipelineTest::createError_;

void FullPipelineTest::SetUpTestSuite() {
  if (renderer_) return;
  // Vulkan's loader and Mesa want XDG_RUNTIME_DIR; ctest does not set it.
  if (const char* x = std::getenv("XDG_RUNTIME_DIR"); !x || !*x) {
    char dir[] = "/tmp/rtr-fulltests-XXXXXX";
    if (mkdtemp(dir)) {
      chmod(dir, 0700);
      setenv("XDG_RUNTIME_DIR", dir, 1);
    }
  }
  render::RendererOptions options;
  options.validate = true;
  auto r = render::Renderer::create(options);
  if (!r) {
    createError_ = r.error().message;
    return;
  }
  renderer_ = std::move(*r);
}

void FullPipelineTest::TearDownTestSuite() {
  renderer_.reset();
}

void FullPipelineTest::SetUp() {
  ASSERT_TRUE(renderer_) << "render::Renderer::create with validation failed: " << createError_;
  messagesBefore_ = renderer_->validationMessages().size();
}

void FullPipelineTest::TearDown() {
  if (!renderer_) return;
  const auto all = renderer_->validationMessages();
  EXPECT_EQ(all.size(), messagesBefore_) << "validation: " << (all.empty() ? "" : all.back());
}

Image FullPipelineTest::renderEffect(const std::filesystem::path& effectFile, int width, int height,
                                     const std::string& mesh) {
  playground::EffectSubject subject;
  subject.mesh = mesh;
  playground::EffectPlayer player(*renderer_, effectFile, subject);
  const auto load = player.reload();
  EXPECT_TRUE(load.ok) << load.message;
  if (!load.ok) return {};
  render::FrameOptions frame;
  frame.width = width;
  frame.height = height;
  auto image = player.render(frame);
  EXPECT_TRUE(image) << (image ? "" : image.error().message);
  return image ? *image : Image{};
}

std::string fragmentShader(const std::string& body) {
  return "#version 450\n#include \"lib/shading.glsl\"\n#include \"lib/interface.glsl\"\nlayout(location = 0) "
         "out vec4 outColor;\n"
         "void main() {\n" +
         body + "\n}\n";
}

std::string plainVertexShader() {
  return "#version 450\n#include \"lib/shading.glsl\"\n#include \"lib/interface.glsl\"\n#include "
         "\"lib/vertex_inputs.glsl\"\n"
         "layout(location = 0) in vec3 inPosition;\n"
         "void main() { gl_Position = frame.viewProj * (inModel * vec4(inPosition, 1.0)); }\n";
}

std::filesystem::path writeEffect(const std::filesystem::path& dir, const std::string& name,
                                  const std::string& stateJson, const std::string& fragmentBody) {
  writeText(dir / (name + ".vert.glsl"), plainVertexShader());
  writeText(dir / (name + ".frag.glsl"), fragmentShader(fragmentBody));
  const auto json = dir / (name + ".json");
  writeText(json, "{\"vertex\": \"" + name + ".vert.glsl\", \"fragment\": \"" + name +
                      ".frag.glsl\", \"state\": " + stateJson + "}\n");
  return json;
}

} // namespace rtr::test
