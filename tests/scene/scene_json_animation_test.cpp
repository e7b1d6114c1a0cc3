// Scene files with "parent", "animation", "matrix", "hpr_deg" and instance generators: the JSON becomes the
// right Scene::nodes and Scene::animations, and posing the scene (poseAt) puts objects where a hand
// computation says. Expected values are derived by hand in the comments.
#include "scene/load.h"
#include "support/paths.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

namespace rtr::scene {
namespace {

Scene parseOk(const std::string& text) {
  auto r = parseSceneJson(text, "scene.json");
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? std::move(*r) : Scene{};
}

void pose(Scene& s, float t) {
  auto r = poseAt(s, t);
  ASSERT_TRUE(r.ok()) << r.error().message;
}

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) {
  return glm::vec3(m * glm::vec4(p, 1.0f));
}

#define EXPECT_VEC_NEAR(a, b, tol)                                                                           \
  do {                                                                                                       \
    const glm::vec3 a_ = (a), b_ = (b);                                                                      \
    EXPECT_LT(glm::distance(a_, b_), (tol)) << "(" << a_.x << ", " << a_.y << ", " << a_.z << ") vs ("       \
                                            << b_.x << ", " << b_.y << ", " << b_.z << ")";                  \
  } while (0)

const Object& objectNamed(const Scene& s, const std::string& name) {
  for (const Object& o : s.objects)
    if (o.name == name) return o;
  ADD_FAILURE() << "no object " << name;
  static Object none;
  return none;
}

glm::vec3 originOf(const Scene& s, const std::string& name) {
  const Object& o = objectNamed(s, name);
  return o.transforms.empty() ? glm::vec3(NAN) : apply(o.transforms[0], {0, 0, 0});
}

TEST(SceneJsonHierarchy, ChildTransformIsRelativeToItsParent) {
  // The child comes first in the file; its node must still come after its parent's.
  Scene s = parseOk(R"({"objects": [
    {"name": "child", "parent": "base", "mesh": {"type": "cube"}, "transform": {"translate": [2, 0, 0]}},
    {"name": "base", "mesh": {"type": "cube"},
     "transform": {"translate": [1, 0, 0], "rotate": {"axis": [0, 1, 0], "angle_deg": 90}}},
    {"name": "loose", "mesh": {"type": "cube"}, "transform": {"translate": [5, 0, 0]}}]})");
  ASSERT_EQ(s.nodes.size(), 2u) << "only objects in a hierarchy get nodes";
  const Object& child = objectNamed(s, "child");
  const Object& base = objectNamed(s, "base");
  ASSERT_GE(child.node, 0);
  ASSERT_GE(base.node, 0);
  EXPECT_LT(base.node, child.node);
  EXPECT_EQ(s.nodes[size_t(child.node)].parent, base.node);
  EXPECT_EQ(objectNamed(s, "loose").node, -1);
  // world(child) = T(1,0,0)·Ry(90)·T(2,0,0): its origin is (1,0,0) + Ry(90)(2,0,0) = (1, 0, -2).
  EXPECT_VEC_NEAR(originOf(s, "child"), glm::vec3(1, 0, -2), 1e-5f);
  EXPECT_VEC_NEAR(originOf(s, "loose"), glm::vec3(5, 0, 0), 1e-6f);
  EXPECT_EQ(s.objects[0].name, "child") << "drawing order stays the file's";
}

TEST(SceneJsonHierarchy, GroupsAreNodesWithoutObjects) {
  Scene s = parseOk(R"({"objects": [
    {"name": "pivot", "transform": {"translate": [0, 3, 0], "scale": 2}},
    {"name": "ball", "parent": "pivot", "mesh": {"type": "sphere"},
     "transform": {"translate": [1, 0, 0]}}]})");
  ASSERT_EQ(s.objects.size(), 1u);
  ASSERT_EQ(s.nodes.size(), 2u);
  EXPECT_EQ(s.nodes[0].name, "pivot");
  // T(0,3,0)·S(2)·T(1,0,0): the ball's origin is (2, 3, 0), and its radius 0.5 becomes 1.
  EXPECT_VEC_NEAR(originOf(s, "ball"), glm::vec3(2, 3, 0), 1e-6f);
  EXPECT_VEC_NEAR(apply(s.objects[0].transforms[0], {0.5f, 0, 0}), glm::vec3(3, 3, 0), 1e-6f);
}

