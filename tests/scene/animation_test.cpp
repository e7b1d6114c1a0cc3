// poseAt() on scenes built here, against values computed by hand in the comments: STEP, LINEAR (slerp for
// rotations, shortest arc) and CUBICSPLINE (glTF 2.0 Appendix C, tangents scaled by the key interval)
// at key times, between them, before the first and after the last; morph weights; a child of an animated
// parent; skin joint matrices; objects without a node left alone; bad data refused with the scene
// unchanged.
#include "scene/animation.h"
#include "scene/scene.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace rtr::scene {
namespace {

constexpr float kEps = 1e-6f;

void expectVec3(const glm::vec3& actual, const glm::vec3& expected, float eps = kEps) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(actual[k], expected[k], eps) << "component " << k;
}

glm::vec3 apply(const glm::mat4& m, const glm::vec3& p) {
  return glm::vec3(m * glm::vec4(p, 1.0f));
}

// One node animated by one sampler on `property`; one object on the node.
Scene oneChannel(AnimatedProperty property, Interpolation interpolation, std::vector<float> input,
                 std::vector<float> output, int components) {
  Scene s;
  s.nodes.push_back(Node{});
  s.meshes.push_back(Mesh{});
  Object o;
  o.mesh = 0;
  o.node = 0;
  s.objects.push_back(o);
  Animation a;
  a.samplers.push_back({std::move(input), std::move(output), components, interpolation});
  a.channels.push_back({0, 0, property});
  a.start = a.samplers[0].input.front();
  a.end = a.samplers[0].input.back();
  s.animations.push_back(std::move(a));
  return s;
}

glm::vec3 translationAt(Scene& s, float t) {
  EXPECT_TRUE(poseAt(s, t).ok());
  return glm::vec3(s.objects[0].transforms.at(0)[3]);
}

TEST(PoseAt, StepHoldsEachKeyUntilTheNext) {
  Scene s = oneChannel(AnimatedProperty::Translation, Interpolation::Step, {0, 1, 2},
                       {0, 0, 0, 1, 2, 3, 4, 5, 6}, 3);
  expectVec3(translationAt(s, -1.0f), {0, 0, 0}, 0); // before the first key: the first value
  expectVec3(translationAt(s, 0.0f), {0, 0, 0}, 0);
  expectVec3(translationAt(s, 0.99f), {0, 0, 0}, 0);
  expectVec3(translationAt(s, 1.0f), {1, 2, 3}, 0); // at a key: that key
  expectVec3(translationAt(s, 1.5f), {1, 2, 3}, 0);
  expectVec3(translationAt(s, 2.0f), {4, 5, 6}, 0);
  expectVec3(translationAt(s, 7.0f), {4, 5, 6}, 0); // after the last key: the last value
}

TEST(PoseAt, LinearTranslationAndScale) {
  // Keys at 1 and 3: t = 1.5 is s = 0.25 of the way, (0,0,0) -> (4,8,-4) gives (1, 2, -1).
  Scene s = oneChannel(AnimatedProperty::Translation, Interpolation::Linear, {1, 3}, {0, 0, 0, 4, 8, -4}, 3);
  expectVec3(translationAt(s, 1.5f), {1, 2, -1});
  expectVec3(translationAt(s, 2.0f), {2, 4, -2});
  expectVec3(translationAt(s, 3.0f), {4, 8, -4}, 0);
  expectVec3(translationAt(s, 0.0f), {0, 0, 0}, 0);
  expectVec3(translationAt(s, 10.0f), {4, 8, -4}, 0);
  // Scale (1,1,1) -> (3,1,0.5) at s = 0.5: (2, 1, 0.75) on the matrix diagonal.
  Scene k = oneChannel(AnimatedProperty::Scale, Interpolation::Linear, {0, 2}, {1, 1, 1, 3, 1, 0.5f}, 3);
  ASSERT_TRUE(poseAt(k, 1.0f).ok());
  const glm::mat4& m = k.objects[0].transforms[0];
  EXPECT_NEAR(m[0][0], 2.0f, kEps);
  EXPECT_NEAR(m[1][1], 1.0f, kEps);
  EXPECT_NEAR(m[2][2], 0.75f, kEps);
}

