// Khronos glTF sample models (sharedDir()/gltf-samples, see its README.md): counts, bounds, transforms,
// cameras and materials compared with values read off the files by hand (and, for buffer contents,
// decoded independently with Python's base64 + struct). Skipped when the samples are not installed.
#include "gltf_test_files.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <map>

namespace rtr::scene::gltftest {
namespace {

constexpr float kEps = 1e-6f;

Scene importSample(const std::string& model) {
  auto r = importGltf(samplePath(model));
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? std::move(r.value()) : Scene{};
}

void expectVec3(const glm::vec3& actual, const glm::vec3& expected, float eps) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(actual[k], expected[k], eps) << "component " << k;
}

glm::vec3 transformPoint(const glm::mat4& m, const glm::vec3& p) {
  return glm::vec3(m * glm::vec4(p, 1.0f));
}

TEST(gltfSamples, Triangle) {
  RTR_REQUIRE_SAMPLE("Triangle");
  const Scene s = importSample("Triangle");
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  ASSERT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(m.topology, gfx::PrimitiveTopology::TriangleList);
  expectVec3(m.vertices[1].position, {1, 0, 0}, 0);
  expectVec3(m.vertices[2].position, {0, 1, 0}, 0);
  expectVec3(m.boundsMin, {0, 0, 0}, 0); // the accessor's min/max in the file
  expectVec3(m.boundsMax, {1, 1, 0}, 0);
  for (const gfx::Vertex& v : m.vertices) expectVec3(v.normal, {0, 0, 1}, kEps); // computed: CCW in XY
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].transforms, std::vector<glm::mat4>{glm::mat4(1.0f)});
  // No material: the default (white, single-sided).
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.objects[0].material, 0);
  EXPECT_EQ(s.materials[0].baseColor, glm::vec4(1.0f));
  EXPECT_FALSE(s.materials[0].doubleSided);
  EXPECT_TRUE(s.cameras.empty());
  EXPECT_TRUE(s.lights.empty()); // the renderer adds its default light
}

TEST(gltfSamples, TriangleWithoutIndices) {
  RTR_REQUIRE_SAMPLE("TriangleWithoutIndices");
  const Scene s = importSample("TriangleWithoutIndices");
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].vertices.size(), 3u);
  EXPECT_TRUE(s.meshes[0].indices.empty());
  for (const gfx::Vertex& v : s.meshes[0].vertices) expectVec3(v.normal, {0, 0, 1}, kEps);
}

TEST(gltfSamples, SimpleMeshesSharesOneMeshBetweenTwoNodes) {
  RTR_REQUIRE_SAMPLE("SimpleMeshes");
  const Scene s = importSample("SimpleMeshes"); // no "scene" property: scenes[0] is shown
  ASSERT_EQ(s.meshes.size(), 1u);
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].mesh, 0);
  EXPECT_EQ(s.objects[1].mesh, 0);
  EXPECT_EQ(s.objects[0].transforms[0], glm::mat4(1.0f));
  EXPECT_EQ(s.objects[1].transforms[0], glm::translate(glm::mat4(1.0f), {1, 0, 0}));
  // NORMAL comes from the file (byteStride 12 view shared with POSITION): all (0, 0, 1).
  for (const gfx::Vertex& v : s.meshes[0].vertices) EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
  expectVec3(s.meshes[0].vertices[1].position, {1, 0, 0}, 0);
}