TEST(SceneJsonHierarchy, MatrixTransformsAreColumnMajor) {
  // Column 1 is (0.5, 1, 0): a shear H_xy(0.5) takes (0, 1, 0) to (0.5, 1, 0); column 3 translates.
  Scene s = parseOk(R"({"objects": [{"name": "a", "mesh": {"type": "cube"},
    "transform": {"matrix": [1, 0, 0, 0,  0.5, 1, 0, 0,  0, 0, 1, 0,  4, 5, 6, 1]}},
    {"name": "b", "parent": "a", "mesh": {"type": "cube"}}]})");
  EXPECT_VEC_NEAR(apply(objectNamed(s, "a").transforms[0], {0, 1, 0}), glm::vec3(4.5f, 6, 6), 1e-6f);
  ASSERT_EQ(s.nodes.size(), 2u);
  ASSERT_TRUE(s.nodes[0].matrix.has_value()) << "a matrix transform stays a fixed matrix node";
  EXPECT_VEC_NEAR(apply(objectNamed(s, "b").transforms[0], {0, 1, 0}), glm::vec3(4.5f, 6, 6), 1e-6f);
}

TEST(SceneJsonHierarchy, HprDegreesAreTheNotesEulerTransform) {
  // E(h,p,r) = Rz(r)·Rx(p)·Ry(h): head about Y first.
  auto map = [](const std::string& hpr, glm::vec3 p) {
    Scene s = parseOk(
        R"({"objects": [{"name": "o", "mesh": {"type": "cube"}, "transform": {"rotate": {"hpr_deg": )" + hpr +
        "}}}]}");
    return s.objects.empty() ? glm::vec3(NAN) : apply(s.objects[0].transforms[0], p);
  };
  EXPECT_VEC_NEAR(map("[90, 0, 0]", {1, 0, 0}), glm::vec3(0, 0, -1), 1e-6f);
  // Ry(90): +X -> -Z; then Rx(90): -Z -> +Y.
  EXPECT_VEC_NEAR(map("[90, 90, 0]", {1, 0, 0}), glm::vec3(0, 1, 0), 1e-6f);
  // Rx(90): +Y -> +Z; Rz(90) leaves +Z. And +X: Rx leaves it, Rz(90) -> +Y.
  EXPECT_VEC_NEAR(map("[0, 90, 90]", {0, 1, 0}), glm::vec3(0, 0, 1), 1e-6f);
  EXPECT_VEC_NEAR(map("[0, 90, 90]", {1, 0, 0}), glm::vec3(0, 1, 0), 1e-6f);
}

TEST(SceneJsonHierarchy, InstanceGeneratorRepeatsTheStep) {
  // Copy k = step^k · start: start at (1,0,0), each step turns 90° about +Y: (1,0,0), (0,0,-1), ...
  Scene s = parseOk(R"({"objects": [{"mesh": {"type": "cube"}, "transform": {"translate": [0, 2, 0]},
    "instances": {"count": 4, "start": {"translate": [1, 0, 0]},
                  "step": {"rotate": {"axis": [0, 1, 0], "angle_deg": 90}}}}]})");
  ASSERT_EQ(s.objects.size(), 1u);
  ASSERT_EQ(s.objects[0].transforms.size(), 4u);
  const glm::vec3 expected[4] = {{1, 2, 0}, {0, 2, -1}, {-1, 2, 0}, {0, 2, 1}};
  for (int k = 0; k < 4; ++k)
    EXPECT_VEC_NEAR(apply(s.objects[0].transforms[size_t(k)], {0, 0, 0}), expected[k], 1e-5f);
  EXPECT_TRUE(s.nodes.empty());
}

