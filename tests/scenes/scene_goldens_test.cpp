// Every scene under assets/scenes rendered and compared with its reviewed golden: per-channel |Δ| <= 2/255
// on >= 99.9 % of pixels (GoldenRule defaults), zero validation messages. On both backends: the golden is
// a reviewed lavapipe picture, recorded (RTR_UPDATE_GOLDEN=1) by the Vulkan run only; the CPU run compares
// with it and never writes it. custom-effect runs its own GLSL, which only the Vulkan backend can run.
#include "core/image_io.h"
#include "render_fixture.h"

#include <filesystem>

namespace rtr::test {
namespace {

const std::vector<std::string> kScenes = {"default",
                                          "shading-frequencies",
                                          "projection-ortho",
                                          "projection-perspective",
                                          "alpha-modes",
                                          "lights",
                                          "custom-effect",
                                          "skinning",
                                          "gimbal-lock",
                                          "slerp-path",
                                          "instancing",
                                          "morph",
                                          "texture-corresponders",
                                          "texture-projectors",
                                          "texture-magnification",
                                          "texture-minification",
                                          "texture-mip-levels",
                                          "texture-summed-area",
                                          "texture-cutout",
                                          "gamma"};

struct GoldenCase {
  std::string scene;
  render::Backend backend;
};

class SceneGolden : public RenderFixture, public ::testing::WithParamInterface<GoldenCase> {
protected:
  render::Backend backend() const override { return GetParam().backend; }
};

TEST_P(SceneGolden, MatchesGolden) {
  const std::string name = GetParam().scene;
  scene::Scene s = loadAsset("scenes/" + name + ".json");
  Image image = renderOk(s, smallFrame());
  if (backend() == render::Backend::Vulkan) {
    EXPECT_TRUE(matchesGolden(image, "scenes/" + name, {}, provenance()));
    return;
  }
  auto golden = readImage(sourceDir() / "tests" / "golden" / "scenes" / (name + ".png"));
  ASSERT_TRUE(golden.ok()) << golden.error().message;
  EXPECT_TRUE(imagesMatch(*golden, image, "cpu/scenes/" + name, crossBackendRule(name, 1)));
}

std::vector<GoldenCase> goldenCases() {
  std::vector<GoldenCase> out;
  for (const std::string& s : kScenes) {
    out.push_back({s, render::Backend::Vulkan});
    if (s != "custom-effect") out.push_back({s, render::Backend::Cpu});
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Assets, SceneGolden, ::testing::ValuesIn(goldenCases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& i) {
                           std::string n = i.param.scene + "_" + backendName(i.param.backend);
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

// Scenes whose point needs another target than the default sRGB, 1 sample: the gamma demonstration on a
// UNORM target (non-linear blending, note §5.8) and alpha to coverage at 4 samples. Both backends.
struct VariantCase {
  std::string scene, golden;
  int samples;
  gfx::ColorFormat format;
  render::Backend backend;
};

class SceneVariantGolden : public RenderFixture, public ::testing::WithParamInterface<VariantCase> {
protected:
  render::Backend backend() const override { return GetParam().backend; }
};

TEST_P(SceneVariantGolden, MatchesGolden) {
  const VariantCase& c = GetParam();
  render::FrameOptions f = smallFrame(c.samples);
  f.format = c.format;
  Image image = renderOk(loadAsset("scenes/" + c.scene + ".json"), f);
  if (backend() == render::Backend::Vulkan) {
    EXPECT_TRUE(matchesGolden(image, "scenes/" + c.golden, {}, provenance()));
    return;
  }
  auto golden = readImage(sourceDir() / "tests" / "golden" / "scenes" / (c.golden + ".png"));
  ASSERT_TRUE(golden.ok()) << golden.error().message;
  EXPECT_TRUE(imagesMatch(*golden, image, "cpu/scenes/" + c.golden, crossBackendRule(c.scene, c.samples)));
}

std::vector<VariantCase> variantCases() {
  std::vector<VariantCase> out;
  for (const render::Backend b : {render::Backend::Vulkan, render::Backend::Cpu}) {
    out.push_back({"gamma", "gamma-unorm", 1, gfx::ColorFormat::RGBA8_UNORM, b});
    out.push_back({"texture-cutout", "texture-cutout-msaa4", 4, gfx::ColorFormat::RGBA8_SRGB, b});
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Assets, SceneVariantGolden, ::testing::ValuesIn(variantCases()),
                         [](const ::testing::TestParamInfo<VariantCase>& i) {
                           std::string n = i.param.golden + "_" + backendName(i.param.backend);
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST_F(RenderTest, DefaultSceneMsaa4MatchesGolden) {
  Image image = renderOk(loadAsset("scenes/default.json"), smallFrame(4));
  EXPECT_TRUE(matchesGolden(image, "scenes/default-msaa4", {}, provenance()));
}

// Every assets scene file is covered by the list above (a new scene without a golden test fails here).
TEST(SceneAssets, EverySceneHasAGoldenTest) {
  const std::vector<std::string>& listed = kScenes;
  for (const auto& entry : std::filesystem::directory_iterator(sourceDir() / "assets" / "scenes")) {
    if (entry.path().extension() != ".json") continue;
    const std::string stem = entry.path().stem().string();
    EXPECT_NE(std::find(listed.begin(), listed.end(), stem), listed.end()) << "no golden test for " << stem;
  }
}

} // namespace
} // namespace rtr::test
