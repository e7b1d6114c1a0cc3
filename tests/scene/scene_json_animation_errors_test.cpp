// Bad "parent", "animation", "skin", "morph" and "matrix" input: one line each, with the JSON path and the
// nearest valid name where there is one.
#include "scene/load.h"

#include <gtest/gtest.h>

namespace rtr::scene {
namespace {

std::string errorOf(const std::string& text) {
  auto r = parseSceneJson(text, "scene.json");
  if (r.ok()) return "(parsed without error)";
  EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << "message must be one line";
  return r.error().message;
}

// A scene whose objects are `objects` (JSON array members).
std::string scene(const std::string& objects) {
  return R"({"objects": [)" + objects + "]}";
}

// One cube object with the extra members `members`.
std::string cubeWith(const std::string& members) {
  return scene(R"({"name": "o", "mesh": {"type": "cube"}, )" + members + "}");
}

TEST(SceneJsonHierarchyErrors, Parents) {
  EXPECT_EQ(
      errorOf(scene(
          R"({"name": "base", "mesh": {"type": "cube"}}, {"mesh": {"type": "cube"}, "parent": "bas"})")),
      "scene.json: $.objects[1].parent: unknown object 'bas' (did you mean 'base'?)");
  EXPECT_EQ(errorOf(scene(R"({"name": "a", "parent": "b", "mesh": {"type": "cube"}},
                             {"name": "b", "parent": "c", "mesh": {"type": "cube"}},
                             {"name": "c", "parent": "a", "mesh": {"type": "cube"}})")),
            "scene.json: $.objects[0].parent: parent cycle: a -> b -> c -> a");
  EXPECT_EQ(errorOf(cubeWith(R"("parent": "o")")),
            "scene.json: $.objects[0].parent: an object cannot be its own parent");
  EXPECT_EQ(errorOf(scene(R"({"name": "x", "mesh": {"type": "cube"}}, {"name": "x", "mesh": {"type": "cube"}},
                             {"mesh": {"type": "cube"}, "parent": "x"})")),
            "scene.json: $.objects[2].parent: 2 objects are named 'x'; a parent's name must be unique");
  EXPECT_EQ(
      errorOf(scene(R"({"name": "row", "mesh": {"type": "cube"}, "instances": [{}]},
                             {"mesh": {"type": "cube"}, "parent": "row"})")),
      "scene.json: $.objects[1].parent: 'row' has \"instances\" and cannot be a parent (its copies have "
      "fixed transforms)");
  EXPECT_EQ(errorOf(cubeWith(R"("parent": 3)")),
            "scene.json: $.objects[0].parent: expected a string, got number");
}

TEST(SceneJsonHierarchyErrors, GroupsAndInstances) {
  EXPECT_EQ(errorOf(scene(R"({"name": "g", "material": "m"})")),
            "scene.json: $.objects[0].material: an entry without \"mesh\" is a group (a transform for its "
            "children) and has no \"material\"");
  EXPECT_EQ(errorOf(cubeWith(R"("instances": [{}], "animation": {"times": [0], "translate": [[0, 0, 0]]})")),
            "scene.json: $.objects[0].instances: an object with \"instances\" cannot also have \"parent\", "
            "\"animation\" or \"skin\" (its copies have fixed transforms)");
  EXPECT_EQ(errorOf(cubeWith(R"("instances": {"count": 0, "step": {}})")),
            "scene.json: $.objects[0].instances.count: must be in [1, 65536] (got 0)");
  EXPECT_EQ(errorOf(cubeWith(R"("instances": {"count": 3, "stpe": {}})")),
            "scene.json: $.objects[0].instances: unknown key 'stpe' (did you mean 'step'?)");
  EXPECT_EQ(errorOf(cubeWith(R"("instances": {"count": 3})")),
            "scene.json: $.objects[0].instances: missing required key 'step'");
}

TEST(SceneJsonHierarchyErrors, Matrices) {
  EXPECT_EQ(errorOf(cubeWith(R"("transform": {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0]})")),
            "scene.json: $.objects[0].transform.matrix: expected an array of 16 numbers, got an array of 15");
  EXPECT_EQ(
      errorOf(cubeWith(R"("transform": {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.5, 0, 0, 0, 1]})")),
      "scene.json: $.objects[0].transform.matrix: the bottom row (elements 3, 7, 11, 15) must be 0, 0, "
      "0, 1: an affine transform");
  EXPECT_EQ(
      errorOf(cubeWith(R"("transform": {"matrix": [-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]})")),
      "scene.json: $.objects[0].transform.matrix: the determinant must be > 0 (reflections are not "
      "supported)");
  EXPECT_EQ(
      errorOf(cubeWith(
          R"("transform": {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], "scale": 2})")),
      "scene.json: $.objects[0].transform: give either \"matrix\" or \"translate\"/\"rotate\"/\"scale\", "
      "not both");
  EXPECT_EQ(
      errorOf(cubeWith(R"("transform": {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]},
                               "animation": {"times": [0], "translate": [[0, 0, 0]]})")),
      "scene.json: $.objects[0].animation.translate: an object whose transform is a \"matrix\" cannot be "
      "animated by translate/rotate/scale (give its transform as translate/rotate/scale)");
}

TEST(SceneJsonAnimationErrors, KeysAndTimes) {
  EXPECT_EQ(errorOf(cubeWith(
                R"("animation": {"times": [0, 2, 1], "translate": [[0, 0, 0], [1, 0, 0], [2, 0, 0]]})")),
            "scene.json: $.objects[0].animation.times[2]: key times must increase (got 1 after 2)");
  EXPECT_EQ(errorOf(cubeWith(R"("animation": {"times": [-1, 0], "scale": [1, 2]})")),
            "scene.json: $.objects[0].animation.times[0]: must be >= 0 (got -1)");
  EXPECT_EQ(errorOf(cubeWith(R"("animation": {"times": [0, 1], "translate": [[0, 0, 0]]})")),
            "scene.json: $.objects[0].animation.translate: expected 2 values (one per key time), got 1");
  EXPECT_EQ(errorOf(cubeWith(R"("animation": {"times": [0, 1], "transalte": [[0, 0, 0], [1, 1, 1]]})")),
            "scene.json: $.objects[0].animation: unknown key 'transalte' (did you mean 'translate'?)");
  EXPECT_EQ(errorOf(cubeWith(R"("animation": {"times": [0, 1], "interpolation": "cubik", "scale": [1, 2]})")),
            "scene.json: $.objects[0].animation.interpolation: unknown value 'cubik' (did you mean 'cubic'? "
            "valid: step, linear, cubic)");
  EXPECT_EQ(
      errorOf(cubeWith(R"("animation": {"times": [0]})")),
      "scene.json: $.objects[0].animation: give at least one of \"translate\", \"rotate\", \"hpr_deg\", "
      "\"axis\" + \"angle_deg\", \"scale\", \"weights\"");
  EXPECT_EQ(errorOf(cubeWith(R"("animation": {"scale": [1]})")),
            "scene.json: $.objects[0].animation: missing required key 'times'");
  EXPECT_EQ(errorOf(cubeWith(R"("animation": [])")),
            "scene.json: $.objects[0].animation: must list at least one track");
  EXPECT_EQ(errorOf(cubeWith(R"("animation": [{"times": [0], "scale": [1]}, {"times": [1], "scale": [2]}])")),
            "scene.json: $.objects[0].animation[1].scale: this property is animated already, by "
            "$.objects[0].animation[0].scale");
  EXPECT_EQ(errorOf(cubeWith(R"("animation": {"times": [0], "scale": [0]})")),
            "scene.json: $.objects[0].animation.scale[0]: must be > 0 (got 0)");
}

TEST(SceneJsonAnimationErrors, Rotations) {
  EXPECT_EQ(errorOf(cubeWith(R"("animation": {"times": [0], "rotate": [{"axis": [0, 1, 0]}]})")),
            "scene.json: $.objects[0].animation.rotate[0]: missing required key 'angle_deg'");
  EXPECT_EQ(
      errorOf(cubeWith(
          R"("animation": {"times": [0], "hpr_deg": [[0, 0, 0]], "rotate": [{"hpr_deg": [0, 0, 0]}]})")),
      "scene.json: $.objects[0].animation: give at most one of \"rotate\", \"hpr_deg\", or \"axis\" + "
      "\"angle_deg\"");
  EXPECT_EQ(
      errorOf(cubeWith(R"("animation": {"times": [0], "scale": [1], "rotation_space": "euler"})")),
      "scene.json: $.objects[0].animation.rotation_space: \"rotation_space\" applies to \"hpr_deg\" keys");
  EXPECT_EQ(
      errorOf(cubeWith(R"("animation": {"times": [0], "hpr_deg": [[0, 0, 0]], "rotation_space": "eular"})")),
      "scene.json: $.objects[0].animation.rotation_space: unknown value 'eular' (did you mean 'euler'? "
      "valid: quaternion, euler)");
  EXPECT_EQ(errorOf(cubeWith(R"("animation": {"times": [0], "angle_deg": [0]})")),
            "scene.json: $.objects[0].animation: missing required key 'axis'");
  EXPECT_EQ(errorOf(cubeWith(R"("animation": {"times": [0, 1], "axis": [0, 0, 0], "angle_deg": [0, 1]})")),
            "scene.json: $.objects[0].animation.axis: axis must not be zero");
  EXPECT_EQ(errorOf(cubeWith(R"("animation": {"times": [0, 1], "axis": [0, 1, 0], "angle_deg": [0, 1e30]})")),
            "scene.json: $.objects[0].animation.angle_deg: the angles change too much to sample (more than "
            "100000 keys); use smaller steps");
}

TEST(SceneJsonAnimationErrors, MorphTargetsAndWeights) {
  EXPECT_EQ(
      errorOf(cubeWith(R"("animation": {"times": [0], "weights": [1]})")),
      "scene.json: $.objects[0].animation.weights: the object's mesh has no morph targets (give the mesh a "
      "\"morph\" shape)");
  EXPECT_EQ(
      errorOf(cubeWith(R"("morph_weights": 1)")),
      "scene.json: $.objects[0].morph_weights: the mesh has no morph targets (give the mesh a \"morph\" "
      "shape)");
  EXPECT_EQ(errorOf(scene(R"({"mesh": {"type": "sphere", "morph": {"type": "cone"}}})")),
            "scene.json: $.objects[0].mesh.morph.type: unknown value 'cone' (valid: sphere, cube)");
  EXPECT_EQ(errorOf(scene(R"({"mesh": {"type": "sphere", "morph": {"type": "cube", "radius": 1}}})")),
            "scene.json: $.objects[0].mesh.morph: unknown key 'radius' (valid: type, size)");
  EXPECT_EQ(errorOf(scene(R"({"mesh": {"type": "sphere", "morph": [{"type": "cube"}, {"type": "sphere"}]},
                             "morph_weights": 1})")),
            "scene.json: $.objects[0].morph_weights: expected an array of 2 numbers (one per morph target)");
  EXPECT_EQ(
      errorOf(scene(R"({"mesh": {"type": "sphere", "morph": {"type": "cube"}},
                             "animation": {"times": [0], "weights": [[1, 2]]}})")),
      "scene.json: $.objects[0].animation.weights[0]: expected an array of 1 numbers, got an array of 2");
}

TEST(SceneJsonSkinErrors, BonesAndSkins) {
  EXPECT_EQ(errorOf(cubeWith(R"("skin": {})")),
            "scene.json: $.objects[0].skin: \"skin\" needs a mesh with \"bones\" (a cylinder: {\"type\": "
            "\"cylinder\", \"bones\": 4})");
  EXPECT_EQ(errorOf(scene(R"({"mesh": {"type": "cylinder", "bones": 3}})")),
            "scene.json: $.objects[0].mesh: a mesh with \"bones\" needs a \"skin\" on its object");
  EXPECT_EQ(errorOf(scene(R"({"mesh": {"type": "cylinder", "bones": 1}, "skin": {}})")),
            "scene.json: $.objects[0].mesh.bones: must be in [2, 64] (got 1)");
  EXPECT_EQ(errorOf(scene(R"({"mesh": {"type": "cylinder", "bones": 2}, "skin": {"method": "dqs"}})")),
            "scene.json: $.objects[0].skin.method: unknown value 'dqs' (valid: linear, dual-quaternion)");
  EXPECT_EQ(errorOf(scene(R"({"mesh": {"type": "cylinder", "bones": 2}, "skin": {"twsit": 90}})")),
            "scene.json: $.objects[0].skin: unknown key 'twsit' (did you mean 'twist'?)");
  EXPECT_EQ(
      errorOf(scene(R"({"mesh": {"type": "cylinder", "bones": 2}, "transform": {"scale": 2},
                             "skin": {"method": "dual-quaternion"}})")),
      "scene.json: $.objects[0].skin.method: dual-quaternion skinning needs rigid joints: give the object "
      "no \"scale\" or \"matrix\"");
  EXPECT_EQ(
      errorOf(scene(R"({"mesh": {"type": "cylinder", "bones": 2}, "skin": {"animation": {"times": [0]}}})")),
      "scene.json: $.objects[0].skin.animation: give \"twist\" or \"bend\" keys (or both)");
  EXPECT_EQ(errorOf(scene(R"({"mesh": {"type": "cylinder", "bones": 2},
                             "skin": {"animation": {"times": [0, 1], "bend": [0]}}})")),
            "scene.json: $.objects[0].skin.animation.bend: expected 2 values (one per key time), got 1");
  EXPECT_EQ(
      errorOf(scene(R"({"mesh": {"type": "sphere", "bones": 2}})")),
      "scene.json: $.objects[0].mesh: unknown key 'bones' (valid: type, radius, slices, stacks, morph)");
}

} // namespace
} // namespace rtr::scene
