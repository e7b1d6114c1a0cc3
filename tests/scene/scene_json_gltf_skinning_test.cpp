// "skinning" on a scene entry that imports a glTF file picks the vertex-blending method of its skins
// (note §4.4): linear blend skinning by default, dual quaternions on request; bad values are one line
// with the JSON path. Uses the Khronos SimpleSkin sample (skipped when ../shared/gltf-samples is absent).
#include "scene/load.h"
#include "support/paths.h"

#include <gtest/gtest.h>

namespace rtr::scene {
namespace {

namespace fs = std::filesystem;

fs::path simpleSkin() {
  return test::sharedDir() / "gltf-samples" / "SimpleSkin" / "SimpleSkin.gltf";
}

Result<Scene> withSkinning(const std::string& skinning) {
  const std::string text = R"({"objects": [{"mesh": {"gltf": ")" + simpleSkin().string() + "\"}" +
                           (skinning.empty() ? "" : ", \"skinning\": " + skinning) + "}]}";
  return parseSceneJson(text, "scene.json");
}

int skinnedObjects(const Scene& s, SkinningMethod m) {
  int n = 0;
  for (const Object& o : s.objects) n += o.skin >= 0 && o.skinning == m;
  return n;
}

TEST(SceneJsonGltfSkinning, DefaultIsLinearAndDualQuaternionIsSelectable) {
  if (!fs::exists(simpleSkin())) GTEST_SKIP() << "glTF sample not found: " << simpleSkin();
  auto plain = withSkinning("");
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  EXPECT_EQ(skinnedObjects(*plain, SkinningMethod::Linear), 1);
  auto dqs = withSkinning("\"dual-quaternion\"");
  ASSERT_TRUE(dqs.ok()) << dqs.error().message;
  EXPECT_EQ(skinnedObjects(*dqs, SkinningMethod::DualQuaternion), 1);
  EXPECT_EQ(skinnedObjects(*dqs, SkinningMethod::Linear), 0);
}

TEST(SceneJsonGltfSkinning, BadValuesNameThePath) {
  if (!fs::exists(simpleSkin())) GTEST_SKIP() << "glTF sample not found: " << simpleSkin();
  auto bad = withSkinning("\"quaternion\"");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("$.objects[0].skinning"), std::string::npos) << bad.error().message;
  EXPECT_NE(bad.error().message.find("dual-quaternion"), std::string::npos) << bad.error().message;
  auto procedural =
      parseSceneJson(R"({"objects": [{"mesh": {"type": "cube"}, "skinning": "linear"}]})", "scene.json");
  ASSERT_FALSE(procedural.ok());
  EXPECT_NE(procedural.error().message.find("skin\": {\"method\""), std::string::npos)
      << procedural.error().message;
}

} // namespace
} // namespace rtr::scene
