// Every scene under assets/scenes rendered on lavapipe and compared with its reviewed golden:
// per-channel |Δ| <= 2/255 on >= 99.9 % of pixels (GoldenRule defaults), zero validation messages.
// Vulkan only (RenderTest): a golden is a reviewed lavapipe picture, not an independent answer, and the
// cross-backend suite (tests/cross) already holds the CPU backend to lavapipe on these scenes.
#include "render_fixture.h"

#include <filesystem>

namespace rtr::test {
namespace {

class SceneGolden : public RenderTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(SceneGolden, MatchesGolden) {
  const std::string name = GetParam();
  scene::Scene s = loadAsset("scenes/" + name + ".json");
  Image image = renderOk(s, smallFrame());
  EXPECT_TRUE(matchesGolden(image, "scenes/" + name, {}, provenance()));
}

INSTANTIATE_TEST_SUITE_P(Assets, SceneGolden,
                         ::testing::Values("default", "shading-frequencies", "projection-ortho",
                                           "projection-perspective", "alpha-modes", "lights",
                                           "custom-effect"));

TEST_F(RenderTest, DefaultSceneMsaa4MatchesGolden) {
  Image image = renderOk(loadAsset("scenes/default.json"), smallFrame(4));
  EXPECT_TRUE(matchesGolden(image, "scenes/default-msaa4", {}, provenance()));
}

// Every assets scene file is covered by the list above (a new scene without a golden test fails here).
TEST(SceneAssets, EverySceneHasAGoldenTest) {
  const std::vector<std::string> listed = {
      "default", "shading-frequencies", "projection-ortho", "projection-perspective", "alpha-modes",
      "lights",  "custom-effect"};
  for (const auto& entry : std::filesystem::directory_iterator(sourceDir() / "assets" / "scenes")) {
    if (entry.path().extension() != ".json") continue;
    const std::string stem = entry.path().stem().string();
    EXPECT_NE(std::find(listed.begin(), listed.end(), stem), listed.end()) << "no golden test for " << stem;
  }
}

} // namespace
} // namespace rtr::test
