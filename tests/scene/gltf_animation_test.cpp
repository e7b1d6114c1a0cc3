// glTF node hierarchies, skins, morph targets and animations: files generated here whose answers are
// computed by hand in the comments, and the Khronos samples AnimatedTriangle, SimpleSkin, RiggedSimple and
// SimpleMorph (values decoded independently from their buffers with Python's base64 + struct; skipped
// when the samples are not installed).
#include "gltf_test_files.h"
#include "scene/animation.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace rtr::scene::gltftest {
namespace {

constexpr float kEps = 1e-6f;
const float kH = std::sqrt(0.5f); // sin 45 = cos 45

Scene importOk(const fs::path& file) {
  auto r = importGltf(file);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? std::move(r.value()) : Scene{};
}

void expectVec3(const glm::vec3& actual, const glm::vec3& expected, float eps = kEps) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(actual[k], expected[k], eps) << "component " << k;
}

void expectMat4(const glm::mat4& actual, const glm::mat4& expected, float eps = kEps) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(actual[c][r], expected[c][r], eps) << "column " << c << " row " << r;
}

glm::vec3 apply(const glm::mat4& m, const glm::vec3& p) {
  return glm::vec3(m * glm::vec4(p, 1.0f));
}

bool hasWarning(const Scene& s, const std::string& part) {
  return std::any_of(s.warnings.begin(), s.warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

// Skinning as §4.4 writes it (linear blend): Σ w_k M_k p, with the joint matrices in world space.
glm::vec3 skinned(const Scene& s, const Object& o, size_t vertex) {
  const Mesh& m = s.meshes[size_t(o.mesh)];
  const Skin& skin = s.skins[size_t(o.skin)];
  glm::vec3 out(0.0f);
  for (int k = 0; k < 4; ++k)
    out += m.weights[vertex][k] * apply(skin.jointMatrices[m.joints[vertex][k]], m.vertices[vertex].position);
  return out;
}

// ---- generated files ------------------------------------------------------------------------------

TEST(gltfAnimation, AnimatedNodeAtTimeTHasTheTransformComputedByHand) {
  // Node 0 (rest T = (1, 0, 0)): translation LINEAR over keys 0, 2 from (0,0,0) to (2,4,6); rotation STEP
  // over keys 0, 1: identity, then 90 degrees about +Z. At t = 1.5: T = (1.5, 3, 4.5) and R = Rz(90), so
  // the model matrix has columns (0,1,0), (-1,0,0), (0,0,1) and (1.5,3,4.5).
  ModelBuilder b;
  b.j["nodes"][0]["translation"] = {1, 0, 0};
  const int times = b.floats({0, 2}, "SCALAR"), moves = b.floats({0, 0, 0, 2, 4, 6}, "VEC3");
  const int steps = b.floats({0, 1}, "SCALAR"), turns = b.floats({0, 0, 0, 1, 0, 0, kH, kH}, "VEC4");
  b.j["animations"] = {{{"name", "go"},
                        {"samplers",
                         {{{"input", times}, {"output", moves}},
                          {{"input", steps}, {"output", turns}, {"interpolation", "STEP"}}}},
                        {"channels",
                         {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
                          {{"sampler", 1}, {"target", {{"node", 0}, {"path", "rotation"}}}}}}}};
  Scene s = importOk(b.write());
  ASSERT_EQ(s.animations.size(), 1u);
  EXPECT_EQ(s.animations[0].name, "go");
  EXPECT_EQ(animationRange(s), (std::pair<float, float>{0.0f, 2.0f}));
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].node, 0);
  // At import the pose is t = 0: the translation channel's first key (0,0,0) replaces the rest T.
  EXPECT_EQ(s.objects[0].transforms, std::vector<glm::mat4>{glm::mat4(1.0f)});
  ASSERT_TRUE(poseAt(s, 1.5f).ok());
  const glm::mat4 expected(glm::vec4(0, 1, 0, 0), glm::vec4(-1, 0, 0, 0), glm::vec4(0, 0, 1, 0),
                           glm::vec4(1.5f, 3, 4.5f, 1));
  expectMat4(s.objects[0].transforms.at(0), expected);
  ASSERT_TRUE(poseAt(s, 0.5f).ok()); // the rotation still holds its first key
  expectMat4(s.objects[0].transforms.at(0), glm::translate(glm::mat4(1.0f), {0.5f, 1, 1.5f}), 0);
}

