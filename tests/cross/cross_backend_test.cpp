// Cross-backend suite (issue 3): every demo scene under assets/scenes and every Khronos glTF sample under
// ../shared/gltf-samples rendered by the Vulkan backend (lavapipe, under validation) and by the CPU
// reference backend, and compared with the comparison code of `rtr diff`.
//
// Rules (issues 3 and 5; crossBackendRule in support/golden.h):
// - 1 sample: colours within 2/255 per channel on >= 99.9 % of pixels (texture scenes with trilinear or
//   anisotropic minification, or alpha-filtered edges: 4/255 on >= 99.5 %); and coverage equal: a pixel
//   that one backend leaves at the clear colour the other must leave too (coverage differences are listed
//   by position), except where a texture's alpha decides coverage. The clear colour is magenta, which no
//   lit surface in these scenes produces.
// - 4 samples: at most 0.1 % of pixels over 8/255.
// - Sizes: 320x180, the size the scenes were composed at, and two sizes nobody tuned them for (kUntuned): an
//   odd one (333x187, where a new user found texel-edge ties and distance-field edges that differed
//   before the reference followed lavapipe's interpolation and derivatives) and a prime one (257x149), at
//   1 and 4 samples each. There every scene, at 1 and at 4 samples, must meet the stricter rule of the
//   issue that found the ties (12): colours within 2/255 on >= 99.9 % of pixels (measured when added: 118 of
//   the 120 frames without a pixel over 2/255, the other two with one pixel at 4/255), plus equal coverage at
//   1x.
// Scenes that only the Vulkan backend can draw (effects with their own shaders: the CPU has C++ twins of
// the built-in shaders only) are checked to fail on the CPU with one clear line instead.
#include "core/image_compare.h"
#include "core/image_io.h"
#include "render/renderer.h"
#include "scene/load.h"
#include "support/golden.h"
#include "support/image_checks.h"
#include "support/paths.h"

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <gtest/gtest.h>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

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
    auto v = render::Renderer::create(o);
    if (v) out.vulkan = std::move(*v);
    o.backend = render::Backend::Cpu;
    auto c = render::Renderer::create(o);
    if (c) out.cpu = std::move(*c);
    return out;
  }();
  return b;
}

struct Case {
  std::string name; // test name part
  fs::path file;    // under sourceDir() or sharedDir()
  bool shared = false;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const char* s :
       {"default", "shading-frequencies", "projection-ortho", "projection-perspective", "alpha-modes",
        "lights", "skinning", "gimbal-lock", "slerp-path", "instancing", "morph", "texture-corresponders",
        "texture-projectors", "texture-magnification", "texture-minification", "texture-mip-levels",
        "texture-summed-area", "texture-cutout", "gamma"})
    out.push_back({s, fs::path("assets/scenes") / (std::string(s) + ".json"), false});
  for (const char* m :
       {"Triangle", "TriangleWithoutIndices", "SimpleMeshes", "BoxVertexColors", "OrientationTest", "Cameras",
        "AnimatedTriangle", "SimpleMorph", "SimpleSkin", "RiggedSimple", "TextureCoordinateTest"})
    out.push_back({m, fs::path("gltf-samples") / m / (std::string(m) + ".gltf"), true});
  return out;
}

const glm::vec4 kMagenta(1.0f, 0.0f, 1.0f, 1.0f);

bool isClear(const Image& im, int x, int y) {
  return im.u8[im.index(x, y, 0)] == 255 && im.u8[im.index(x, y, 1)] == 0 && im.u8[im.index(x, y, 2)] == 255;
}

// Pixels covered by exactly one backend, as "x,y" (at most `limit` listed).
std::vector<std::string> coverageDifferences(const Image& a, const Image& b, size_t limit = 8) {
  std::vector<std::string> out;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (isClear(a, x, y) != isClear(b, x, y) && out.size() < limit)
        out.push_back(std::to_string(x) + "," + std::to_string(y));
  return out;
}

struct Size {
  uint32_t width, height;
};
constexpr Size kComposed{320, 180};
// Untuned sizes (see the file comment): an odd one and a prime one.
constexpr Size kUntuned[] = {{333, 187}, {257, 149}};

// "default-msaa4"; at an untuned size "default-333x187-msaa4".
std::string label(const Case& c, int samples, Size size) {
  std::string out = c.name;
  if (size.width != kComposed.width || size.height != kComposed.height)
    out += "-" + std::to_string(size.width) + "x" + std::to_string(size.height);
  return out + (samples == 4 ? "-msaa4" : "");
}

