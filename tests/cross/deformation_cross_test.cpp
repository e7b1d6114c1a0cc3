// Cross-backend check of vertex blending (note §4.4) and morphing (§4.5): scenes built here that exercise
// every deforming variant - a twisted and bent tube skinned with LBS and with DQS, and a sphere morphed by
// three targets with mixed (one negative) weights, skinned too - in every shading frequency, rendered by the
// Vulkan backend (under validation) and by the CPU reference, whose vertex twin reads the same packed
// buffers. Rules as for the demo scenes (cross_backend_test.cpp): at 1 sample colours within 2/255 on
// >= 99.9 % of pixels and the same coverage; at 4 samples at most 0.1 % of pixels over 8/255.
#include "render/renderer.h"
#include "scene/meshes.h"
#include "support/golden.h"
#include "support/image_checks.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <memory>
#include <string>

namespace rtr::test {
namespace {

constexpr float kPi = 3.14159265358979f;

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

// A tube along x (radius 0.25, from -1 to 1, 17 rings of 24 vertices) on three joints at x = -1, 0, 1:
// joint 1 twists by 60° about x and bends by 30° about z, joint 2 twists by -60° and bends by 60°, each
// turning about its own position. Weights blend the two nearest joints linearly.
scene::Mesh tube() {
  scene::Mesh m;
  m.name = "tube";
  const int rings = 17, segments = 24;
  for (int i = 0; i < rings; ++i)
    for (int s = 0; s < segments; ++s) {
      const float a = 2.0f * kPi * float(s) / float(segments), x = -1.0f + 2.0f * float(i) / float(rings - 1);
      gfx::Vertex v;
      v.position = {x, 0.25f * std::cos(a), 0.25f * std::sin(a)};
      v.normal = {0.0f, std::cos(a), std::sin(a)};
      m.vertices.push_back(v);
      const float t = x < 0.0f ? x + 1.0f : x; // position between the bracketing joints
      const uint16_t j0 = x < 0.0f ? 0 : 1;
      m.joints.push_back({j0, uint16_t(j0 + 1), 0, 0});
      m.weights.push_back({1.0f - t, t, 0.0f, 0.0f});
    }
  for (int i = 0; i + 1 < rings; ++i)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = uint32_t(i * segments + s), b = uint32_t(i * segments + (s + 1) % segments);
      m.indices.insert(m.indices.end(),
                       {a, b, b + uint32_t(segments), a, b + uint32_t(segments), a + uint32_t(segments)});
    }
  scene::computeBounds(m);
  return m;
}

glm::mat4 aboutPoint(glm::vec3 p, float twist, float bend) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), p);
  m = glm::rotate(m, bend, glm::vec3(0, 0, 1));
  m = glm::rotate(m, twist, glm::vec3(1, 0, 0));
  return glm::translate(m, -p);
}

scene::Scene deformationScene(scene::SkinningMethod method, scene::ShadingFrequency frequency) {
  scene::Scene s;
  scene::Material m;
  m.baseColor = {0.7f, 0.5f, 0.3f, 1.0f};
  m.specular = glm::vec3(0.2f);
  m.shading = frequency;
  m.doubleSided = true;
  s.materials.push_back(m);

  s.meshes.push_back(tube());
  scene::Skin skin;
  skin.name = "tube";
  skin.jointMatrices = {aboutPoint({-1, 0, 0}, 0.0f, 0.0f), aboutPoint({0, 0, 0}, kPi / 3, kPi / 6),
                        aboutPoint({1, 0, 0}, -kPi / 3, kPi / 3)};
  // Joint 2's bend is about its own position: chain it after joint 1 so the tube stays connected.
  skin.jointMatrices[2] = skin.jointMatrices[1] * skin.jointMatrices[2];
  for (auto& j : skin.jointMatrices) j = glm::translate(glm::mat4(1.0f), glm::vec3(-0.6f, 0.1f, 0.0f)) * j;
  s.skins.push_back(skin);
  scene::Object tubeObject;
  tubeObject.name = "tube";
  tubeObject.mesh = 0;
  tubeObject.material = 0;
  tubeObject.skin = 0;
  tubeObject.skinning = method;
  s.objects.push_back(tubeObject);

  scene::Mesh ball = scene::makeUvSphere(0.4f, 24, 12);
  scene::addProjectedMorphTarget(ball, scene::MorphShape::Cube, 0.6f);
  scene::MorphTarget squash, shift;
  for (const auto& v : ball.vertices) {
    squash.position.push_back({0.0f, -0.3f * v.position.y, 0.15f * v.position.z});
    squash.normal.push_back({0.0f, 0.5f * v.normal.y, 0.0f});
    shift.position.push_back({0.2f * v.position.y, 0.0f, 0.0f});
  }
  ball.morphTargets.push_back(squash);
  ball.morphTargets.push_back(shift);
  for (size_t v = 0; v < ball.vertices.size(); ++v) {
    ball.joints.push_back({0, 1, 0, 0});
    ball.weights.push_back({0.75f, 0.25f, 0.0f, 0.0f});
  }
  s.meshes.push_back(ball);
  scene::Skin ballSkin;
  ballSkin.jointMatrices = {
      glm::translate(glm::mat4(1.0f), glm::vec3(1.1f, -0.2f, 0.0f)),
      glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(1.1f, 0.2f, 0.0f)), 0.8f, glm::vec3(0, 1, 0))};
  s.skins.push_back(ballSkin);
  scene::Object ballObject;
  ballObject.name = "ball";
  ballObject.mesh = 1;
  ballObject.material = 0;
  ballObject.skin = 1;
  ballObject.skinning = method;
  ballObject.morphWeights = {0.6f, 0.8f, -0.5f};
  s.objects.push_back(ballObject);

  scene::Camera c;
  c.cameraToWorld =
      glm::inverse(glm::lookAt(glm::vec3(0.3f, 1.2f, 3.2f), glm::vec3(0.2f, 0, 0), glm::vec3(0, 1, 0)));
  s.cameras.push_back(c);
  scene::DirectionalLight l;
  l.toLight = glm::normalize(glm::vec3(0.2f, 0.6f, 1.0f));
  l.irradiance = glm::vec3(3.0f);
  s.lights.push_back(l);
  return s;
}