TEST(SceneJsonAnimation, TranslationKeysBecomeALinearSampler) {
  Scene s = parseOk(R"({"objects": [{"name": "o", "mesh": {"type": "cube"}, "transform": {"scale": 2},
    "animation": {"times": [1, 2], "translate": [[0, 0, 0], [2, 4, 0]]}}]})");
  ASSERT_EQ(s.animations.size(), 1u);
  const Animation& a = s.animations[0];
  EXPECT_EQ(a.name, "o");
  EXPECT_EQ(a.start, 1.0f);
  EXPECT_EQ(a.end, 2.0f);
  ASSERT_EQ(a.channels.size(), 1u);
  EXPECT_EQ(a.channels[0].property, AnimatedProperty::Translation);
  EXPECT_EQ(a.channels[0].node, s.objects[0].node);
  const AnimationSampler& sm = a.samplers.at(size_t(a.channels[0].sampler));
  EXPECT_EQ(sm.interpolation, Interpolation::Linear);
  EXPECT_EQ(sm.input, (std::vector<float>{1, 2}));
  EXPECT_EQ(sm.output, (std::vector<float>{0, 0, 0, 2, 4, 0}));
  // Loaded: the first key (t = 0 is before it). The transform's scale is kept under the animation.
  EXPECT_VEC_NEAR(originOf(s, "o"), glm::vec3(0), 1e-6f);
  pose(s, 1.5f);
  EXPECT_VEC_NEAR(originOf(s, "o"), glm::vec3(1, 2, 0), 1e-6f);
  EXPECT_VEC_NEAR(apply(s.objects[0].transforms[0], {1, 0, 0}), glm::vec3(3, 2, 0), 1e-5f);
  pose(s, 7.0f);
  EXPECT_VEC_NEAR(originOf(s, "o"), glm::vec3(2, 4, 0), 1e-6f);
}

TEST(SceneJsonAnimation, StepHoldsEachKey) {
  Scene s = parseOk(R"({"objects": [{"name": "o", "mesh": {"type": "cube"},
    "animation": {"times": [0, 1], "interpolation": "step", "translate": [[0, 0, 0], [1, 0, 0]]}}]})");
  pose(s, 0.99f);
  EXPECT_VEC_NEAR(originOf(s, "o"), glm::vec3(0), 1e-6f);
  pose(s, 1.0f);
  EXPECT_VEC_NEAR(originOf(s, "o"), glm::vec3(1, 0, 0), 1e-6f);
}

TEST(SceneJsonAnimation, CubicHasCatmullRomTangentsAndEasesAtTheEnds) {
  Scene s = parseOk(R"({"objects": [{"name": "o", "mesh": {"type": "cube"},
    "animation": {"times": [0, 1, 3], "interpolation": "cubic", "scale": [1, 2, 6]}}]})");
  ASSERT_EQ(s.animations.size(), 1u);
  const AnimationSampler& sm = s.animations[0].samplers[0];
  EXPECT_EQ(sm.interpolation, Interpolation::CubicSpline);
  ASSERT_EQ(sm.output.size(), 3u * 3u * 3u); // in-tangent, value, out-tangent per key
  // Key 1: tangent (6 - 1) / (3 - 0) = 5/3 per second on every component; the end keys have zero tangents.
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(sm.output[size_t(c)], 0.0f);
    EXPECT_EQ(sm.output[size_t(3 + c)], 1.0f);
    EXPECT_NEAR(sm.output[size_t(9 + c)], 5.0f / 3.0f, 1e-6f);
    EXPECT_EQ(sm.output[size_t(12 + c)], 2.0f);
    EXPECT_NEAR(sm.output[size_t(15 + c)], 5.0f / 3.0f, 1e-6f);
    EXPECT_EQ(sm.output[size_t(24 + c)], 0.0f);
  }
  // Interval [1, 3] at u = 0.5: Hermite (0.5·2 + 0.125·(2·5/3) + 0.5·6 - 0.125·0) = 4 + 5/12.
  pose(s, 2.0f);
  EXPECT_NEAR(s.objects[0].transforms[0][0][0], 4.0f + 5.0f / 12.0f, 1e-4f);
}

TEST(SceneJsonAnimation, RotationKeysTakeTheShorterArcBetweenNeighbours) {
  // 170° then 190° about +Y: 20° apart the short way. Half way the object has turned 180°: +X -> -X.
  Scene s = parseOk(R"({"objects": [{"name": "o", "mesh": {"type": "cube"},
    "animation": {"times": [0, 1], "rotate": [{"axis": [0, 1, 0], "angle_deg": 170},
                                              {"axis": [0, 1, 0], "angle_deg": 190}]}}]})");
  ASSERT_EQ(s.animations.size(), 1u);
  const std::vector<float>& q = s.animations[0].samplers[0].output;
  ASSERT_EQ(q.size(), 8u);
  EXPECT_GE(q[0] * q[4] + q[1] * q[5] + q[2] * q[6] + q[3] * q[7], 0.0f) << "keys in one hemisphere";
  pose(s, 0.5f);
  EXPECT_VEC_NEAR(apply(s.objects[0].transforms[0], {1, 0, 0}), glm::vec3(-1, 0, 0), 1e-5f);
}