TEST(gltfAnimation, KeysStartingLaterHoldTheirFirstValueAtImportAndUnanimatedNodesKeepTheirTrs) {
  // Node 0 is animated by keys at 1 and 2 (x from 5 to 6); node 1 (same mesh, T = (0, 3, 0)) is not.
  ModelBuilder b;
  b.j["nodes"][0]["translation"] = {1, 0, 0};
  b.j["nodes"].push_back({{"mesh", 0}, {"translation", {0, 3, 0}}});
  b.j["scenes"][0]["nodes"] = {0, 1};
  const int times = b.floats({1, 2}, "SCALAR"), moves = b.floats({5, 0, 0, 6, 0, 0}, "VEC3");
  b.j["animations"] = {
      {{"samplers", {{{"input", times}, {"output", moves}}}},
       {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}}};
  Scene s = importOk(b.write());
  ASSERT_EQ(s.objects.size(), 2u);
  expectVec3(glm::vec3(s.objects[0].transforms[0][3]), {5, 0, 0}, 0);
  expectVec3(glm::vec3(s.objects[1].transforms[0][3]), {0, 3, 0}, 0);
  ASSERT_TRUE(poseAt(s, 1.25f).ok());
  expectVec3(glm::vec3(s.objects[0].transforms[0][3]), {5.25f, 0, 0});
  expectVec3(glm::vec3(s.objects[1].transforms[0][3]), {0, 3, 0}, 0);
}

TEST(gltfAnimation, CubicSplineScaleFromAFile) {
  // Keys 0 and 2 (Δt = 2), per key (in-tangent, value, out-tangent): key 0 (-, (1,1,1), (1,0,0)), key 1
  // ((0,0,0), (2,1,1), -). At t = 1 (s = 0.5): x = 0.5*1 + 0.125*2*1 + 0.5*2 + 0 = 1.75; y = z = 1.
  ModelBuilder b;
  const int times = b.floats({0, 2}, "SCALAR");
  const int values = b.floats({0, 0, 0, 1, 1, 1, 1, 0, 0, 0, 0, 0, 2, 1, 1, 0, 0, 0}, "VEC3");
  b.j["animations"] = {
      {{"samplers", {{{"input", times}, {"output", values}, {"interpolation", "CUBICSPLINE"}}}},
       {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "scale"}}}}}}}};
  Scene s = importOk(b.write());
  ASSERT_EQ(s.animations.size(), 1u);
  EXPECT_EQ(s.animations[0].samplers[0].interpolation, Interpolation::CubicSpline);
  ASSERT_TRUE(poseAt(s, 1.0f).ok());
  const glm::mat4& m = s.objects[0].transforms[0];
  EXPECT_NEAR(m[0][0], 1.75f, kEps);
  EXPECT_NEAR(m[1][1], 1.0f, kEps);
  EXPECT_NEAR(m[2][2], 1.0f, kEps);
}

