// Scene files that parse: transforms compose as docs/scene-format.md says, and every key lands in the
// right Scene field. Expected matrices are derived by hand (or from GLM for generic rotations).
#include "scene/load.h"
#include "support/paths.h"

#include <cmath>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

namespace rtr::scene {
namespace {

Scene parseOk(const std::string& text, const std::filesystem::path& file = "scene.json") {
  auto r = parseSceneJson(text, file);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? std::move(*r) : Scene{};
}

// The first object's first transform, for an object with the given "transform" body.
glm::mat4 transformOf(const std::string& transform) {
  Scene s = parseOk(R"({"objects": [{"mesh": {"type": "cube"}, "transform": )" + transform + "}]}");
  return s.objects.empty() ? glm::mat4(0.0f) : s.objects[0].transforms.at(0);
}

glm::vec3 apply(const glm::mat4& m, glm::vec3 p, float w = 1.0f) {
  return glm::vec3(m * glm::vec4(p, w));
}

void expectNear(glm::vec3 a, glm::vec3 b, float tol = 1e-5f) {
  EXPECT_LT(glm::distance(a, b), tol)
      << "(" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", " << b.y << ", " << b.z << ")";
}

void expectNear(const glm::mat4& a, const glm::mat4& b, float tol = 1e-5f) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], tol) << "column " << c << " row " << r;
}

TEST(SceneJson, TransformIsTranslateRotateScale) {
  // Scale first: (0,1,0) -> (0,2,0); then Rx(90): +Y -> +Z gives (0,0,2); then translate.
  glm::mat4 m = transformOf(R"({"translate": [1, 2, 3], "rotate": {"euler_deg": [90, 0, 0]}, "scale": 2})");
  expectNear(apply(m, {0, 1, 0}), {1, 2, 5});
  glm::mat4 ns = transformOf(R"({"scale": [1, 2, 3]})");
  expectNear(apply(ns, {1, 1, 1}), {1, 2, 3});
}

TEST(SceneJson, EulerAnglesApplyXThenYThenZ) {
  expectNear(apply(transformOf(R"({"rotate": {"euler_deg": [0, 0, 90]}})"), {1, 0, 0}), {0, 1, 0});
  expectNear(apply(transformOf(R"({"rotate": {"euler_deg": [0, 90, 0]}})"), {0, 0, 1}), {1, 0, 0});
  // X first: +Y -> +Z; then Y: +Z -> +X. (Y first would leave +Y alone and then X would give +Z.)
  expectNear(apply(transformOf(R"({"rotate": {"euler_deg": [90, 90, 0]}})"), {0, 1, 0}), {1, 0, 0});
  // Then Z: X(90) takes +Y to +Z, Y(0), Z(90) leaves +Z.  And +X: X leaves it, Z(90) -> +Y.
  glm::mat4 xz = transformOf(R"({"rotate": {"euler_deg": [90, 0, 90]}})");
  expectNear(apply(xz, {0, 1, 0}), {0, 0, 1});
  expectNear(apply(xz, {1, 0, 0}), {0, 1, 0});
}

TEST(SceneJson, AxisAngleAndQuaternionMatchGlm) {
  // 90 degrees about +Y takes +X to -Z (right-hand rule).
  expectNear(apply(transformOf(R"({"rotate": {"axis": [0, 1, 0], "angle_deg": 90}})"), {1, 0, 0}),
             {0, 0, -1});
  const float s = std::sqrt(0.5f);
  expectNear(apply(transformOf(R"({"rotate": {"quaternion": [0, )" + std::to_string(s) + ", 0, " +
                               std::to_string(s) + "]}}"),
                   {1, 0, 0}),
             {0, 0, -1});
  // A generic axis: the same matrix as glm::rotate and as glm's quaternion conversion.
  const glm::vec3 axis = glm::normalize(glm::vec3(1, 2, 3));
  const glm::mat4 expected = glm::rotate(glm::mat4(1.0f), glm::radians(40.0f), axis);
  expectNear(transformOf(R"({"rotate": {"axis": [1, 2, 3], "angle_deg": 40}})"), expected);
  const glm::quat q = glm::angleAxis(glm::radians(40.0f), axis);
  char quat[200];
  std::snprintf(quat, sizeof quat, R"({"rotate": {"quaternion": [%.9g, %.9g, %.9g, %.9g]}})", q.x, q.y, q.z,
                q.w);
  expectNear(transformOf(quat), expected);
  expectNear(glm::mat4_cast(q), expected);
  // Quaternions are normalised: (0, 2, 0, 2) is 90 degrees about +Y.
  expectNear(apply(transformOf(R"({"rotate": {"quaternion": [0, 2, 0, 2]}})"), {1, 0, 0}), {0, 0, -1});
}