TEST(PoseAt, SlerpHalfwayThroughAQuarterTurnIsAnEighthTurn) {
  // 0 -> 90 degrees about +Z, keys (x, y, z, w): (0,0,0,1), (0,0,sin 45,cos 45). At t = 0.5: 45 degrees,
  // q = (0, 0, sin 22.5, cos 22.5), and (1,0,0) goes to (cos 45, sin 45, 0).
  const float h = std::sqrt(0.5f);
  Scene s =
      oneChannel(AnimatedProperty::Rotation, Interpolation::Linear, {0, 1}, {0, 0, 0, 1, 0, 0, h, h}, 4);
  ASSERT_TRUE(poseAt(s, 0.5f).ok());
  const glm::quat q = s.nodes[0].rotation;
  EXPECT_NEAR(q.z, std::sin(glm::radians(22.5f)), kEps);
  EXPECT_NEAR(q.w, std::cos(glm::radians(22.5f)), kEps);
  expectVec3(apply(s.objects[0].transforms[0], {1, 0, 0}), {h, h, 0});
  // Constant angular speed: at t = 0.25 it is 22.5 degrees (plain lerp + normalise would give 21.7).
  ASSERT_TRUE(poseAt(s, 0.25f).ok());
  const glm::vec3 p = apply(s.objects[0].transforms[0], {1, 0, 0});
  EXPECT_NEAR(std::atan2(p.y, p.x), glm::radians(22.5f), 1e-6f);
}

TEST(PoseAt, SlerpTakesTheShortestArc) {
  // The second key is -q of 90 degrees about +Z (the same rotation): halfway must still be +45 degrees,
  // not the long way round (-135 degrees).
  const float h = std::sqrt(0.5f);
  Scene s =
      oneChannel(AnimatedProperty::Rotation, Interpolation::Linear, {0, 1}, {0, 0, 0, 1, 0, 0, -h, -h}, 4);
  ASSERT_TRUE(poseAt(s, 0.5f).ok());
  expectVec3(apply(s.objects[0].transforms[0], {1, 0, 0}), {h, h, 0});
}

TEST(PoseAt, CubicSplineHermiteWithTangentsScaledByTheKeyInterval) {
  // Keys at t = 1 and 3 (Δt = 2); per key: in-tangent a, value v, out-tangent b.
  //   key 0: a = (9,9,9) (unused), v = (0, 1, 0), b = (0.5, 0, 0)
  //   key 1: a = (0.25, 0, 0), v = (1, 1, 2), b = (9,9,9) (unused)
  // At t = 2, s = 0.5: h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = -0.125, so
  //   x = 0.5*0 + 0.125*2*0.5 + 0.5*1 - 0.125*2*0.25 = 0.5625 (without the Δt factor: 0.53125)
  //   y = 0.5*1 + 0.5*1 = 1, z = 0.5*2 = 1.
  Scene s = oneChannel(AnimatedProperty::Translation, Interpolation::CubicSpline, {1, 3},
                       {9, 9, 9, 0, 1, 0, 0.5f, 0, 0, 0.25f, 0, 0, 1, 1, 2, 9, 9, 9}, 3);
  expectVec3(translationAt(s, 2.0f), {0.5625f, 1, 1});
  // At t = 1.5, s = 0.25: h00 = 0.84375, h10 = 0.140625, h01 = 0.15625, h11 = -0.046875:
  //   x = 0.140625*2*0.5 + 0.15625 - 0.046875*2*0.25 = 0.2734375; z = 0.15625*2 = 0.3125.
  expectVec3(translationAt(s, 1.5f), {0.2734375f, 1, 0.3125f});
  expectVec3(translationAt(s, 1.0f), {0, 1, 0}, 0); // key values exactly at the keys
  expectVec3(translationAt(s, 3.0f), {1, 1, 2}, 0);
  expectVec3(translationAt(s, 0.0f), {0, 1, 0}, 0); // clamped, the tangents do not extrapolate
  expectVec3(translationAt(s, 4.0f), {1, 1, 2}, 0);
}

TEST(PoseAt, CubicSplineRotationIsNormalised) {
  // 0 and 90 degrees about +Z with zero tangents: at s = 0.5 the spline gives (q0 + q1) / 2, of length
  // 0.924; normalised it is the 45 degree rotation.
  const float h = std::sqrt(0.5f);
  Scene s = oneChannel(AnimatedProperty::Rotation, Interpolation::CubicSpline, {0, 1},
                       {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, h, h, 0, 0, 0, 0}, 4);
  ASSERT_TRUE(poseAt(s, 0.5f).ok());
  const glm::quat q = s.nodes[0].rotation;
  EXPECT_NEAR(glm::length(q), 1.0f, kEps);
  EXPECT_NEAR(q.z, std::sin(glm::radians(22.5f)), kEps);
  expectVec3(apply(s.objects[0].transforms[0], {1, 0, 0}), {h, h, 0});
}