TEST(gltfAnimation, HierarchyIsKeptParentsFirst) {
  // Scene roots [2]; node 2 has children [1], node 1 has children [0] (the mesh). Depth-first: 2, 1, 0.
  // Node 2 has a matrix (T = (0, 0, 4)), node 1 T = (0, 2, 0), node 0 T = (1, 0, 0): world origin (1,2,4).
  ModelBuilder b;
  b.j["nodes"][0]["translation"] = {1, 0, 0};
  b.j["nodes"].push_back({{"name", "mid"}, {"children", {0}}, {"translation", {0, 2, 0}}});
  b.j["nodes"].push_back(
      {{"name", "top"}, {"children", {1}}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 4, 1}}});
  b.j["scenes"][0]["nodes"] = {2};
  Scene s = importOk(b.write());
  ASSERT_EQ(s.nodes.size(), 3u);
  EXPECT_EQ(s.nodes[0].name, "top");
  EXPECT_EQ(s.nodes[1].name, "mid");
  EXPECT_EQ(s.nodes[2].name, "tri");
  EXPECT_EQ(s.nodes[0].parent, -1);
  EXPECT_EQ(s.nodes[1].parent, 0);
  EXPECT_EQ(s.nodes[2].parent, 1);
  ASSERT_TRUE(s.nodes[0].matrix.has_value());
  EXPECT_EQ(s.nodes[1].translation, glm::vec3(0, 2, 0));
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].node, 2);
  EXPECT_EQ(s.objects[0].transforms[0], glm::translate(glm::mat4(1.0f), {1, 2, 4}));
}

TEST(gltfAnimation, CameraOnAnAnimatedNodeIsPlacedAtTimeZero) {
  // The camera's node moves from (0, 0, 7) at t = 0 (its rest T is (0, 0, 3)).
  ModelBuilder b;
  b.j["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}}};
  b.j["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 3}}});
  b.j["scenes"][0]["nodes"] = {0, 1};
  const int times = b.floats({0, 1}, "SCALAR"), moves = b.floats({0, 0, 7, 0, 0, 9}, "VEC3");
  b.j["animations"] = {
      {{"samplers", {{{"input", times}, {"output", moves}}}},
       {"channels", {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "translation"}}}}}}}};
  Scene s = importOk(b.write());
  ASSERT_EQ(s.cameras.size(), 1u);
  expectVec3(glm::vec3(s.cameras[0].cameraToWorld[3]), {0, 0, 7}, 0);
}

TEST(gltfAnimation, MorphTargetsDefaultAndNodeWeightsAndAWeightsChannel) {
  // Two targets: target 0 moves vertex 2 by (0, 0, 1) and turns its normal by (1, 0, 0); target 1 moves
  // vertex 1 by (0, 2, 0) and has a TANGENT (ignored, a warning). mesh.weights (0.25, 0.5). Node 0 has
  // no weights (defaults); node 1 (same mesh) has weights (1, -0.5) (negative weights are allowed). A
  // weights channel on node 0: keys 0, 1 from (0, 0) to (1, 1); at t = 0.5: (0.5, 0.5).
  ModelBuilder b;
  const int p0 = b.floats({0, 0, 0, 0, 0, 0, 0, 0, 1}, "VEC3"),
            n0 = b.floats({0, 0, 0, 0, 0, 0, 1, 0, 0}, "VEC3");
  const int p1 = b.floats({0, 0, 0, 0, 2, 0, 0, 0, 0}, "VEC3");
  const int t1 = b.floats({0, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC3");
  b.j["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", p0}, {"NORMAL", n0}},
                                                  {{"POSITION", p1}, {"TANGENT", t1}}};
  b.j["meshes"][0]["weights"] = {0.25, 0.5};
  b.j["nodes"].push_back({{"mesh", 0}, {"weights", {1, -0.5}}});
  b.j["scenes"][0]["nodes"] = {0, 1};
  const int times = b.floats({0, 1}, "SCALAR"), w = b.floats({0, 0, 1, 1}, "SCALAR");
  b.j["animations"] = {{{"samplers", {{{"input", times}, {"output", w}}}},
                        {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}}}};
  Scene s = importOk(b.write());
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  ASSERT_EQ(m.morphTargets.size(), 2u);
  ASSERT_EQ(m.morphTargets[0].position.size(), 3u);
  EXPECT_EQ(m.morphTargets[0].position[2], glm::vec3(0, 0, 1));
  EXPECT_EQ(m.morphTargets[0].normal[2], glm::vec3(1, 0, 0));
  EXPECT_EQ(m.morphTargets[1].position[1], glm::vec3(0, 2, 0));
  EXPECT_TRUE(m.morphTargets[1].normal.empty());
  EXPECT_EQ(m.defaultWeights, (std::vector<float>{0.25f, 0.5f}));
  EXPECT_TRUE(hasWarning(s,
                         "$.meshes[0].primitives[0].targets[1].TANGENT: morph target TANGENT deltas are not "
                         "supported, ignored"));
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].morphWeights, (std::vector<float>{0, 0})); // t = 0: the channel's first key
  EXPECT_EQ(s.objects[1].morphWeights, (std::vector<float>{1, -0.5f}));
  ASSERT_TRUE(poseAt(s, 0.5f).ok());
  EXPECT_EQ(s.objects[0].morphWeights, (std::vector<float>{0.5f, 0.5f}));
  EXPECT_EQ(s.objects[1].morphWeights, (std::vector<float>{1, -0.5f}));
  // Without the animation node 0 shows the mesh's default weights.
  s.animations.clear();
  s.nodes[size_t(s.objects[0].node)].weights.clear();
  ASSERT_TRUE(poseAt(s, 0.5f).ok());
  EXPECT_EQ(s.objects[0].morphWeights, (std::vector<float>{0.25f, 0.5f}));
}

