// Every kind of bad scene file gives one line naming the file and where the problem is.
#include "scene/load.h"
#include "support/paths.h"

#include <fstream>
#include <gtest/gtest.h>

namespace rtr::scene {
namespace {

std::string errorOf(const std::string& text) {
  auto r = parseSceneJson(text, "scene.json");
  if (r.ok()) return "(parsed without error)";
  EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << "message must be one line";
  return r.error().message;
}

// A scene with one cube object whose object body is `extra` (JSON members, may be empty).
std::string withObject(const std::string& members) {
  return R"({"materials": {"steel": {}, "gold": {}}, "objects": [{"mesh": {"type": "cube"})" +
         (members.empty() ? "" : ", " + members) + "}]}";
}

TEST(SceneJsonErrors, MissingFile) {
  auto r = loadScene("/nonexistent/dir/scene.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "/nonexistent/dir/scene.json: no such file");
}

TEST(SceneJsonErrors, UnsupportedExtension) {
  const auto path = test::testOutputDir() / "scene_json_errors_scene.txt";
  std::ofstream(path) << "{}";
  auto r = loadScene(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            path.string() + ": unknown extension '.txt' (scenes are .json, .gltf or .glb)");
}

TEST(SceneJsonErrors, SyntaxErrorHasExactLineAndColumn) {
  // Line 3 is `    {"mesh": {"type": "cube"},}`: the '}' after the trailing comma is column 31.
  const std::string text = "{\n  \"objects\": [\n    {\"mesh\": {\"type\": \"cube\"},}\n  ]\n}\n";
  EXPECT_EQ(errorOf(text),
            "scene.json:3:31: syntax error while parsing object key - unexpected '}'; expected "
            "string literal");
}

TEST(SceneJsonErrors, SyntaxErrorThroughLoadSceneNamesTheFile) {
  const auto path = test::testOutputDir() / "scene_json_errors_bad.json";
  std::ofstream(path) << "{\n\n   \"objects\" [] }";
  auto r = loadScene(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message.rfind(path.string() + ":3:14: ", 0), 0u) << r.error().message;
}

TEST(SceneJsonErrors, UnknownKeySuggestsTheNearestAndGivesThePath) {
  EXPECT_EQ(errorOf(withObject(R"("matrial": "steel")")),
            "scene.json: $.objects[0]: unknown key 'matrial' (did you mean 'material'?)");
  EXPECT_EQ(errorOf(R"({"objects": [], "camera": {"yfov": 40}})"),
            "scene.json: $.camera: unknown key 'yfov' (did you mean 'yfov_deg'?)");
  EXPECT_EQ(errorOf(R"({"objects": [], "lightz": []})"),
            "scene.json: $: unknown key 'lightz' (did you mean 'lights'?)");
  EXPECT_EQ(errorOf(withObject(R"("transform": {"rotate": {"euler": [0, 0, 0]}})")),
            "scene.json: $.objects[0].transform.rotate: unknown key 'euler' (did you mean 'euler_deg'?)");
}

TEST(SceneJsonErrors, WrongType) {
  EXPECT_EQ(errorOf(R"({"objects": [], "camera": {"near": "0.1"}})"),
            "scene.json: $.camera.near: expected a number, got string");
  EXPECT_EQ(errorOf(R"({"objects": {}})"), "scene.json: $.objects: expected an array of objects, got object");
  EXPECT_EQ(errorOf(withObject(R"("transform": {"translate": [1, "2", 3]})")),
            "scene.json: $.objects[0].transform.translate[1]: expected a number, got string");
  EXPECT_EQ(errorOf(R"({"objects": [], "materials": {"m": {"double_sided": 1}}})"),
            "scene.json: $.materials.m.double_sided: expected true or false, got number");
}

TEST(SceneJsonErrors, WrongArrayLength) {
  EXPECT_EQ(
      errorOf(withObject(R"("transform": {"translate": [1, 2]})")),
      "scene.json: $.objects[0].transform.translate: expected an array of 3 numbers, got an array of 2");
  EXPECT_EQ(errorOf(R"({"objects": [], "clear": [0, 0]})"),
            "scene.json: $.clear: expected an array of 3 or 4 numbers, got an array of 2");
}

TEST(SceneJsonErrors, OutOfRange) {
  EXPECT_EQ(errorOf(R"({"objects": [{"mesh": {"type": "sphere", "radius": -1}}]})"),
            "scene.json: $.objects[0].mesh.radius: must be > 0 (got -1)");
  EXPECT_EQ(errorOf(R"({"objects": [{"mesh": {"type": "sphere", "slices": 2}}]})"),
            "scene.json: $.objects[0].mesh.slices: must be in [3, 1024] (got 2)");
  EXPECT_EQ(errorOf(R"({"objects": [{"mesh": {"type": "sphere", "stacks": 1}}]})"),
            "scene.json: $.objects[0].mesh.stacks: must be in [2, 1024] (got 1)");
  EXPECT_EQ(errorOf(R"({"objects": [], "materials": {"m": {"alpha_cutoff": 1.5}}})"),
            "scene.json: $.materials.m.alpha_cutoff: must be in [0, 1] (got 1.5)");
  EXPECT_EQ(errorOf(R"({"objects": [], "camera": {"yfov_deg": 180}})"),
            "scene.json: $.camera.yfov_deg: must be in (0, 180) (got 180)");
  EXPECT_EQ(errorOf(R"({"objects": [], "camera": {"near": 1, "far": 0.5}})"),
            "scene.json: $.camera.far: must be > near");
  EXPECT_EQ(errorOf(withObject(R"("transform": {"scale": [1, 0, 1]})")),
            "scene.json: $.objects[0].transform.scale[1]: must be > 0 (got 0)");
  EXPECT_EQ(
      errorOf(R"({"objects": [{"mesh": {"type": "torus", "major_radius": 0.2, "minor_radius": 0.3}}]})"),
      "scene.json: $.objects[0].mesh: minor_radius must be < major_radius");
  EXPECT_EQ(errorOf(withObject(R"("transform": {"rotate": {"quaternion": [0, 0, 0, 0]}})")),
            "scene.json: $.objects[0].transform.rotate.quaternion: quaternion must not be zero");
  EXPECT_EQ(errorOf(R"({"objects": [], "lights": [{"direction": [0, 0, 0]}]})"),
            "scene.json: $.lights[0].direction: direction must not be zero");
  EXPECT_EQ(errorOf(R"({"objects": [{"mesh": {"type": "cube", "size": 1e39}}]})"),
            "scene.json: $.objects[0].mesh.size: must be a finite number (got 1e+39)");
}

TEST(SceneJsonErrors, MissingRequiredKeys) {
  EXPECT_EQ(errorOf(R"({"objects": [{"name": "a"}]})"),
            "scene.json: $.objects[0]: missing required key 'mesh' (an entry without a mesh is a group, "
            "which must be some object's \"parent\")");
  EXPECT_EQ(errorOf(R"({"lights": []})"), "scene.json: $: missing required key 'objects'");
  EXPECT_EQ(errorOf(R"({"objects": [], "lights": [{"irradiance": 1}]})"),
            "scene.json: $.lights[0]: missing required key 'direction'");
  EXPECT_EQ(errorOf(R"({"objects": [], "camera": {"look_at": {"eye": [0, 0, 1]}}})"),
            "scene.json: $.camera.look_at: missing required key 'target'");
}

TEST(SceneJsonErrors, UnknownMaterialSuggestsTheNearestName) {
  EXPECT_EQ(errorOf(withObject(R"("material": "stel")")),
            "scene.json: $.objects[0].material: unknown material 'stel' (did you mean 'steel'?)");
  EXPECT_EQ(errorOf(withObject(R"("material": "wood")")),
            "scene.json: $.objects[0].material: unknown material 'wood' (valid: steel, gold)");
}

TEST(SceneJsonErrors, BadNamesListTheValidOnes) {
  EXPECT_EQ(errorOf(R"({"objects": [{"mesh": {"type": "sphear"}}]})"),
            "scene.json: $.objects[0].mesh.type: unknown value 'sphear' (did you mean 'sphere'? valid: cube, "
            "sphere, plane, torus, cylinder, cone)");
  EXPECT_EQ(errorOf(R"({"objects": [], "materials": {"m": {"shading": "smooth"}}})"),
            "scene.json: $.materials.m.shading: unknown value 'smooth' (valid: flat, gouraud, phong)");
  EXPECT_EQ(
      errorOf(R"({"objects": [], "materials": {"m": {"effect": "litt"}}})"),
      "scene.json: $.materials.m.effect: unknown effect 'litt' (did you mean 'lit'?); or give a path to "
      "an effect .json file");
}

TEST(SceneJsonErrors, ConflictingForms) {
  EXPECT_EQ(
      errorOf(withObject(R"("transform": {"rotate": {"euler_deg": [0, 0, 0], "quaternion": [0, 0, 0, 1]}})")),
      "scene.json: $.objects[0].transform.rotate: give exactly one of \"euler_deg\", \"hpr_deg\", "
      "\"axis\" + \"angle_deg\", or \"quaternion\"");
  EXPECT_EQ(errorOf(R"({"objects": [], "camera": {}, "cameras": []})"),
            "scene.json: $: give either \"camera\" or \"cameras\", not both");
  EXPECT_EQ(errorOf(R"({"objects": [], "camera": {"type": "orthographic", "xmag": 1, "left": -1}})"),
            "scene.json: $.camera: give either \"left\"/\"right\"/\"bottom\"/\"top\" or \"xmag\"/\"ymag\", "
            "not both");
  EXPECT_EQ(errorOf(R"({"objects": [], "camera": {"look_at": {"eye": [0, 1, 0], "target": [0, 0, 0]}}})"),
            "scene.json: $.camera.look_at: up must not be parallel to target - eye");
}

TEST(SceneJsonErrors, MissingReferencedFiles) {
  const std::string dir = (test::testOutputDir() / "nowhere").string();
  auto r = parseSceneJson(R"({"objects": [{"mesh": {"gltf": "missing.glb"}}]})",
                          test::testOutputDir() / "nowhere" / "s.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("$.objects[0].mesh.gltf: no such file '" + dir + "/missing.glb'"),
            std::string::npos)
      << r.error().message;
  auto e = parseSceneJson(R"({"objects": [], "materials": {"m": {"effect": "fx/none.json"}}})",
                          test::testOutputDir() / "nowhere" / "s.json");
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("$.materials.m.effect: no such effect file '" + dir + "/fx/none.json'"),
            std::string::npos)
      << e.error().message;
}

TEST(SceneJsonErrors, EmptyInstancesAndUnknownCameraType) {
  EXPECT_EQ(errorOf(withObject(R"("instances": [])")),
            "scene.json: $.objects[0].instances: must list at least one transform");
  EXPECT_EQ(errorOf(R"({"objects": [], "cameras": [{}, {"type": "fisheye"}]})"),
            "scene.json: $.cameras[1].type: unknown value 'fisheye' (valid: perspective, orthographic)");
}

} // namespace
} // namespace rtr::scene