TEST(PoseAt, WeightsChannelSetsTheObjectsMorphWeights) {
  // Two targets, keys at 0 and 2: (0, 1) -> (1, 0); at t = 0.5 (s = 0.25): (0.25, 0.75).
  Scene s = oneChannel(AnimatedProperty::Weights, Interpolation::Linear, {0, 2}, {0, 1, 1, 0}, 2);
  s.meshes[0].morphTargets.resize(2);
  s.meshes[0].defaultWeights = {0.5f, 0.5f};
  ASSERT_TRUE(poseAt(s, 0.5f).ok());
  EXPECT_EQ(s.nodes[0].weights, (std::vector<float>{0.25f, 0.75f}));
  EXPECT_EQ(s.objects[0].morphWeights, (std::vector<float>{0.25f, 0.75f}));
  // Without the channel the node has no weights and the mesh's defaults apply.
  s.animations.clear();
  s.nodes[0].weights.clear();
  ASSERT_TRUE(poseAt(s, 0.5f).ok());
  EXPECT_EQ(s.objects[0].morphWeights, (std::vector<float>{0.5f, 0.5f}));
}

TEST(PoseAt, ChildFollowsItsAnimatedParent) {
  // Parent: rotation 0 -> 90 degrees about +Z over [0, 1], and T = (0, 0, 5). Child: T = (1, 0, 0).
  // At t = 1 the child's origin is parent(1,0,0) = Rz90 (1,0,0) + (0,0,5) = (0, 1, 5); its +X axis is +Y.
  const float h = std::sqrt(0.5f);
  Scene s =
      oneChannel(AnimatedProperty::Rotation, Interpolation::Linear, {0, 1}, {0, 0, 0, 1, 0, 0, h, h}, 4);
  s.nodes[0].translation = {0, 0, 5};
  Node child;
  child.parent = 0;
  child.translation = {1, 0, 0};
  s.nodes.push_back(child);
  s.objects[0].node = 1;
  ASSERT_TRUE(poseAt(s, 1.0f).ok());
  const glm::mat4& w = s.objects[0].transforms[0];
  expectVec3(apply(w, {0, 0, 0}), {0, 1, 5});
  expectVec3(apply(w, {1, 0, 0}), {0, 2, 5}); // origin + the child's +X axis, which is world +Y
  // The parent's world is T*R: the same matrix as built by hand.
  const glm::mat4 parent =
      glm::rotate(glm::translate(glm::mat4(1.0f), {0, 0, 5}), glm::radians(90.0f), {0, 0, 1});
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(s.nodes[0].world[c][r], parent[c][r], kEps);
}

TEST(PoseAt, StaticNodeIsTranslateRotateScale) {
  // T = (1,2,3), R = 90 degrees about +Z, S = 2: (1,0,0) -> S (2,0,0) -> R (0,2,0) -> T (1,4,3).
  Scene s;
  Node n;
  n.translation = {1, 2, 3};
  n.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
  n.scale = glm::vec3(2.0f);
  s.nodes.push_back(n);
  Node m;
  m.matrix = glm::translate(glm::mat4(1.0f), {0, 0, 7}); // a fixed matrix wins over TRS
  m.translation = {100, 100, 100};
  m.parent = 0;
  s.nodes.push_back(m);
  ASSERT_TRUE(poseAt(s, 0.0f).ok());
  expectVec3(apply(s.nodes[0].world, {1, 0, 0}), {1, 4, 3});
  expectVec3(apply(s.nodes[1].world, {0, 0, 0}), {1, 2, 3 + 14}); // parent maps (0,0,7) to (1,2,3+2*7)
}

TEST(PoseAt, ObjectsWithoutANodeKeepTheirTransforms) {
  Scene s;
  Object o; // as the JSON loader makes them: node = -1, possibly instanced
  o.transforms = {glm::translate(glm::mat4(1.0f), {1, 0, 0}), glm::translate(glm::mat4(1.0f), {2, 0, 0})};
  o.morphWeights = {0.3f};
  s.objects.push_back(o);
  ASSERT_TRUE(poseAt(s, 3.0f).ok());
  EXPECT_EQ(s.objects[0].transforms, o.transforms);
  EXPECT_EQ(s.objects[0].morphWeights, o.morphWeights);
}

