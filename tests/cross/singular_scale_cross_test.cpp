// Singular model matrices (issue 12): a zero scale on one axis flattens a sphere into a disc, a zero scale
// on all three collapses it to a point. Normals go through core's normal matrix (the adjoint's transpose,
// no inverse), so both backends must render such objects with no NaN anywhere. Rendered into a float
// target (RGBA16_SFLOAT keeps a NaN as NaN; an 8-bit target would hide it as 0) by the Vulkan backend
// (lavapipe, under validation) and by the CPU reference, in every shading frequency, instanced beside an
// ordinary sphere. Checks, per case: every stored value finite; the backends agree within the
// cross-backend rule (2/255 on >= 99.9 % of pixels); the flattened disc shows as a lit surface facing +y
// (its pixels are not the clear colour and brighter than ambient alone); a fully collapsed instance draws
// nothing (the frame equals the one without it, exactly, on each backend).
#include "core/image_io.h"
#include "core/transform.h"
#include "render/renderer.h"
#include "scene/meshes.h"
#include "support/golden.h"
#include "support/image_checks.h"
#include "support/paths.h"

#include <cmath>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <memory>
#include <string>

namespace rtr::test {
namespace {

namespace fs = std::filesystem;

struct Backends {
  std::unique_ptr<render::Renderer> vulkan, cpu;
};

Backends& backends() {
  static Backends b = [] {
    Backends out;
    render::RendererOptions o;
    o.validate = true;
    if (auto v = render::Renderer::create(o)) out.vulkan = std::move(*v);
    o.backend = render::Backend::Cpu;
    if (auto c = render::Renderer::create(o)) out.cpu = std::move(*c);
    return out;
  }();
  return b;
}

const glm::vec4 kClear(1.0f, 0.0f, 1.0f, 1.0f); // magenta: no lit surface here has it

// A sphere at x = -0.8 drawn as it is, and one at x = +0.8 under `scale` (seen from above at an angle,
// so the disc that a zero y scale makes is in view), both instances of one draw. Default light (from
// above), no ambient, so a pixel of the disc is lit only through its normal.
scene::Scene scaledPair(const glm::vec3& scale, scene::ShadingFrequency frequency, bool withScaled = true) {
  scene::Scene s;
  s.meshes.push_back(scene::makeUvSphere(0.6f, 32, 16));
  scene::Material m;
  m.baseColor = {0.8f, 0.5f, 0.3f, 1.0f};
  m.specular = glm::vec3(0.2f);
  m.shininess = 24.0f;
  m.shading = frequency;
  s.materials.push_back(m);
  scene::Object o;
  o.mesh = 0;
  o.material = 0;
  o.transforms = {translation({-0.8f, 0.0f, 0.0f})};
  if (withScaled) o.transforms.push_back(translation({0.8f, 0.0f, 0.0f}) * rotationY(0.4f) * scaling(scale));
  s.objects.push_back(o);
  scene::Camera c;
  c.cameraToWorld = glm::inverse(glm::lookAt(glm::vec3(0, 2.2f, 2.6f), glm::vec3(0), glm::vec3(0, 1, 0)));
  s.cameras.push_back(c);
  s.ambient = glm::vec3(0.0f);
  return s;
}

render::FrameOptions floatFrame() {
  render::FrameOptions f;
  f.width = 240;
  f.height = 160;
  f.format = gfx::ColorFormat::RGBA16_SFLOAT;
  f.clear = kClear;
  return f;
}

// Number of stored values (all channels) that are NaN or infinite.
long nonFinite(const Image& im) {
  long n = 0;
  for (float v : im.f32) n += !std::isfinite(v);
  return n;
}

Image render(render::Renderer& r, const scene::Scene& s, const std::string& what) {
  auto image = r.render(s, floatFrame());
  EXPECT_TRUE(image.ok()) << what << ": " << (image.ok() ? "" : image.error().message);
  if (!image.ok()) return {};
  EXPECT_EQ(image->type, PixelType::F32) << what;
  return std::move(*image);
}

struct Case {
  const char* name;
  glm::vec3 scale;
  scene::ShadingFrequency frequency;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

class SingularScale : public ::testing::TestWithParam<Case> {};

const char* frequencyName(scene::ShadingFrequency f) {
  return f == scene::ShadingFrequency::Flat      ? "flat"
         : f == scene::ShadingFrequency::Gouraud ? "gouraud"
                                                 : "phong";
}

TEST_P(SingularScale, RendersWithoutNaNAndTheBackendsAgree) {
  Backends& b = backends();
  ASSERT_TRUE(b.vulkan && b.cpu) << "a backend could not be created";
  const Case& c = GetParam();
  const scene::Scene s = scaledPair(c.scale, c.frequency);
  const std::string label = std::string("singular-scale/") + c.name + "-" + frequencyName(c.frequency);
  const Image vk = render(*b.vulkan, s, label + " vulkan");
  const Image cpu = render(*b.cpu, s, label + " cpu");
  ASSERT_FALSE(vk.empty());
  ASSERT_FALSE(cpu.empty());
  EXPECT_EQ(nonFinite(vk), 0) << "vulkan: non-finite stored values";
  EXPECT_EQ(nonFinite(cpu), 0) << "cpu: non-finite stored values";
  EXPECT_FALSE(looksBlank(vk, 0.02));
  EXPECT_TRUE(imagesMatch(vk, cpu, label, GoldenRule{2.0 / 255, 0.001}));
  const fs::path dir = testOutputDir() / "singular-scale"; // to look at (PNG: sRGB-encoded)
  fs::create_directories(dir);
  EXPECT_TRUE(writeImage(dir / (label.substr(label.find('/') + 1) + "-vulkan.png"), vk).ok());
  EXPECT_TRUE(writeImage(dir / (label.substr(label.find('/') + 1) + "-cpu.png"), cpu).ok());
  EXPECT_TRUE(b.vulkan->validationMessages().empty()) << b.vulkan->validationMessages().front();

  // The scaled instance's half of the frame (x >= width/2 holds only it: the plain sphere ends left of the
  // centre). A disc (one zero axis) covers pixels and is lit from above through normals ±y, on both
  // backends; a point (all zero) covers none.
  const glm::vec3 toLight = glm::normalize(glm::vec3(0.4f, 1.0f, 0.6f)); // render::defaultLight()
  for (const Image* im : {&vk, &cpu}) {
    const char* who = im == &vk ? "vulkan" : "cpu";
    long covered = 0, lit = 0;
    for (int y = 0; y < im->height; ++y)
      for (int x = im->width / 2; x < im->width; ++x) {
        const float r = im->channel(x, y, 0);
        covered += r != kClear.r || im->channel(x, y, 1) != kClear.g || im->channel(x, y, 2) != kClear.b;
        // K_d·E·cos θ_i for n = +y: c_diff/π · π · l_y (the default light's irradiance is π).
        lit += std::abs(r - 0.8f * toLight.y) < 0.15f;
      }
    if (c.scale == glm::vec3(0.0f)) {
      EXPECT_EQ(covered, 0) << who << ": a fully collapsed instance drew pixels";
    } else {
      EXPECT_GT(covered, 1500) << who << ": the disc is missing";
      EXPECT_GT(lit, covered * 3 / 4) << who << ": the disc is not lit like a surface facing +y";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    , SingularScale,
    ::testing::Values(Case{"flatY", {1.0f, 0.0f, 1.0f}, scene::ShadingFrequency::Phong},
                      Case{"flatY", {1.0f, 0.0f, 1.0f}, scene::ShadingFrequency::Gouraud},
                      Case{"flatY", {1.0f, 0.0f, 1.0f}, scene::ShadingFrequency::Flat},
                      Case{"zero", {0.0f, 0.0f, 0.0f}, scene::ShadingFrequency::Phong},
                      Case{"zero", {0.0f, 0.0f, 0.0f}, scene::ShadingFrequency::Gouraud}),
    [](const ::testing::TestParamInfo<Case>& info) {
      return std::string(info.param.name) + "_" + frequencyName(info.param.frequency);
    });

// A collapsed instance contributes nothing: the frame is the one without it, value for value.
TEST(SingularScaleCollapsed, AFullyZeroScaleDrawsNothing) {
  Backends& b = backends();
  ASSERT_TRUE(b.vulkan && b.cpu) << "a backend could not be created";
  for (render::Renderer* r : {b.vulkan.get(), b.cpu.get()}) {
    const std::string who = r == b.vulkan.get() ? "vulkan" : "cpu";
    const Image with = render(*r, scaledPair(glm::vec3(0.0f), scene::ShadingFrequency::Phong), who);
    const Image without = render(*r, scaledPair(glm::vec3(0.0f), scene::ShadingFrequency::Phong, false), who);
    ASSERT_FALSE(with.empty());
    EXPECT_EQ(nonFinite(with), 0) << who;
    EXPECT_TRUE(with.f32 == without.f32) << who << ": the collapsed instance changed the frame";
  }
  EXPECT_TRUE(b.vulkan->validationMessages().empty()) << b.vulkan->validationMessages().front();
}

} // namespace
} // namespace rtr::test
