// The shipped scenes (assets/scenes/*.json) load, reference only valid meshes and materials, and have what
// each is meant to show.
#include "scene/load.h"
#include "support/paths.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <set>

namespace rtr::scene {
namespace {

std::filesystem::path scenesDir() {
  return test::sourceDir() / "assets" / "scenes";
}

Scene load(const std::string& name) {
  auto r = loadScene(scenesDir() / name);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? std::move(*r) : Scene{};
}

TEST(SceneAssets, EverySceneLoadsAndIsConsistent) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(scenesDir())) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    auto r = loadScene(entry.path());
    ASSERT_TRUE(r.ok()) << r.error().message;
    const Scene& s = *r;
    EXPECT_FALSE(s.objects.empty());
    for (const Object& o : s.objects) {
      ASSERT_GE(o.mesh, 0);
      ASSERT_LT(size_t(o.mesh), s.meshes.size());
      ASSERT_GE(o.material, 0);
      ASSERT_LT(size_t(o.material), s.materials.size());
      EXPECT_FALSE(o.transforms.empty());
    }
    for (const Mesh& m : s.meshes) {
      EXPECT_FALSE(m.indices.empty());
      EXPECT_LE(m.vertices.size(), 20000u) << m.name << ": scenes stay small and fast";
    }
    // Lit scenes place their lights (the default light is a fallback, not a design); scenes of unlit
    // materials only (texture and gamma demonstrations drawn 1:1) need none.
    const bool lit =
        std::any_of(s.materials.begin(), s.materials.end(), [](const Material& m) { return !m.unlit; });
    if (lit) EXPECT_FALSE(s.lights.empty());
    EXPECT_TRUE(s.warnings.empty());
  }
  EXPECT_GE(count, 6);
}

TEST(SceneAssets, DefaultHasSeveralDistinctLitObjectsOnAGround) {
  Scene s = load("default.json");
  EXPECT_GE(s.objects.size(), 5u);
  EXPECT_EQ(s.lights.size(), 2u);
  ASSERT_EQ(s.cameras.size(), 1u);
  std::set<std::string> colours;
  for (const Material& m : s.materials)
    colours.insert(std::to_string(m.baseColor.r) + std::to_string(m.baseColor.g));
  EXPECT_GE(colours.size(), 5u);
  // The ground is the largest mesh and every other object sits on or above it (y >= 0 within 1 cm).
  for (const Object& o : s.objects) {
    const Mesh& m = s.meshes[size_t(o.mesh)];
    for (const gfx::Vertex& v : m.vertices)
      ASSERT_GE((o.transforms[0] * glm::vec4(v.position, 1.0f)).y, -0.01f) << o.name;
  }
}

TEST(SceneAssets, ShadingFrequenciesDifferOnlyInShading) {
  Scene s = load("shading-frequencies.json");
  ASSERT_EQ(s.objects.size(), 3u);
  std::set<ShadingFrequency> seen;
  for (const Object& o : s.objects) {
    const Material& m = s.materials[size_t(o.material)];
    const Material& first = s.materials[size_t(s.objects[0].material)];
    seen.insert(m.shading);
    EXPECT_EQ(m.baseColor, first.baseColor);
    EXPECT_EQ(m.specular, first.specular);
    EXPECT_EQ(m.shininess, first.shininess);
    EXPECT_EQ(o.mesh, s.objects[0].mesh); // one shared low-poly sphere
  }
  EXPECT_EQ(seen.size(), 3u);
  EXPECT_LE(s.meshes[0].indices.size() / 3, 400u) << "low-poly, so the frequencies differ visibly";
}

TEST(SceneAssets, ProjectionScenesDifferOnlyInTheCamera) {
  Scene p = load("projection-perspective.json");
  Scene o = load("projection-ortho.json");
  ASSERT_EQ(p.cameras.size(), 1u);
  ASSERT_EQ(o.cameras.size(), 1u);
  EXPECT_EQ(p.cameras[0].projection, ProjectionType::Perspective);
  EXPECT_EQ(o.cameras[0].projection, ProjectionType::Orthographic);
  EXPECT_EQ(p.cameras[0].cameraToWorld, o.cameras[0].cameraToWorld);
  ASSERT_EQ(p.objects.size(), o.objects.size());
  for (size_t i = 0; i < p.objects.size(); ++i) EXPECT_EQ(p.objects[i].transforms, o.objects[i].transforms);
}

TEST(SceneAssets, AlphaModesHasEveryMode) {
  Scene s = load("alpha-modes.json");
  int opaque = 0, maskKept = 0, maskCut = 0, blend = 0;
  for (const Object& obj : s.objects) {
    const Material& m = s.materials[size_t(obj.material)];
    if (m.alphaMode == AlphaMode::Opaque) ++opaque;
    if (m.alphaMode == AlphaMode::Mask) ++(m.baseColor.a >= m.alphaCutoff ? maskKept : maskCut);
    if (m.alphaMode == AlphaMode::Blend && m.baseColor.a > 0.0f && m.baseColor.a < 1.0f) ++blend;
  }
  EXPECT_GE(opaque, 2);
  EXPECT_EQ(maskKept, 1);
  EXPECT_EQ(maskCut, 1);
  EXPECT_GE(blend, 3);
}

TEST(SceneAssets, LightsHasSeveralColouredLightsOnWhiteObjects) {
  Scene s = load("lights.json");
  int coloured = 0;
  for (const DirectionalLight& l : s.lights)
    if (l.irradiance.r != l.irradiance.g || l.irradiance.g != l.irradiance.b) ++coloured;
  EXPECT_GE(coloured, 3);
  for (const Object& o : s.objects) {
    const glm::vec4 c = s.materials[size_t(o.material)].baseColor;
    EXPECT_TRUE(c.r == c.g && c.g == c.b) << o.name << " is not grey/white";
  }
}

} // namespace
} // namespace rtr::scene