TEST(PoseAt, SkinJointMatricesAreJointWorldTimesInverseBind) {
  // Joint 0 at T = (0, 1, 0) with inverse bind T(0, -1, 0): identity. Joint 1, its child, turned 90
  // degrees about +Z at t = 1: world = T(0,1,0) Rz90, and with inverse bind T(0,-2,0) the point (0,3,0)
  // goes to (0,1,0) -> (-1,0,0) -> (-1,1,0).
  const float h = std::sqrt(0.5f);
  Scene s =
      oneChannel(AnimatedProperty::Rotation, Interpolation::Linear, {0, 1}, {0, 0, 0, 1, 0, 0, h, h}, 4);
  s.animations[0].channels[0].node = 1;
  s.nodes[0].translation = {0, 1, 0};
  Node child;
  child.parent = 0;
  s.nodes.push_back(child);
  Skin skin;
  skin.joints = {0, 1};
  skin.inverseBind = {glm::translate(glm::mat4(1.0f), {0, -1, 0}),
                      glm::translate(glm::mat4(1.0f), {0, -2, 0})};
  s.skins.push_back(skin);
  ASSERT_TRUE(poseAt(s, 1.0f).ok());
  ASSERT_EQ(s.skins[0].jointMatrices.size(), 2u);
  EXPECT_EQ(s.skins[0].jointMatrices[0], glm::mat4(1.0f));
  expectVec3(apply(s.skins[0].jointMatrices[1], {0, 3, 0}), {-1, 1, 0});
}

TEST(PoseAt, SeveralAnimationsAndTheRange) {
  Scene s = oneChannel(AnimatedProperty::Translation, Interpolation::Linear, {1, 2}, {0, 0, 0, 1, 0, 0}, 3);
  Animation b;
  b.samplers.push_back({{0.5f, 4.0f}, {1, 1, 1, 1, 1, 1}, 3, Interpolation::Linear});
  b.channels.push_back({0, 0, AnimatedProperty::Scale});
  b.start = 0.5f;
  b.end = 4.0f;
  s.animations.push_back(b);
  const auto range = animationRange(s);
  EXPECT_EQ(range.first, 0.5f);
  EXPECT_EQ(range.second, 4.0f);
  EXPECT_EQ(animationRange(Scene{}), (std::pair<float, float>{0.0f, 0.0f}));
  // Both apply: at t = 1.5 translation (0.5, 0, 0), scale 1.
  expectVec3(translationAt(s, 1.5f), {0.5f, 0, 0});
  // At t = 0 the first animation has not started: it holds its first key (clamped), as at import.
  expectVec3(translationAt(s, 0.0f), {0, 0, 0}, 0);
}

TEST(PoseAt, BadDataIsRefusedAndNothingIsWritten) {
  Scene s = oneChannel(AnimatedProperty::Translation, Interpolation::Linear, {0, 1}, {0, 0, 0, 1, 0, 0}, 3);
  Animation bad;
  bad.samplers.push_back({{0, 1}, {0, 0, 0, 1, 1, 1}, 3, Interpolation::Linear});
  bad.channels.push_back({0, 5, AnimatedProperty::Scale}); // node 5 does not exist
  s.animations.push_back(bad);
  const glm::mat4 before = s.objects[0].transforms[0];
  auto r = poseAt(s, 0.5f);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "poseAt: animation 1 channel 0: node 5 does not exist (the scene has 1)");
  EXPECT_EQ(s.objects[0].transforms[0], before);
  EXPECT_EQ(s.nodes[0].translation, glm::vec3(0.0f)); // animation 0 did not run either

  s.animations.pop_back();
  s.animations[0].samplers[0].output.pop_back(); // 5 values for 2 keys of 3
  EXPECT_FALSE(poseAt(s, 0.5f).ok());
  s.animations[0].samplers[0].output.push_back(0);
  s.animations[0].samplers[0].input = {1, 0}; // not increasing
  EXPECT_FALSE(poseAt(s, 0.5f).ok());
  s.animations[0].samplers[0].input = {0, 1};
  EXPECT_FALSE(poseAt(s, std::nanf("")).ok());
  s.nodes[0].parent = 0; // a parent must come before its child
  EXPECT_FALSE(poseAt(s, 0.5f).ok());
  s.nodes[0].parent = -1;
  EXPECT_TRUE(poseAt(s, 0.5f).ok());
}

} // namespace
} // namespace rtr::scene
