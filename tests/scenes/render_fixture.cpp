#include "render_fixture.h"

namespace rtr::test {

std::unique_ptr<render::Renderer> RenderTest::renderer_;

void RenderTest::SetUpTestSuite() {
  render::RendererOptions o;
  o.validate = true; // the suite always runs under validation, synchronization validation included
  auto r = render::Renderer::create(o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  renderer_ = std::move(*r);
}

void RenderTest::TearDown() {
  ASSERT_TRUE(renderer_);
  auto messages = renderer_->validationMessages();
  EXPECT_TRUE(messages.empty()) << messages.size() << " validation message(s), first: "
                                << (messages.empty() ? "" : messages.front());
}

scene::Scene RenderTest::loadAsset(const std::string& relativePath) {
  auto s = scene::loadScene(sourceDir() / "assets" / relativePath);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
  return s.ok() ? std::move(*s) : scene::Scene{};
}

Image RenderTest::renderOk(const scene::Scene& s, const render::FrameOptions& f) {
  auto image = renderer_->render(s, f);
  EXPECT_TRUE(image.ok()) << (image.ok() ? "" : image.error().message);
  if (!image.ok()) return {};
  EXPECT_FALSE(looksBlank(*image, 0.02)) << "rendered image is a flat colour";
  return std::move(*image);
}

std::string RenderTest::provenance() {
  const auto& d = renderer_->device();
  return d.deviceName + " (" + d.driverName + ", " + d.driverInfo + ", Vulkan " + d.apiVersion + ")";
}

} // namespace rtr::test