// Node order in the file: 0 = mesh (skin 0), 1 = root joint at T (0, 1, 0), 2 = its child at T (0, 1, 0).
// The scene lists [1, 0], so Scene::nodes is 1, 2, 0 (depth-first) and the skin's joints [1, 2] become
// [0, 1]. Inverse bind matrices T(0,-1,0), T(0,-2,0): the bind pose is the rest pose, so at rest every
// joint matrix is the identity.
ModelBuilder skinnedModel(bool withInverseBind, int jointsType) {
  ModelBuilder b;
  b.j["nodes"][0]["skin"] = 0;
  b.j["nodes"].push_back({{"children", {2}}, {"translation", {0, 1, 0}}});
  b.j["nodes"].push_back({{"translation", {0, 1, 0}}});
  b.j["scenes"][0]["nodes"] = {1, 0};
  const int joints = jointsType == 5121
                         ? b.accessor<uint8_t>({0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}, 5121, "VEC4")
                         : b.accessor<uint16_t>({0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}, 5123, "VEC4");
  // Normalized bytes: (255, 0), (100, 50) -> renormalised (2/3, 1/3), (0, 255) -> (0, 1) on joint 1 (0).
  const int weights = b.accessor<uint8_t>({255, 0, 0, 0, 100, 50, 0, 0, 0, 255, 0, 0}, 5121, "VEC4", true);
  b.j["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] = joints;
  b.j["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = weights;
  json skin = {{"joints", {1, 2}}, {"name", "arm"}};
  if (withInverseBind)
    skin["inverseBindMatrices"] = b.floats(
        {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -2, 0, 1},
        "MAT4");
  b.j["skins"] = {skin};
  return b;
}

TEST(gltfAnimation, SkinJointsWeightsAndJointMatrices) {
  for (int jointsType : {5121, 5123}) {
    SCOPED_TRACE(jointsType);
    Scene s = importOk(skinnedModel(true, jointsType).write());
    ASSERT_EQ(s.skins.size(), 1u);
    EXPECT_EQ(s.skins[0].name, "arm");
    EXPECT_EQ(s.skins[0].joints, (std::vector<int>{0, 1}));
    ASSERT_EQ(s.objects.size(), 1u);
    EXPECT_EQ(s.objects[0].node, 2);
    EXPECT_EQ(s.objects[0].skin, 0);
    const Mesh& m = s.meshes[0];
    ASSERT_EQ(m.joints.size(), 3u);
    EXPECT_EQ(m.joints[1], glm::u16vec4(0, 1, 0, 0));
    EXPECT_NEAR(m.weights[1][0], 2.0f / 3.0f, kEps);
    EXPECT_NEAR(m.weights[1][1], 1.0f / 3.0f, kEps);
    EXPECT_EQ(m.weights[0], glm::vec4(1, 0, 0, 0));
    for (const glm::vec4& w : m.weights) EXPECT_NEAR(w.x + w.y + w.z + w.w, 1.0f, kEps);
    ASSERT_EQ(s.skins[0].jointMatrices.size(), 2u);
    EXPECT_EQ(s.skins[0].jointMatrices[0], glm::mat4(1.0f)); // T(0,1,0) T(0,-1,0)
    EXPECT_EQ(s.skins[0].jointMatrices[1], glm::mat4(1.0f)); // T(0,2,0) T(0,-2,0)
  }
}

TEST(gltfAnimation, SkinWithoutInverseBindMatricesUsesIdentity) {
  // Joint matrices are then the joints' world transforms: T(0,1,0) and T(0,2,0).
  Scene s = importOk(skinnedModel(false, 5121).write());
  ASSERT_EQ(s.skins.size(), 1u);
  EXPECT_EQ(s.skins[0].inverseBind, (std::vector<glm::mat4>(2, glm::mat4(1.0f))));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front(); // not tinygltf's "property is missing" note
  EXPECT_EQ(s.skins[0].jointMatrices[0], glm::translate(glm::mat4(1.0f), {0, 1, 0}));
  EXPECT_EQ(s.skins[0].jointMatrices[1], glm::translate(glm::mat4(1.0f), {0, 2, 0}));
}

TEST(gltfAnimation, FlatNormalCopiesKeepTheirJointsWeightsAndDeltas) {
  // Two triangles folded along their shared edge (vertices 1, 2), no NORMAL: flat normals split vertices
  // 1 and 2 into a copy per face. Each vertex has its own joint, weight pair and morph delta, so every
  // copy must carry the values of the vertex at its position.
  ModelBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 1}, "VEC3");
  const int idx = b.accessor<uint16_t>({0, 1, 2, 2, 1, 3}, 5123, "SCALAR");
  const int joints = b.accessor<uint8_t>({0, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3, 0, 0, 0}, 5121, "VEC4");
  const int weights = b.floats({1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 0.25f, 0.75f, 0, 0, 1, 0, 0, 0}, "VEC4");
  const int delta = b.floats({0, 0, 10, 0, 0, 11, 0, 0, 12, 0, 0, 13}, "VEC3");
  b.j["meshes"][0]["primitives"][0] = {
      {"attributes", {{"POSITION", pos}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}},
      {"indices", idx},
      {"targets", {{{"POSITION", delta}}}}};
  Scene s = importOk(b.write());
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  ASSERT_EQ(m.vertices.size(), 6u); // 4 + a copy each of vertices 1 and 2
  ASSERT_EQ(m.joints.size(), 6u);
  ASSERT_EQ(m.weights.size(), 6u);
  ASSERT_EQ(m.morphTargets.at(0).position.size(), 6u);
  const std::vector<glm::vec3> corners = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1}};
  const std::vector<float> firstWeight = {1, 0.5f, 0.25f, 1};
  for (size_t v = 0; v < 6; ++v) {
    const size_t original =
        size_t(std::find(corners.begin(), corners.end(), m.vertices[v].position) - corners.begin());
    ASSERT_LT(original, 4u) << "vertex " << v;
    EXPECT_EQ(m.joints[v].x, original) << "vertex " << v;
    EXPECT_EQ(m.weights[v].x, firstWeight[original]) << "vertex " << v;
    EXPECT_EQ(m.morphTargets[0].position[v].z, 10.0f + float(original)) << "vertex " << v;
  }
}