TEST(SceneJson, InstancesComposeWithTheObjectTransform) {
  Scene s = parseOk(R"({"objects": [{"mesh": {"type": "sphere"}, "transform": {"translate": [10, 0, 0]},
    "instances": [{"translate": [0, 1, 0]}, {"translate": [0, 2, 0], "scale": 3}]}]})");
  ASSERT_EQ(s.objects.size(), 1u);
  ASSERT_EQ(s.objects[0].transforms.size(), 2u);
  expectNear(apply(s.objects[0].transforms[0], {0, 0, 0}), {10, 1, 0});
  expectNear(apply(s.objects[0].transforms[1], {1, 0, 0}), {13, 2, 0});
}

TEST(SceneJson, IdenticalProceduralMeshesAreShared) {
  Scene s = parseOk(R"({"objects": [
    {"mesh": {"type": "sphere", "radius": 0.5}}, {"mesh": {"type": "sphere"}},
    {"mesh": {"type": "sphere", "slices": 8}}, {"mesh": {"type": "cube"}}, {"mesh": {"type": "cube", "size": 1}},
    {"mesh": {"type": "plane", "size": 2}}, {"mesh": {"type": "plane", "size": [2, 2]}},
    {"mesh": {"type": "cylinder", "caps": false}}, {"mesh": {"type": "cylinder"}}]})");
  ASSERT_EQ(s.objects.size(), 9u);
  EXPECT_EQ(s.meshes.size(), 6u); // sphere 32x16, sphere 8x16, cube, plane 2x2, open and capped cylinder
  EXPECT_EQ(s.objects[0].mesh, s.objects[1].mesh);
  EXPECT_NE(s.objects[0].mesh, s.objects[2].mesh);
  EXPECT_EQ(s.objects[3].mesh, s.objects[4].mesh);
  EXPECT_EQ(s.objects[5].mesh, s.objects[6].mesh);
  EXPECT_NE(s.objects[7].mesh, s.objects[8].mesh);
  const Mesh& sphere8 = s.meshes.at(size_t(s.objects[2].mesh));
  EXPECT_EQ(sphere8.vertices.size(), size_t(17 * 9));
  const Mesh& plane = s.meshes.at(size_t(s.objects[5].mesh));
  EXPECT_EQ(plane.boundsMax, glm::vec3(1, 0, 1));
}

TEST(SceneJson, MaterialsAndDefaults) {
  Scene s = parseOk(R"({
    "materials": {
      "red": {"base_color": [0.8, 0.1, 0.1], "specular": 0.5, "shininess": 64, "emissive": [0.1, 0, 0],
              "shading": "gouraud", "alpha_mode": "mask", "alpha_cutoff": 0.25, "double_sided": true, "unlit": true},
      "glass": {"base_color": [0.2, 0.3, 0.4, 0.5], "alpha_mode": "blend", "effect": "unlit"}
    },
    "objects": [{"mesh": {"type": "cube"}, "material": "glass"}, {"mesh": {"type": "cube"}}]})");
  ASSERT_EQ(s.materials.size(), 3u); // red, glass (file order), then the implicit default
  const Material& red = s.materials[0];
  EXPECT_EQ(red.name, "red");
  EXPECT_EQ(red.baseColor, glm::vec4(0.8f, 0.1f, 0.1f, 1.0f));
  EXPECT_EQ(red.specular, glm::vec3(0.5f));
  EXPECT_EQ(red.shininess, 64.0f);
  EXPECT_EQ(red.emissive, glm::vec3(0.1f, 0, 0));
  EXPECT_EQ(red.shading, ShadingFrequency::Gouraud);
  EXPECT_EQ(red.alphaMode, AlphaMode::Mask);
  EXPECT_EQ(red.alphaCutoff, 0.25f);
  EXPECT_TRUE(red.doubleSided);
  EXPECT_TRUE(red.unlit);
  EXPECT_EQ(red.effect, "lit");
  const Material& glass = s.materials[1];
  EXPECT_EQ(glass.baseColor.a, 0.5f);
  EXPECT_EQ(glass.alphaMode, AlphaMode::Blend);
  EXPECT_EQ(glass.effect, "unlit");
  EXPECT_EQ(s.objects[0].material, 1);
  EXPECT_EQ(s.objects[1].material, 2);
  EXPECT_EQ(s.materials[2].name, "default");
  EXPECT_EQ(s.materials[2].baseColor, Material{}.baseColor);
  EXPECT_EQ(s.objects[1].name, "object1");
}