TEST(gltfSamples, BoxVertexColors) {
  RTR_REQUIRE_SAMPLE("BoxVertexColors");
  const Scene s = importSample("BoxVertexColors");
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  EXPECT_EQ(m.vertices.size(), 24u);
  EXPECT_EQ(m.indices.size(), 36u);
  expectVec3(m.boundsMin, {-0.5f, -0.5f, -0.5f}, kEps);
  expectVec3(m.boundsMax, {0.5f, 0.5f, 0.5f}, kEps);
  // COLOR_0 (float VEC4) of vertex 2 and TEXCOORD_0 of vertex 1, decoded independently.
  EXPECT_NEAR(m.vertices[2].color.r, 0.8038930f, kEps);
  EXPECT_NEAR(m.vertices[2].color.a, 1.0f, kEps);
  EXPECT_NEAR(m.vertices[1].uv0.x, 0.5f, kEps);
  EXPECT_NEAR(m.vertices[1].uv0.y, 0.3333333f, kEps);
  ASSERT_EQ(s.objects.size(), 1u); // only node "Cube" of the four has a mesh
  EXPECT_EQ(s.objects[0].name, "Cube");
  EXPECT_EQ(s.objects[0].transforms[0], glm::mat4(1.0f)); // identity TRS all the way down
  // Material "Default": base 0.8, metallic 0.1, roughness 0.99 (docs/gltf.md mapping).
  ASSERT_EQ(s.materials.size(), 1u);
  const Material& mat = s.materials[0];
  EXPECT_EQ(mat.name, "Default");
  EXPECT_NEAR(mat.baseColor.r, 0.8f * 0.9f, 1e-5f);                  // c_diff = base (1 - metal)
  EXPECT_NEAR(mat.specular.r, 0.04f + (0.8f - 0.04f) * 0.1f, 1e-5f); // mix(0.04, base, metal) = 0.116
  EXPECT_EQ(mat.shininess, 1.0f);                                    // 2 / 0.99^4 - 2 = 0.082, clamped to 1
}

TEST(gltfSamples, Cameras) {
  RTR_REQUIRE_SAMPLE("Cameras");
  const Scene s = importSample("Cameras");
  ASSERT_EQ(s.cameras.size(), 2u);
  const Camera& p = s.cameras[0];
  EXPECT_EQ(p.projection, ProjectionType::Perspective);
  EXPECT_FLOAT_EQ(p.yfov, 0.7f);
  ASSERT_TRUE(p.aspect.has_value());
  EXPECT_FLOAT_EQ(*p.aspect, 1.0f);
  EXPECT_FLOAT_EQ(p.znear, 0.01f);
  EXPECT_FLOAT_EQ(p.zfar, 100.0f);
  EXPECT_EQ(p.cameraToWorld, glm::translate(glm::mat4(1.0f), {0.5f, 0.5f, 3.0f}));
  const Camera& o = s.cameras[1];
  EXPECT_EQ(o.projection, ProjectionType::Orthographic);
  EXPECT_EQ(o.left, -1.0f);
  EXPECT_EQ(o.right, 1.0f);
  EXPECT_EQ(o.bottom, -1.0f);
  EXPECT_EQ(o.top, 1.0f);
  EXPECT_FLOAT_EQ(o.znear, 0.01f);
  EXPECT_FLOAT_EQ(o.zfar, 100.0f);
  EXPECT_EQ(o.cameraToWorld, glm::translate(glm::mat4(1.0f), {0.5f, 0.5f, 3.0f}));
  // The quad's node: rotation (-0.383, 0, 0, 0.92375), |q|^2 = 1.000003. By hand, after normalising:
  // (0,1,0) -> (0, 1 - 2x^2, 2wx) / |q|^2 = (0, 0.706623, -0.707590).
  ASSERT_EQ(s.objects.size(), 1u);
  expectVec3(transformPoint(s.objects[0].transforms[0], {0, 1, 0}), {0, 0.706623f, -0.707590f}, 2e-6f);
  // The quad's two coplanar triangles keep their 4 shared vertices under flat normals.
  EXPECT_EQ(s.meshes[0].vertices.size(), 4u);
  EXPECT_EQ(s.meshes[0].indices.size(), 6u);
}