// ---- Khronos samples ------------------------------------------------------------------------------

Scene importSample(const std::string& model) {
  return importOk(samplePath(model));
}

TEST(gltfAnimationSamples, AnimatedTriangleRotatesAboutZ) {
  RTR_REQUIRE_SAMPLE("AnimatedTriangle");
  // One LINEAR rotation channel on node 0, keys 0, 0.25, 0.5, 0.75, 1 with (x, y, z, w) = (0,0,0,1),
  // (0,0,.707,.707), (0,0,1,0), (0,0,.707,-.707), (0,0,0,1): 0, 90, 180, 270, 360 degrees about +Z
  // (the last step is the shortest arc from 270 to 360, not back through 180).
  Scene s = importSample("AnimatedTriangle");
  ASSERT_EQ(s.animations.size(), 1u);
  ASSERT_EQ(s.animations[0].channels.size(), 1u);
  EXPECT_EQ(s.animations[0].channels[0].property, AnimatedProperty::Rotation);
  EXPECT_EQ(s.animations[0].samplers[0].input, (std::vector<float>{0, 0.25f, 0.5f, 0.75f, 1}));
  EXPECT_EQ(animationRange(s), (std::pair<float, float>{0.0f, 1.0f}));
  const struct {
    float t, degrees;
  } cases[] = {{0, 0},        {0.125f, 45},  {0.25f, 90}, {0.375f, 135},
               {0.625f, 225}, {0.875f, 315}, {1, 360},    {3, 360}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.t);
    ASSERT_TRUE(poseAt(s, c.t).ok());
    const float a = glm::radians(c.degrees);
    expectVec3(apply(s.objects[0].transforms[0], {1, 0, 0}), {std::cos(a), std::sin(a), 0}, 1e-5f);
  }
}