TEST(SceneJsonAnimation, AngleKeysAboutAnAxisTurnMoreThanHalfARevolution) {
  Scene s = parseOk(R"({"objects": [{"name": "o", "mesh": {"type": "cube"},
    "animation": {"times": [0, 1], "axis": [0, 2, 0], "angle_deg": [0, 360]}}]})");
  pose(s, 0.25f);
  EXPECT_VEC_NEAR(apply(s.objects[0].transforms[0], {1, 0, 0}), glm::vec3(0, 0, -1), 1e-5f);
  pose(s, 0.5f);
  EXPECT_VEC_NEAR(apply(s.objects[0].transforms[0], {1, 0, 0}), glm::vec3(-1, 0, 0), 1e-5f);
  pose(s, 0.75f);
  EXPECT_VEC_NEAR(apply(s.objects[0].transforms[0], {1, 0, 0}), glm::vec3(0, 0, 1), 1e-5f);
}

// Largest difference between the images of the axes under two rotations.
float rotationDistance(const glm::mat4& a, const glm::mat4& b) {
  float d = 0.0f;
  for (int c = 0; c < 3; ++c) d = std::max(d, glm::distance(glm::vec3(a[c]), glm::vec3(b[c])));
  return d;
}

glm::mat4 hpr(float h, float p, float r) {
  const glm::mat4 I(1.0f);
  return glm::rotate(I, glm::radians(r), {0, 0, 1}) * glm::rotate(I, glm::radians(p), {1, 0, 0}) *
         glm::rotate(I, glm::radians(h), {0, 1, 0});
}

TEST(SceneJsonAnimation, HprKeysSlerpOrInterpolateTheAnglesThemselves) {
  // From E(0,0,0) to E(90,90,0) = a 120° turn about (1,1,1) (x -> y -> z -> x).
  const std::string keys = R"("times": [0, 1], "hpr_deg": [[0, 0, 0], [90, 90, 0]])";
  Scene slerp =
      parseOk(R"({"objects": [{"name": "o", "mesh": {"type": "cube"}, "animation": {)" + keys + "}}]}");
  Scene euler = parseOk(R"({"objects": [{"name": "o", "mesh": {"type": "cube"}, "animation": {)" + keys +
                        R"(, "rotation_space": "euler"}}]})");
  pose(slerp, 1.0f);
  pose(euler, 1.0f);
  EXPECT_LT(rotationDistance(slerp.objects[0].transforms[0], hpr(90, 90, 0)), 1e-5f);
  EXPECT_LT(rotationDistance(euler.objects[0].transforms[0], hpr(90, 90, 0)), 1e-5f);
  const glm::vec3 axis = glm::normalize(glm::vec3(1, 1, 1));
  for (float u : {0.1f, 0.25f, 0.5f, 0.8f}) {
    SCOPED_TRACE(u);
    pose(slerp, u);
    pose(euler, u);
    // Slerp: the fraction u of the 120° turn about (1,1,1).
    EXPECT_LT(rotationDistance(slerp.objects[0].transforms[0],
                               glm::rotate(glm::mat4(1.0f), glm::radians(120 * u), axis)),
              1e-4f);
    // Euler: E(90u, 90u, 0), to the dense sampling's accuracy (32 samples per interval: chord error
    // ~ (2.8°)^2 / 8 in radians, well under 1e-3).
    EXPECT_LT(rotationDistance(euler.objects[0].transforms[0], hpr(90 * u, 90 * u, 0)), 1e-3f);
  }
  pose(slerp, 0.5f);
  pose(euler, 0.5f);
  EXPECT_GT(rotationDistance(slerp.objects[0].transforms[0], euler.objects[0].transforms[0]), 0.1f)
      << "the two paths differ half way";
}