TEST(SceneJson, EffectPathsResolveAgainstTheSceneFile) {
  const auto dir = test::testOutputDir() / "scene_json_effect_path";
  std::filesystem::create_directories(dir / "fx");
  std::ofstream(dir / "fx" / "glow.json") << R"({"vertex": "a.glsl", "fragment": "b.glsl",
                                               "params": {"shininess": 7, "base_color": [1, 0, 0]}})";
  std::ofstream(dir / "fx" / "a.glsl") << "";
  std::ofstream(dir / "fx" / "b.glsl") << "";
  Scene s =
      parseOk(R"({"materials": {"m": {"effect": "fx/../fx/glow.json"}}, "objects": []})", dir / "s.json");
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].shininess, 7.0f) << "the effect's params are the material's defaults";
  EXPECT_EQ(s.materials[0].baseColor, glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(std::filesystem::path(s.materials[0].effect),
            std::filesystem::absolute(dir / "fx" / "glow.json"));
}

TEST(SceneJson, LightsAmbientAndClear) {
  Scene s = parseOk(R"({"objects": [], "ambient": 0.1, "clear": [0.1, 0.2, 0.3],
    "lights": [{"direction": [0, -2, 0], "irradiance": 2}, {"name": "rim", "direction": [1, 1, 0], "irradiance": [1, 0.5, 0]}]})");
  ASSERT_EQ(s.lights.size(), 2u);
  expectNear(s.lights[0].toLight, {0, 1, 0}); // light travelling down comes from above
  EXPECT_EQ(s.lights[0].irradiance, glm::vec3(2.0f));
  EXPECT_EQ(s.lights[0].name, "light0");
  expectNear(s.lights[1].toLight, -glm::normalize(glm::vec3(1, 1, 0)));
  EXPECT_EQ(s.lights[1].name, "rim");
  EXPECT_EQ(s.lights[1].irradiance, glm::vec3(1, 0.5f, 0));
  EXPECT_EQ(s.ambient, glm::vec3(0.1f));
  ASSERT_TRUE(s.clearColor.has_value());
  EXPECT_EQ(*s.clearColor, glm::vec4(0.1f, 0.2f, 0.3f, 1.0f));
  Scene bare = parseOk(R"({"objects": []})");
  EXPECT_FALSE(bare.clearColor.has_value());
  EXPECT_TRUE(bare.cameras.empty()); // no camera: the renderer frames the scene
}