TEST(gltfAnimationSamples, SimpleSkin) {
  RTR_REQUIRE_SAMPLE("SimpleSkin");
  // Skin 0: joints [1, 2] (node 1 at T (0,1,0), node 2 its child), both inverse bind matrices T(0,-1,0):
  // at t = 0 (rotation key identity) every joint matrix is the identity. At t = 1 joint 1 is turned by key
  // 2, (0,0,.707,.707) = 90 degrees about +Z: M1 = T(0,1,0) Rz90 T(0,-1,0), so vertex 9 (0.5, 2, 0), fully
  // on joint 1, goes to T(0,1,0) Rz90 (0.5, 1, 0) = (-1, 1.5, 0); vertex 4 (-0.5, 1, 0), half on each,
  // to 0.5 (-0.5, 1, 0) + 0.5 T(0,1,0) Rz90 (-0.5, 0, 0) = 0.5 (-0.5, 1, 0) + 0.5 (0, 0.5, 0) = (-0.25, 0.75,
  // 0).
  Scene s = importSample("SimpleSkin");
  ASSERT_EQ(s.skins.size(), 1u);
  ASSERT_EQ(s.skins[0].joints.size(), 2u);
  ASSERT_EQ(s.objects.size(), 1u);
  const Object& o = s.objects[0];
  EXPECT_EQ(o.skin, 0);
  const Mesh& m = s.meshes[size_t(o.mesh)];
  ASSERT_EQ(m.joints.size(), 10u);
  EXPECT_EQ(m.joints[4], glm::u16vec4(0, 1, 0, 0));
  EXPECT_EQ(m.weights[4], glm::vec4(0.5f, 0.5f, 0, 0));
  EXPECT_EQ(m.weights[2], glm::vec4(0.75f, 0.25f, 0, 0));
  for (const glm::mat4& j : s.skins[0].jointMatrices) expectMat4(j, glm::mat4(1.0f));
  EXPECT_EQ(animationRange(s), (std::pair<float, float>{0.0f, 5.5f}));
  ASSERT_TRUE(poseAt(s, 1.0f).ok());
  expectVec3(skinned(s, o, 9), {-1, 1.5f, 0}, 1e-5f);
  expectVec3(skinned(s, o, 4), {-0.25f, 0.75f, 0}, 1e-5f);
  expectVec3(skinned(s, o, 0), m.vertices[0].position, 1e-6f); // on joint 0, which does not move
}

