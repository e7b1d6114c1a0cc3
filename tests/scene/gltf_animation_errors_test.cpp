// Bad skins, morph targets and animations in glTF: each case is one line that starts with the file and
// names the JSON path of the problem (so `rtr render` exits 2 with it); nothing asserts or crashes. Each
// case breaks one thing in a model that imports (checked first).
#include "gltf_test_files.h"

#include <cmath>

namespace rtr::scene::gltftest {
namespace {

std::string importError(ModelBuilder& b) {
  const fs::path file = b.write();
  return errorOf(importGltf(file), file);
}

// Node 0 (the triangle) animated by sampler 0 (keys at 0, 1) on translation.
ModelBuilder animated() {
  ModelBuilder b;
  const int times = b.floats({0, 1}, "SCALAR"), moves = b.floats({0, 0, 0, 1, 0, 0}, "VEC3");
  b.j["animations"] = {
      {{"samplers", {{{"input", times}, {"output", moves}}}},
       {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}}};
  return b;
}

// Node 0 skinned by skin 0 (joints: node 1), JOINTS_0 / WEIGHTS_0 on the triangle.
ModelBuilder skinned() {
  ModelBuilder b;
  b.j["nodes"][0]["skin"] = 0;
  b.j["nodes"].push_back({{"name", "bone"}});
  b.j["scenes"][0]["nodes"] = {0, 1};
  b.j["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] =
      b.accessor<uint8_t>({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, 5121, "VEC4");
  b.j["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] =
      b.floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  b.j["skins"] = {{{"joints", {1}}}};
  return b;
}

// The triangle with two morph targets (POSITION deltas).
ModelBuilder morphed() {
  ModelBuilder b;
  const int d0 = b.floats({0, 0, 0, 0, 0, 0, 0, 0, 1}, "VEC3"),
            d1 = b.floats({0, 0, 0, 0, 1, 0, 0, 0, 0}, "VEC3");
  b.j["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", d0}}, {{"POSITION", d1}}};
  return b;
}

json& channel(ModelBuilder& b) {
  return b.j["animations"][0]["channels"][0];
}
json& sampler(ModelBuilder& b) {
  return b.j["animations"][0]["samplers"][0];
}

TEST(gltfAnimationErrors, BaseModelsImport) {
  for (ModelBuilder b : {animated(), skinned(), morphed()}) {
    auto r = importGltf(b.write());
    EXPECT_TRUE(r.ok()) << r.error().message;
  }
}

TEST(gltfAnimationErrors, Samplers) {
  {
    ModelBuilder b = animated();
    sampler(b)["input"] = 99;
    EXPECT_CONTAINS(importError(b), ": $.animations[0].samplers[0].input: accessor 99 does not exist");
  }
  {
    ModelBuilder b = animated();
    sampler(b)["input"] = 1; // the VEC3 positions
    EXPECT_CONTAINS(importError(b),
                    ": $.animations[0].samplers[0].input: accessor 1 has type VEC3, expected SCALAR");
  }
  {
    ModelBuilder b = animated();
    sampler(b)["input"] = b.floats({0, 1, 1}, "SCALAR"); // 3 keys, and not increasing
    EXPECT_CONTAINS(importError(b),
                    ": $.animations[0].samplers[0].input: key times must strictly increase: key 2 "
                    "(1.000000) is not after key 1 (1.000000)");
  }
  {
    ModelBuilder b = animated();
    sampler(b)["input"] = b.floats({-1, 1}, "SCALAR");
    EXPECT_CONTAINS(importError(b),
                    ": $.animations[0].samplers[0].input: key time 0 (-1.000000) must be a finite "
                    "number of seconds >= 0");
  }
  {
    ModelBuilder b = animated();
    sampler(b)["output"] = b.floats({0, 0, 0, 1, 0, 0, 2, 0, 0}, "VEC3"); // 3 values for 2 keys
    EXPECT_CONTAINS(importError(b),
                    ": $.animations[0].samplers[0].output: accessor 4 has 3 elements, expected 2 "
                    "(1 per key time for translation)");
  }
  {
    ModelBuilder b = animated();
    sampler(b)["interpolation"] = "CUBICSPLINE"; // needs 3 elements per key
    EXPECT_CONTAINS(importError(b),
                    ": $.animations[0].samplers[0].output: accessor 3 has 2 elements, expected 6 "
                    "(3 per key time for translation, CUBICSPLINE)");
  }
  {
    ModelBuilder b = animated();
    sampler(b)["interpolation"] = "SMOOTH";
    EXPECT_CONTAINS(importError(b),
                    ": $.animations[0].samplers[0].interpolation: unknown interpolation 'SMOOTH' "
                    "(expected LINEAR, STEP or CUBICSPLINE)");
  }
  {
    ModelBuilder b = animated();
    sampler(b).erase("output");
    EXPECT_CONTAINS(importError(b), ": $.animations[0].samplers[0].output: must be an accessor index");
  }
}

TEST(gltfAnimationErrors, Channels) {
  {
    ModelBuilder b = animated();
    channel(b)["target"].erase("node");
    EXPECT_CONTAINS(importError(b), ": $.animations[0].channels[0].target.node: must be a node index");
  }
  {
    ModelBuilder b = animated();
    channel(b).erase("target");
    EXPECT_CONTAINS(importError(b), ": $.animations[0].channels[0].target: must be an object");
  }
  {
    ModelBuilder b = animated();
    channel(b)["target"]["node"] = 7;
    EXPECT_CONTAINS(importError(b),
                    ": $.animations[0].channels[0].target.node: node 7 does not exist (the file "
                    "has 1)");
  }
  {
    ModelBuilder b = animated();
    channel(b)["sampler"] = 3;
    EXPECT_CONTAINS(importError(b),
                    ": $.animations[0].channels[0].sampler: sampler 3 does not exist (the animation "
                    "has 1)");
  }
  {
    ModelBuilder b = animated();
    channel(b)["target"]["path"] = "pointer";
    EXPECT_CONTAINS(importError(b), ": $.animations[0].channels[0].target.path: unsupported path 'pointer'");
  }
  {
    ModelBuilder b = animated();
    channel(b)["target"]["path"] = "rotation"; // the sampler's VEC3 output
    EXPECT_CONTAINS(importError(b),
                    ": $.animations[0].samplers[0].output: accessor 3 has type VEC3, expected VEC4");
  }
  {
    ModelBuilder b = animated();
    b.j["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    EXPECT_CONTAINS(importError(b), ": $.animations[0].channels[0].target.node: node 0 has a matrix");
  }
  {
    ModelBuilder b = animated();
    channel(b)["target"]["path"] = "weights";
    EXPECT_CONTAINS(importError(b),
                    ": $.animations[0].channels[0].target.node: node 0 has no mesh with morph "
                    "targets for 'weights'");
  }
  {
    ModelBuilder b = animated();
    b.j["animations"][0]["channels"].push_back(channel(b));
    EXPECT_CONTAINS(importError(b),
                    ": $.animations[0].channels[1]: another channel of this animation already "
                    "drives translation of node 0");
  }
  {
    ModelBuilder b = animated();
    b.j["animations"][0]["channels"] = json::array();
    EXPECT_CONTAINS(importError(b), ": $.animations[0].channels: must be a non-empty array");
  }
  {
    ModelBuilder b = animated();
    channel(b)["target"]["path"] = "rotation";
    sampler(b)["output"] = b.floats({0, 0, 0, 1, 0, 0, 0, 0}, "VEC4");
    EXPECT_CONTAINS(importError(b),
                    ": $.animations[0].samplers[0].output: the rotation of key 1 has zero length");
  }
}

TEST(gltfAnimationErrors, Skins) {
  {
    ModelBuilder b = skinned();
    b.j["skins"][0]["joints"] = {1, 5};
    EXPECT_CONTAINS(importError(b), ": $.skins[0].joints[1]: node 5 does not exist (the file has 2)");
  }
  {
    ModelBuilder b = skinned();
    b.j["skins"][0]["joints"] = {1, 1};
    EXPECT_CONTAINS(importError(b), ": $.skins[0].joints[1]: node 1 is listed twice");
  }
  {
    ModelBuilder b = skinned();
    b.j["skins"][0]["joints"] = json::array();
    EXPECT_CONTAINS(importError(b), ": $.skins[0].joints: must list at least one joint node");
  }
  {
    ModelBuilder b = skinned();
    b.j["scenes"][0]["nodes"] = {0}; // the joint is not shown
    EXPECT_CONTAINS(importError(b),
                    ": $.nodes[0].skin: skin 0 cannot be used: $.skins[0].joints[0]: joint node 1 "
                    "is not in the shown scene");
  }
  {
    ModelBuilder b = skinned();
    b.j["nodes"][0]["skin"] = 4;
    EXPECT_CONTAINS(importError(b), ": $.nodes[0].skin: skin 4 does not exist (the file has 1)");
  }
  {
    ModelBuilder b = skinned();
    b.j["skins"][0]["inverseBindMatrices"] = 1; // VEC3 positions
    EXPECT_CONTAINS(importError(b),
                    ": $.skins[0].inverseBindMatrices: accessor 1 has type VEC3, expected MAT4");
  }
  {
    ModelBuilder b = skinned();
    b.j["skins"][0]["joints"] = {1, 0};
    b.j["skins"][0]["inverseBindMatrices"] =
        b.floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, "MAT4");
    EXPECT_CONTAINS(importError(b),
                    ": $.skins[0].inverseBindMatrices: accessor 4 has 1 matrices but the skin has "
                    "2 joints");
  }
  {
    ModelBuilder b = skinned();
    b.j["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] =
        b.accessor<uint8_t>({0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0}, 5121, "VEC4");
    b.j["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] =
        b.floats({1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 1, 0, 0, 0}, "VEC4");
    EXPECT_CONTAINS(importError(b),
                    ": $.meshes[0].primitives[0].attributes.JOINTS_0: joint 3 of vertex 1 is out of "
                    "range (the skin of $.nodes[0] has 1 joints)");
  }
  {
    ModelBuilder b = skinned();
    b.j["meshes"][0]["primitives"][0]["attributes"].erase("JOINTS_0");
    b.j["meshes"][0]["primitives"][0]["attributes"].erase("WEIGHTS_0");
    EXPECT_CONTAINS(importError(b),
                    ": $.meshes[0].primitives[0].attributes: JOINTS_0 and WEIGHTS_0 are missing "
                    "($.nodes[0] binds the mesh to skin 0)");
  }
}

TEST(gltfAnimationErrors, JointsAndWeights) {
  {
    ModelBuilder b = skinned();
    b.j["meshes"][0]["primitives"][0]["attributes"].erase("WEIGHTS_0");
    EXPECT_CONTAINS(importError(b),
                    ": $.meshes[0].primitives[0].attributes.JOINTS_0: needs WEIGHTS_0 as well");
  }
  {
    ModelBuilder b = skinned();
    b.j["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] =
        b.floats({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC4");
    EXPECT_CONTAINS(importError(b),
                    ": $.meshes[0].primitives[0].attributes.JOINTS_0: accessor 4 has unsupported "
                    "component type FLOAT");
  }
  {
    ModelBuilder b = skinned();
    b.j["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] =
        b.accessor<uint8_t>({255, 0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0}, 5121, "VEC4"); // not normalized
    EXPECT_CONTAINS(importError(b),
                    ": $.meshes[0].primitives[0].attributes.WEIGHTS_0: accessor 4 (UNSIGNED_BYTE) "
                    "must be normalized");
  }
  {
    ModelBuilder b = skinned();
    b.j["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] =
        b.floats({1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
    EXPECT_CONTAINS(importError(b),
                    ": $.meshes[0].primitives[0].attributes.WEIGHTS_0: the weights of vertex 1 sum "
                    "to 0");
  }
  {
    ModelBuilder b = skinned();
    b.j["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] =
        b.floats({1, 0, 0, 0, 2, -1, 0, 0, 1, 0, 0, 0}, "VEC4");
    EXPECT_CONTAINS(importError(b),
                    ": $.meshes[0].primitives[0].attributes.WEIGHTS_0: weight 1 of vertex 1 is "
                    "negative or not finite");
  }
  {
    ModelBuilder b = skinned();
    b.j["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = b.floats({1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
    EXPECT_CONTAINS(importError(b),
                    ": $.meshes[0].primitives[0].attributes.WEIGHTS_0: accessor 4 has 2 elements but "
                    "POSITION has 3");
  }
}

TEST(gltfAnimationErrors, MorphTargets) {
  {
    ModelBuilder b = morphed();
    b.j["meshes"][0]["weights"] = {0.5};
    EXPECT_CONTAINS(importError(b), ": $.meshes[0].weights: has 1 weights but the mesh has 2 morph targets");
  }
  {
    ModelBuilder b = morphed();
    b.j["nodes"][0]["weights"] = {1, 2, 3};
    EXPECT_CONTAINS(importError(b), ": $.nodes[0].weights: has 3 weights but mesh 0 has 2 morph targets");
  }
  {
    ModelBuilder b = morphed();
    b.j["meshes"][0]["primitives"][0]["targets"][1]["POSITION"] = b.floats({0, 0, 0, 0, 1, 0}, "VEC3");
    EXPECT_CONTAINS(importError(b),
                    ": $.meshes[0].primitives[0].targets[1].POSITION: accessor 4 has 2 elements but "
                    "POSITION has 3");
  }
  {
    ModelBuilder b = morphed();
    b.j["meshes"][0]["primitives"].push_back(b.j["meshes"][0]["primitives"][0]);
    b.j["meshes"][0]["primitives"][1].erase("targets");
    EXPECT_CONTAINS(importError(b),
                    ": $.meshes[0].primitives[1].targets: has 0 morph targets but primitive 0 has 2");
  }
  {
    ModelBuilder b = morphed();
    b.j["meshes"][0]["primitives"][0]["targets"][0]["NORMAL"] =
        b.floats({0, 0, 0, 0, 0, 0, 0, 0, NAN}, "VEC3");
    EXPECT_CONTAINS(importError(b), ": $.meshes[0].primitives[0].targets[0].NORMAL: element 2 is not finite");
  }
  {
    ModelBuilder b; // weights on a node without a mesh
    b.j["nodes"].push_back({{"weights", {1}}});
    b.j["scenes"][0]["nodes"] = {0, 1};
    EXPECT_CONTAINS(importError(b), ": $.nodes[1].weights: a node without a mesh has no weights");
  }
}

} // namespace
} // namespace rtr::scene::gltftest