TEST(SceneJson, PerspectiveLookAtMatchesGlm) {
  Scene s = parseOk(R"({"objects": [], "camera": {"yfov_deg": 60, "near": 0.5, "far": 50, "aspect": 2,
    "look_at": {"eye": [3, 2, 5], "target": [0, 0.5, 0], "up": [0, 1, 0]}}})");
  ASSERT_EQ(s.cameras.size(), 1u);
  const Camera& c = s.cameras[0];
  EXPECT_EQ(c.projection, ProjectionType::Perspective);
  EXPECT_NEAR(c.yfov, glm::radians(60.0f), 1e-6f);
  EXPECT_EQ(c.znear, 0.5f);
  EXPECT_EQ(c.zfar, 50.0f);
  ASSERT_TRUE(c.aspect.has_value());
  EXPECT_EQ(*c.aspect, 2.0f);
  // cameraToWorld is the inverse of the right-handed view matrix; the camera looks down its -Z.
  expectNear(glm::inverse(c.cameraToWorld),
             glm::lookAtRH(glm::vec3(3, 2, 5), glm::vec3(0, 0.5f, 0), glm::vec3(0, 1, 0)));
  expectNear(apply(c.cameraToWorld, {0, 0, -1}, 0.0f), glm::normalize(glm::vec3(-3, -1.5f, -5)));
}

TEST(SceneJson, CameraTransformAndOrthographicForms) {
  Scene s = parseOk(R"({"objects": [], "cameras": [
    {"type": "orthographic", "xmag": 2, "ymag": 1.5, "near": 0, "far": 20,
     "transform": {"translate": [0, 0, 10], "rotate": {"axis": [0, 1, 0], "angle_deg": 90}}},
    {"type": "orthographic", "left": -4, "right": 2, "bottom": -1, "top": 3, "name": "box"},
    {"name": "default"}]})");
  ASSERT_EQ(s.cameras.size(), 3u);
  const Camera& a = s.cameras[0];
  EXPECT_EQ(a.projection, ProjectionType::Orthographic);
  EXPECT_EQ(a.name, "camera0");
  EXPECT_EQ(a.left, -2.0f);
  EXPECT_EQ(a.right, 2.0f);
  EXPECT_EQ(a.bottom, -1.5f);
  EXPECT_EQ(a.top, 1.5f);
  EXPECT_EQ(a.znear, 0.0f);
  expectNear(apply(a.cameraToWorld, {0, 0, 0}), {0, 0, 10});
  expectNear(apply(a.cameraToWorld, {0, 0, -1}, 0.0f), {-1, 0, 0}); // -Z turned 90 degrees about +Y
  const Camera& b = s.cameras[1];
  EXPECT_EQ(b.name, "box");
  EXPECT_EQ(b.left, -4.0f);
  EXPECT_EQ(b.top, 3.0f);
  const Camera& c = s.cameras[2];
  EXPECT_EQ(c.projection, ProjectionType::Perspective);
  EXPECT_NEAR(c.yfov, glm::radians(45.0f), 1e-6f);
  EXPECT_FALSE(c.aspect.has_value());
  EXPECT_EQ(c.cameraToWorld, glm::mat4(1.0f));
}

TEST(SceneJson, CamerasRejectScale) {
  auto r = parseSceneJson(R"({"objects": [], "camera": {"transform": {"scale": 2}}})", "scene.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            "scene.json: $.camera.transform: unknown key 'scale' (valid: translate, rotate)");
}

TEST(SceneJson, ProceduralMeshParametersReachTheGenerators) {
  Scene s = parseOk(R"({"objects": [
    {"mesh": {"type": "torus", "major_radius": 1, "minor_radius": 0.25, "major_segments": 12, "minor_segments": 8}},
    {"mesh": {"type": "cone", "radius": 0.5, "height": 2, "slices": 10, "cap": false}},
    {"mesh": {"type": "plane", "size": [4, 2], "divisions": 3}}]})");
  ASSERT_EQ(s.meshes.size(), 3u);
  EXPECT_EQ(s.meshes[0].vertices.size(), size_t(13 * 9));
  expectNear(s.meshes[0].boundsMax,
             {1.25f, 0.25f, 1.25f});                     // 8 tube segments include the top and outer points
  EXPECT_EQ(s.meshes[1].indices.size(), size_t(3 * 10)); // side only
  EXPECT_EQ(s.meshes[1].boundsMax.y, 1.0f);
  EXPECT_EQ(s.meshes[2].vertices.size(), size_t(16));
  EXPECT_EQ(s.meshes[2].boundsMin, glm::vec3(-2, 0, -1));
  EXPECT_EQ(s.source, std::filesystem::path("scene.json"));
}

} // namespace
} // namespace rtr::scene