// Each ArrowXn must point at TargetXn (the model's own check of rotation conventions): the arrow's
// long axis (the local axis along which its mesh reaches +-3) mapped to world, against the direction
// from the arrow's origin to the target's centre. Measured with the file's numbers: <= 1.95 degrees
// when the transforms are right; a transposed matrix or inverted quaternion is off by 2x the arrow's
// rotation (10 to 70 degrees).
TEST(gltfSamples, OrientationTestArrowsPointAtTheirTargets) {
  RTR_REQUIRE_SAMPLE("OrientationTest");
  const Scene s = importSample("OrientationTest");
  EXPECT_EQ(s.objects.size(), 13u);
  EXPECT_EQ(s.meshes.size(), 13u);
  EXPECT_EQ(s.materials.size(), 7u);
  std::map<std::string, const Object*> byName;
  for (const Object& o : s.objects) byName[o.name] = &o;
  for (const char* axis : {"X1", "X2", "Y1", "Y2", "Z1", "Z2"}) {
    SCOPED_TRACE(axis);
    const Object* arrow = byName[std::string("Arrow") + axis];
    const Object* target = byName[std::string("Target") + axis];
    ASSERT_TRUE(arrow && target);
    const Mesh& am = s.meshes[size_t(arrow->mesh)];
    const Mesh& tm = s.meshes[size_t(target->mesh)];
    glm::vec3 tip(0.0f);
    for (int k = 0; k < 3; ++k) {
      if (std::abs(am.boundsMax[k] - 3.0f) < 1e-4f) tip[k] = 3.0f;
      if (std::abs(am.boundsMin[k] + 3.0f) < 1e-4f) tip[k] = -3.0f;
    }
    ASSERT_NE(tip, glm::vec3(0.0f));
    const glm::mat4& w = arrow->transforms[0];
    const glm::vec3 origin = transformPoint(w, {0, 0, 0});
    const glm::vec3 centre = transformPoint(target->transforms[0], (tm.boundsMin + tm.boundsMax) * 0.5f);
    const float cosAngle =
        glm::dot(glm::normalize(transformPoint(w, tip) - origin), glm::normalize(centre - origin));
    EXPECT_GT(cosAngle, std::cos(glm::radians(3.0f)));
  }
}

TEST(gltfSamples, TexturedMaterialKeepsItsFactorBesideItsTexture) {
  RTR_REQUIRE_SAMPLE("TextureCoordinateTest");
  const Scene s = importSample("TextureCoordinateTest");
  const auto mat = std::find_if(s.materials.begin(), s.materials.end(),
                                [](const Material& m) { return m.name == "BottomLeftMat"; });
  ASSERT_NE(mat, s.materials.end());
  EXPECT_EQ(mat->slot(TextureSlotId::BaseColor).texture, 0); // gltf_texture_test.cpp checks the texture
  // baseColorFactor (0, 0.16, 0.8, 1) with metallic 0: the factor itself.
  EXPECT_NEAR(mat->baseColor.g, 0.16f, 1e-6f);
  EXPECT_NEAR(mat->baseColor.b, 0.8f, 1e-6f);
  EXPECT_TRUE(mat->doubleSided);
  // UNSIGNED_BYTE indices are widened to 32 bits.
  for (const Mesh& m : s.meshes) EXPECT_FALSE(m.indices.empty()) << m.name;
}

// Animations, skins and morph targets are imported now (gltf_animation_test.cpp checks their values), so
// nothing about them is reported as ignored any more.
TEST(gltfSamples, AnimatedSkinnedAndMorphedModelsLoadWithoutIgnoredWarnings) {
  for (const char* model : {"AnimatedTriangle", "SimpleSkin", "RiggedSimple", "SimpleMorph"}) {
    SCOPED_TRACE(model);
    if (!std::filesystem::exists(samplePath(model)))
      GTEST_SKIP() << "glTF sample not found: " << samplePath(model);
    const Scene s = importSample(model);
    EXPECT_FALSE(s.objects.empty());
    for (const std::string& w : s.warnings) EXPECT_EQ(w.find("ignored"), std::string::npos) << w;
  }
}

} // namespace
} // namespace rtr::scene::gltftest