// Renders `c` on both backends at `size` and `samples` and checks the rules of the file comment; on a
// mismatch writes both images to test-output/cross.
void checkScene(const Case& c, int samples, Size size) {
  const bool untuned = size.width != kComposed.width || size.height != kComposed.height;
  const std::string name = label(c, samples, size);
  SCOPED_TRACE(name);
  const fs::path file = (c.shared ? sharedDir() : sourceDir()) / c.file;
  Backends& b = backends();
  ASSERT_TRUE(b.vulkan && b.cpu) << "a backend failed to start";
  auto scene = scene::loadScene(file);
  ASSERT_TRUE(scene.ok()) << scene.error().message;

  render::FrameOptions f;
  f.width = size.width;
  f.height = size.height;
  f.samples = samples;
  f.clear = kMagenta;
  auto vk = b.vulkan->render(*scene, f);
  ASSERT_TRUE(vk.ok()) << vk.error().message;
  auto cpu = b.cpu->render(*scene, f);
  ASSERT_TRUE(cpu.ok()) << cpu.error().message;
  EXPECT_TRUE(b.vulkan->validationMessages().empty()) << b.vulkan->validationMessages().front();
  ASSERT_FALSE(looksBlank(*vk, 0.02)) << "the Vulkan image is one flat colour";

  // At the untuned sizes the rule for every scene and both sample counts: 2/255 on >= 99.9 %.
  const GoldenRule rule = untuned ? GoldenRule{} : crossBackendRule(c.name, samples);
  auto match = imagesMatch(*vk, *cpu, "cross/" + name, rule);
  EXPECT_TRUE(match);
  if (samples == 1 && !(!c.shared && alphaDecidesCoverage(c.name))) {
    const auto diff = coverageDifferences(*vk, *cpu);
    std::ostringstream list;
    for (const auto& d : diff) list << " (" << d << ")";
    EXPECT_TRUE(diff.empty()) << "pixels covered on one backend only, first:" << list.str();
  }
  if (!match) {
    const fs::path out = testOutputDir() / "cross";
    fs::create_directories(out);
    (void)writeImage(out / (name + ".vulkan.png"), *vk);
    (void)writeImage(out / (name + ".cpu.png"), *cpu);
  }
}

bool haveData(const Case& c) {
  return fs::exists((c.shared ? sharedDir() : sourceDir()) / c.file);
}

std::string testName(std::string n) {
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

struct CrossParam {
  Case c;
  int samples;
};

class CrossBackend : public ::testing::TestWithParam<CrossParam> {};

TEST_P(CrossBackend, CpuMatchesVulkan) {
  const CrossParam& p = GetParam();
  if (!haveData(p.c)) GTEST_SKIP() << "test data not found: " << p.c.file;
  checkScene(p.c, p.samples, kComposed);
}

std::vector<CrossParam> params() {
  std::vector<CrossParam> out;
  for (const Case& c : cases())
    for (int s : {1, 4}) out.push_back({c, s});
  return out;
}

INSTANTIATE_TEST_SUITE_P(Scenes, CrossBackend, ::testing::ValuesIn(params()),
                         [](const ::testing::TestParamInfo<CrossParam>& i) {
                           return testName(i.param.c.name + (i.param.samples == 4 ? "_msaa4" : "_1x"));
                         });

// The same rules at the untuned sizes: one test per scene (both sizes, 1 and 4 samples, four renders per
// backend), so the suite gains one process per scene rather than four.
class CrossBackendUntuned : public ::testing::TestWithParam<Case> {};

TEST_P(CrossBackendUntuned, CpuMatchesVulkanAtOddAndPrimeSizes) {
  const Case& c = GetParam();
  if (!haveData(c)) GTEST_SKIP() << "test data not found: " << c.file;
  for (const Size& size : kUntuned)
    for (int samples : {1, 4}) checkScene(c, samples, size);
}

INSTANTIATE_TEST_SUITE_P(Scenes, CrossBackendUntuned, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return testName(i.param.name); });

// The one demo scene the CPU cannot draw: its effect runs its own GLSL. It must say so in one line.
TEST(CrossBackendLimits, CustomEffectIsAClearCpuError) {
  auto scene = scene::loadScene(sourceDir() / "assets/scenes/custom-effect.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_TRUE(backends().cpu);
  render::FrameOptions f;
  f.width = 64;
  f.height = 36;
  auto cpu = backends().cpu->render(*scene, f);
  ASSERT_FALSE(cpu.ok());
  EXPECT_NE(cpu.error().message.find("C++ twins only of the built-in effects"), std::string::npos)
      << cpu.error().message;
  EXPECT_EQ(cpu.error().message.find('\n'), std::string::npos) << "one line";
}

// Every demo scene is in the list above or is the custom-effect scene: a new scene cannot be forgotten.
TEST(CrossBackendLimits, EveryDemoSceneIsCovered) {
  std::set<std::string> listed = {"custom-effect"};
  for (const Case& c : cases())
    if (!c.shared) listed.insert(c.name);
  for (const auto& e : fs::directory_iterator(sourceDir() / "assets/scenes")) {
    if (e.path().extension() == ".json") {
      EXPECT_TRUE(listed.count(e.path().stem().string())) << e.path() << " is not in the cross-backend suite";
    }
  }
}

} // namespace
} // namespace rtr::test
