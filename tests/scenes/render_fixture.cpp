#include "render_fixture.h"

#include "scene/meshes.h"

#include <array>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>

namespace rtr::render {
void PrintTo(Backend backend, std::ostream* os) {
  *os << test::backendName(backend);
}
} // namespace rtr::render

namespace rtr::test {
namespace {

// The process's renderers, created on first use (a run filtered to one backend never creates the other)
// and destroyed by a gtest environment after the last test, while the Vulkan loader is still alive.
struct BackendSlot {
  std::unique_ptr<render::Renderer> renderer;
  std::optional<std::string> error; // creation failed: every test of this backend fails with this line
  size_t reportedMessages = 0;      // validation messages already blamed on an earlier test
};

std::array<BackendSlot, 2>& slots() {
  static std::array<BackendSlot, 2> s;
  return s;
}

BackendSlot& slot(render::Backend b) {
  return slots()[b == render::Backend::Vulkan ? 0 : 1];
}

class RenderersEnvironment : public ::testing::Environment {
public:
  void TearDown() override {
    for (auto& s : slots()) s.renderer.reset();
  }
};

[[maybe_unused]] ::testing::Environment* const kEnvironment =
    ::testing::AddGlobalTestEnvironment(new RenderersEnvironment);

} // namespace

std::string backendName(render::Backend backend) {
  return backend == render::Backend::Vulkan ? "vulkan" : "cpu";
}

std::string backendParamName(const ::testing::TestParamInfo<render::Backend>& info) {
  return backendName(info.param);
}

void RenderFixture::SetUp() {
  BackendSlot& s = slot(backend());
  if (!s.renderer && !s.error) {
    render::RendererOptions o;
    o.backend = backend();
    o.validate = true; // Vulkan: always under validation, synchronization validation included
    auto r = render::Renderer::create(o);
    if (r.ok())
      s.renderer = std::move(*r);
    else
      s.error = r.error().message;
  }
  ASSERT_TRUE(s.renderer) << backendName(backend()) << " renderer: " << *s.error;
  renderer_ = s.renderer.get();
}

void RenderFixture::TearDown() {
  if (!renderer_) return; // SetUp failed and said why
  BackendSlot& s = slot(backend());
  const auto messages = renderer_->validationMessages();
  const size_t before = s.reportedMessages;
  s.reportedMessages = messages.size();
  EXPECT_LE(messages.size(), before) << messages.size() - before
                                     << " validation message(s) during this test, first: "
                                     << (messages.size() > before ? messages[before] : "");
}

scene::Scene cubeScene() {
  scene::Scene s;
  s.meshes.push_back(scene::makeCube(1.0f));
  scene::Material m;
  m.baseColor = {0.9f, 0.5f, 0.2f, 1.0f};
  s.materials.push_back(m);
  scene::Object o;
  o.mesh = 0;
  o.material = 0;
  o.transforms = {glm::rotate(glm::mat4(1.0f), 0.6f, glm::vec3(0.3f, 1.0f, 0.1f))};
  s.objects.push_back(o);
  scene::Camera c;
  c.cameraToWorld = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 4));
  s.cameras.push_back(c);
  return s;
}

scene::Scene RenderFixture::loadAsset(const std::string& relativePath) {
  auto s = scene::loadScene(sourceDir() / "assets" / relativePath);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
  return s.ok() ? std::move(*s) : scene::Scene{};
}

Image RenderFixture::renderOk(const scene::Scene& s, const render::FrameOptions& f) const {
  auto image = renderer_->render(s, f);
  EXPECT_TRUE(image.ok()) << backendName(backend()) << ": " << (image.ok() ? "" : image.error().message);
  if (!image.ok()) return {};
  EXPECT_FALSE(looksBlank(*image, 0.02)) << "rendered image is a flat colour";
  return std::move(*image);
}

std::string RenderFixture::provenance() const {
  const auto& d = renderer_->device();
  return d.deviceName + " (" + d.driverName + ", " + d.driverInfo + ", Vulkan " + d.apiVersion + ")";
}

} // namespace rtr::test