TEST(SceneJsonAnimation, EulerSamplingFollowsLargeSweeps) {
  // The gimbal-lock demo's keys: 450° of summed angle change in one interval. Checked at 200 times that
  // mostly fall between samples.
  Scene s = parseOk(R"({"objects": [{"name": "o", "mesh": {"type": "cube"}, "animation": {"times": [0, 3],
    "hpr_deg": [[0, 0, 0], [180, 90, -180]], "rotation_space": "euler", "interpolation": "cubic"}}]})");
  float worst = 0.0f;
  for (int i = 0; i <= 200; ++i) {
    const float u = float(i) / 200.0f;
    pose(s, 3.0f * u);
    const float e = u * u * (3.0f - 2.0f * u); // two-key cubic: zero end tangents, the smoothstep
    worst = std::max(worst, rotationDistance(s.objects[0].transforms[0], hpr(180 * e, 90 * e, -180 * e)));
  }
  EXPECT_LT(worst, 1e-3f) << "about 0.06 degrees";
}

TEST(SceneJsonAnimation, TracksWithTheirOwnTimesAndAnimatedParents) {
  // The pivot turns 90° about +Y over [0, 2]; the arm rises 1 over [1, 3] at x = 2 in the pivot's frame.
  Scene s = parseOk(R"({"objects": [
    {"name": "pivot", "animation": {"times": [0, 2], "axis": [0, 1, 0], "angle_deg": [0, 90]}},
    {"name": "arm", "parent": "pivot", "mesh": {"type": "cube"}, "transform": {"translate": [2, 0, 0]},
     "animation": [{"times": [1, 3], "translate": [[2, 0, 0], [2, 1, 0]]},
                   {"times": [0, 1], "scale": [1, 3]}]}]})");
  ASSERT_EQ(s.animations.size(), 2u);
  EXPECT_EQ(s.animations[1].start, 0.0f);
  EXPECT_EQ(s.animations[1].end, 3.0f);
  auto [start, end] = animationRange(s);
  EXPECT_EQ(start, 0.0f);
  EXPECT_EQ(end, 3.0f);
  pose(s, 2.0f);
  // Pivot at 90°: pivot frame x -> world -z. Arm at (2, 0.5, 0) locally -> (0, 0.5, -2).
  EXPECT_VEC_NEAR(originOf(s, "arm"), glm::vec3(0, 0.5f, -2), 1e-5f);
  EXPECT_VEC_NEAR(apply(s.objects[0].transforms[0], {1, 0, 0}) - originOf(s, "arm"), glm::vec3(0, 0, -3),
                  1e-5f);
}

TEST(SceneJsonAnimation, MorphWeightsStaticAndAnimated) {
  Scene s = parseOk(R"({"objects": [
    {"name": "still", "mesh": {"type": "sphere", "morph": {"type": "cube"}}, "morph_weights": 0.25},
    {"name": "moving", "mesh": {"type": "sphere", "morph": {"type": "cube"}},
     "animation": {"times": [0, 2], "weights": [0, 1]}},
    {"name": "two",
     "mesh": {"type": "sphere", "morph": [{"type": "cube", "size": 2}, {"type": "sphere", "radius": 1}]},
     "morph_weights": [0.5, -0.5]}]})");
  ASSERT_EQ(s.meshes.size(), 2u) << "the same sphere-to-cube mesh is shared";
  EXPECT_EQ(objectNamed(s, "still").morphWeights, std::vector<float>{0.25f});
  EXPECT_EQ(objectNamed(s, "still").node, -1);
  EXPECT_EQ(objectNamed(s, "moving").morphWeights, std::vector<float>{0.0f});
  EXPECT_EQ(objectNamed(s, "two").morphWeights, (std::vector<float>{0.5f, -0.5f}));
  pose(s, 1.0f);
  ASSERT_EQ(objectNamed(s, "moving").morphWeights.size(), 1u);
  EXPECT_NEAR(objectNamed(s, "moving").morphWeights[0], 0.5f, 1e-6f);
  EXPECT_EQ(objectNamed(s, "still").morphWeights, std::vector<float>{0.25f});
}