bool isClear(const Image& im, int x, int y) {
  return im.u8[im.index(x, y, 0)] == 255 && im.u8[im.index(x, y, 1)] == 0 && im.u8[im.index(x, y, 2)] == 255;
}

struct DeformParam {
  scene::SkinningMethod method;
  scene::ShadingFrequency frequency;
  int samples;
};

class DeformationCrossBackend : public ::testing::TestWithParam<DeformParam> {};

TEST_P(DeformationCrossBackend, CpuMatchesVulkan) {
  const DeformParam& p = GetParam();
  Backends& b = backends();
  ASSERT_TRUE(b.vulkan && b.cpu) << "a backend failed to start";
  const scene::Scene s = deformationScene(p.method, p.frequency);
  render::FrameOptions f;
  f.width = 320;
  f.height = 180;
  f.samples = p.samples;
  f.clear = glm::vec4(1.0f, 0.0f, 1.0f, 1.0f);
  const size_t before = b.vulkan->validationMessages().size();
  auto vk = b.vulkan->render(s, f);
  ASSERT_TRUE(vk.ok()) << vk.error().message;
  auto cpu = b.cpu->render(s, f);
  ASSERT_TRUE(cpu.ok()) << cpu.error().message;
  const auto messages = b.vulkan->validationMessages();
  EXPECT_EQ(messages.size(), before) << (messages.size() > before ? messages[before] : "");
  ASSERT_FALSE(looksBlank(*vk, 0.02)) << "the Vulkan image is one flat colour";

  GoldenRule rule;
  if (p.samples == 4) rule = {8.0 / 255, 0.001};
  EXPECT_TRUE(imagesMatch(*vk, *cpu, "cross/deformation", rule));
  if (p.samples == 1) {
    long oneSided = 0;
    for (int y = 0; y < vk->height; ++y)
      for (int x = 0; x < vk->width; ++x) oneSided += isClear(*vk, x, y) != isClear(*cpu, x, y);
    EXPECT_EQ(oneSided, 0) << "pixels covered on one backend only";
  }
}

std::vector<DeformParam> params() {
  std::vector<DeformParam> out;
  for (auto m : {scene::SkinningMethod::Linear, scene::SkinningMethod::DualQuaternion})
    for (auto fr :
         {scene::ShadingFrequency::Flat, scene::ShadingFrequency::Gouraud, scene::ShadingFrequency::Phong})
      out.push_back({m, fr, 1});
  out.push_back({scene::SkinningMethod::DualQuaternion, scene::ShadingFrequency::Phong, 4});
  return out;
}

std::string paramName(const ::testing::TestParamInfo<DeformParam>& i) {
  static const char* const kFrequency[] = {"flat", "gouraud", "phong"};
  return std::string(i.param.method == scene::SkinningMethod::Linear ? "lbs_" : "dqs_") +
         kFrequency[int(i.param.frequency)] + (i.param.samples == 4 ? "_msaa4" : "_1x");
}

INSTANTIATE_TEST_SUITE_P(, DeformationCrossBackend, ::testing::ValuesIn(params()), paramName);

} // namespace
} // namespace rtr::test