TEST(gltfAnimationSamples, RiggedSimpleIsInItsBindPoseAtTimeZero) {
  RTR_REQUIRE_SAMPLE("RiggedSimple");
  // Skin "Armature": joints Bone (node 3) and Bone.001 (node 4), 160 vertices on joints 0 and 1. What
  // holds at t = 0 (clamped to the first key, 0.0417 s): the skeleton is in the pose it was bound in, so
  // world(joint) x inverseBind is the same for both joints, and equal to the Z_UP root's matrix (x -> x,
  // y -> -z, z -> y), within 2e-6 (the file's numbers are rounded to float). Not the mesh node's world:
  // that also has the Armature node's 90 degree turn, which glTF says a skinned mesh ignores.
  Scene s = importSample("RiggedSimple");
  ASSERT_EQ(s.skins.size(), 1u);
  EXPECT_EQ(s.skins[0].name, "Armature");
  ASSERT_EQ(s.skins[0].joints.size(), 2u);
  EXPECT_EQ(s.nodes[size_t(s.skins[0].joints[0])].name, "Bone");
  EXPECT_EQ(s.nodes[size_t(s.skins[0].joints[1])].name, "Bone.001");
  ASSERT_EQ(s.objects.size(), 1u);
  const Mesh& m = s.meshes[size_t(s.objects[0].mesh)];
  ASSERT_EQ(m.joints.size(), 160u);
  for (size_t v = 0; v < m.joints.size(); ++v) {
    EXPECT_LE(std::max({m.joints[v].x, m.joints[v].y, m.joints[v].z, m.joints[v].w}), 1) << v;
    EXPECT_NEAR(m.weights[v].x + m.weights[v].y + m.weights[v].z + m.weights[v].w, 1.0f, 1e-6f) << v;
  }
  const glm::mat4 zUp(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, -1, 0), glm::vec4(0, 1, 0, 0),
                      glm::vec4(0, 0, 0, 1));
  ASSERT_EQ(s.skins[0].jointMatrices.size(), 2u);
  expectMat4(s.skins[0].jointMatrices[0], zUp, 2e-6f);
  expectMat4(s.skins[0].jointMatrices[1], zUp, 2e-6f);
  EXPECT_GT(glm::length(glm::vec3(s.objects[0].transforms[0][0]) - glm::vec3(zUp[0])), 1.0f);
  // The animation: translation, rotation and scale of Bone.001 over [0.0417, 2.0833].
  ASSERT_EQ(s.animations.size(), 1u);
  EXPECT_EQ(s.animations[0].channels.size(), 3u);
  EXPECT_NEAR(animationRange(s).first, 0.0416666f, 1e-6f);
  EXPECT_NEAR(animationRange(s).second, 2.0833330f, 1e-6f);
}

TEST(gltfAnimationSamples, SimpleMorphHasTwoTargetsAndAWeightsAnimation) {
  RTR_REQUIRE_SAMPLE("SimpleMorph");
  // Targets move vertex 2 by (-1, 1, 0) and (1, 1, 0); mesh.weights (0.5, 0.5). The weights channel, keys
  // 0..4: (0,0), (0,1), (1,1), (1,0), (0,0).
  Scene s = importSample("SimpleMorph");
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  ASSERT_EQ(m.morphTargets.size(), 2u);
  EXPECT_EQ(m.morphTargets[0].position.at(2), glm::vec3(-1, 1, 0));
  EXPECT_EQ(m.morphTargets[1].position.at(2), glm::vec3(1, 1, 0));
  EXPECT_EQ(m.morphTargets[0].position.at(0), glm::vec3(0));
  EXPECT_TRUE(m.morphTargets[0].normal.empty());
  EXPECT_EQ(m.defaultWeights, (std::vector<float>{0.5f, 0.5f}));
  ASSERT_EQ(s.animations.size(), 1u);
  EXPECT_EQ(s.animations[0].channels.at(0).property, AnimatedProperty::Weights);
  const struct {
    float t;
    std::vector<float> w;
  } cases[] = {{0, {0, 0}}, {0.5f, {0, 0.5f}}, {1.5f, {0.5f, 1}},
               {2, {1, 1}}, {3.5f, {0.5f, 0}}, {9, {0, 0}}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.t);
    ASSERT_TRUE(poseAt(s, c.t).ok());
    EXPECT_EQ(s.objects[0].morphWeights, c.w);
  }
}

} // namespace
} // namespace rtr::scene::gltftest