TEST(SceneJsonAnimation, StaticScenesHaveNoNodesOrAnimations) {
  Scene s = parseOk(R"({"objects": [{"mesh": {"type": "cube"}, "transform": {"translate": [1, 2, 3]}}]})");
  EXPECT_TRUE(s.nodes.empty());
  EXPECT_TRUE(s.animations.empty());
  EXPECT_TRUE(s.skins.empty());
  pose(s, 5.0f);
  EXPECT_VEC_NEAR(apply(s.objects[0].transforms[0], {0, 0, 0}), glm::vec3(1, 2, 3), 1e-6f);
}

// A glTF file inside a scene file keeps its nodes, skins and animations, under the entry's own node: the
// same poses as importing the file alone, moved by the entry's transform. Two entries using one file get a
// copy of its hierarchy each.
TEST(SceneJsonHierarchy, GltfHierarchiesAreAttachedUnderTheirEntry) {
  for (const char* name : {"SimpleSkin", "AnimatedTriangle", "RiggedSimple"}) {
    SCOPED_TRACE(name);
    const auto file = test::sharedDir() / "gltf-samples" / name / (std::string(name) + ".gltf");
    if (!std::filesystem::exists(file)) GTEST_SKIP() << "test data not found: " << file;
    auto alone = importGltf(file);
    ASSERT_TRUE(alone.ok()) << alone.error().message;
    const std::string gltf = "{\"gltf\": \"" + file.string() + "\"}";
    Scene s = parseOk(R"({"objects": [{"name": "a", "mesh": )" + gltf +
                      R"(, "transform": {"translate": [10, 0, 0]}},
      {"name": "b", "mesh": )" +
                      gltf + R"(, "transform": {"translate": [0, 0, -10]}}]})");
    ASSERT_EQ(s.nodes.size(), 2 * (alone->nodes.size() + 1));
    ASSERT_EQ(s.skins.size(), 2 * alone->skins.size());
    ASSERT_EQ(s.animations.size(), 2 * alone->animations.size());
    ASSERT_EQ(s.objects.size(), 2 * alone->objects.size());
    const auto [t0, t1] = animationRange(*alone);
    for (float t : {t0, 0.5f * (t0 + t1), t1}) {
      ASSERT_TRUE(poseAt(*alone, t).ok());
      pose(s, t);
      const size_t n = alone->objects.size();
      for (size_t i = 0; i < n; ++i) {
        const Object& ref = alone->objects[i];
        const glm::vec3 p = apply(ref.transforms[0], {0.3f, 0.2f, 0.1f});
        // A skinned object's own transform is unused; its joints carry the placement.
        if (ref.skin >= 0) {
          const Skin& refSkin = alone->skins[size_t(ref.skin)];
          for (size_t j = 0; j < refSkin.jointMatrices.size(); ++j) {
            const glm::vec3 q = apply(refSkin.jointMatrices[j], {0.3f, 0.2f, 0.1f});
            EXPECT_VEC_NEAR(apply(s.skins[size_t(s.objects[i].skin)].jointMatrices[j], {0.3f, 0.2f, 0.1f}),
                            q + glm::vec3(10, 0, 0), 1e-4f);
            EXPECT_VEC_NEAR(
                apply(s.skins[size_t(s.objects[n + i].skin)].jointMatrices[j], {0.3f, 0.2f, 0.1f}),
                q + glm::vec3(0, 0, -10), 1e-4f);
          }
        }
        EXPECT_VEC_NEAR(apply(s.objects[i].transforms[0], {0.3f, 0.2f, 0.1f}), p + glm::vec3(10, 0, 0),
                        1e-4f);
        EXPECT_VEC_NEAR(apply(s.objects[n + i].transforms[0], {0.3f, 0.2f, 0.1f}), p + glm::vec3(0, 0, -10),
                        1e-4f);
      }
    }
  }
}

TEST(SceneJsonHierarchy, InstancedGltfFilesWithAnimationsAreRejected) {
  const auto file = test::sharedDir() / "gltf-samples" / "AnimatedTriangle" / "AnimatedTriangle.gltf";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "test data not found: " << file;
  auto r = parseSceneJson(R"({"objects": [{"mesh": {"gltf": ")" + file.string() +
                              R"("}, "instances": [{}, {}]}]})",
                          "scene.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "scene.json: $.objects[0].instances: instances of a glTF file with skins or "
                               "animations are not supported (they are drawn with fixed transforms)");
}

} // namespace
} // namespace rtr::scene
