// The procedural skinned cylinder ("bones" + "skin") and projected morph targets: weights, joint chain,
// inverse bind matrices and joint matrices as docs/scene-format.md describes them, checked by hand.
#include "scene/load.h"
#include "scene/meshes.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace rtr::scene {
namespace {

Scene parseOk(const std::string& text) {
  auto r = parseSceneJson(text, "scene.json");
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? std::move(*r) : Scene{};
}

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) {
  return glm::vec3(m * glm::vec4(p, 1.0f));
}

// The linear blend of §4.4 with the scene's joint matrices: u = Σ w_i J_i p.
glm::vec3 blend(const Scene& s, const Object& o, size_t v) {
  const Mesh& m = s.meshes[size_t(o.mesh)];
  const Skin& skin = s.skins[size_t(o.skin)];
  glm::vec3 u(0.0f);
  for (int i = 0; i < 4; ++i)
    if (m.weights[v][i] > 0.0f)
      u += m.weights[v][i] * apply(skin.jointMatrices[m.joints[v][i]], m.vertices[v].position);
  return u;
}

TEST(SceneJsonSkin, StackedCylinderKeepsTheOneStackLayout) {
  const Mesh one = makeCylinder(0.5f, 1.0f, 8, true);
  const Mesh stacked = makeCylinder(0.5f, 1.0f, 8, true, 4);
  EXPECT_EQ(one.vertices.size(), size_t(9 * 2 + 2 * (1 + 9)));
  EXPECT_EQ(stacked.vertices.size(), size_t(9 * 5 + 2 * (1 + 9)));
  EXPECT_EQ(stacked.indices.size(), size_t(8 * 4 * 6 + 2 * 8 * 3));
  // Ring i of slice j is at height -0.5 + i/4; with one stack, vertex 2j is the bottom and 2j+1 the top.
  EXPECT_FLOAT_EQ(stacked.vertices[5 * 3 + 2].position.y, 0.0f);
  EXPECT_FLOAT_EQ(one.vertices[2 * 3].position.y, -0.5f);
  EXPECT_FLOAT_EQ(one.vertices[2 * 3 + 1].position.y, 0.5f);
  EXPECT_EQ(stacked.boundsMin, one.boundsMin);
  EXPECT_EQ(stacked.boundsMax, one.boundsMax);
}

TEST(SceneJsonSkin, BoneWeightsBlendTheTwoNearestBones) {
  Mesh m = makeCylinder(0.5f, 2.0f, 6, true, 8); // heights -1 .. 1 in steps of 0.25
  addAxisBones(m, 4);                            // bone length 0.5; centres at -0.75, -0.25, 0.25, 0.75
  ASSERT_EQ(m.joints.size(), m.vertices.size());
  ASSERT_EQ(m.weights.size(), m.vertices.size());
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const float y = m.vertices[i].position.y;
    const glm::vec4 w = m.weights[i];
    ASSERT_NEAR(w.x + w.y + w.z + w.w, 1.0f, 1e-6f);
    ASSERT_EQ(w.z, 0.0f);
    ASSERT_EQ(w.w, 0.0f);
    ASSERT_LT(m.joints[i].x, 4);
    ASSERT_LT(m.joints[i].y, 4);
    // The expected split by hand: s = (y + 1) / 0.5 - 0.5 bone lengths above bone 0's centre.
    const float s = (y + 1.0f) / 0.5f - 0.5f;
    if (s <= 0.0f) {
      EXPECT_EQ(m.joints[i].x, 0);
      EXPECT_EQ(w.x, 1.0f);
    } else if (s >= 3.0f) {
      EXPECT_EQ(m.joints[i].x, 3);
      EXPECT_EQ(w.x, 1.0f);
    } else {
      const int k = int(std::floor(s));
      EXPECT_EQ(m.joints[i].x, k) << "y " << y;
      EXPECT_EQ(m.joints[i].y, k + 1) << "y " << y;
      EXPECT_NEAR(w.y, s - float(k), 1e-6f) << "y " << y;
    }
  }
  // y = 0 lies half way between the centres -0.25 (bone 1) and 0.25 (bone 2).
  bool seenMiddle = false;
  for (size_t i = 0; i < m.vertices.size(); ++i)
    if (m.vertices[i].position.y == 0.0f) {
      seenMiddle = true;
      EXPECT_EQ(m.joints[i].x, 1);
      EXPECT_NEAR(m.weights[i].x, 0.5f, 1e-6f);
    }
  EXPECT_TRUE(seenMiddle);
}

TEST(SceneJsonSkin, RestPoseJointMatricesAreTheObjectTransform) {
  Scene s = parseOk(R"({"objects": [{"name": "arm", "transform": {"translate": [3, 1, 0]},
    "mesh": {"type": "cylinder", "height": 2, "bones": 3}, "skin": {}}]})");
  ASSERT_EQ(s.skins.size(), 1u);
  const Object& o = s.objects.at(0);
  EXPECT_EQ(o.skin, 0);
  EXPECT_EQ(o.skinning, SkinningMethod::Linear);
  const Mesh& m = s.meshes[size_t(o.mesh)];
  EXPECT_EQ(m.vertices.size(), size_t(33 * 25 + 2 * 34)) << "default: 8 stacks per bone";
  const Skin& skin = s.skins[0];
  ASSERT_EQ(skin.joints.size(), 3u);
  ASSERT_EQ(s.nodes.size(), 4u); // the object and its three joints
  EXPECT_EQ(s.nodes[size_t(skin.joints[0])].parent, o.node);
  EXPECT_EQ(s.nodes[size_t(skin.joints[1])].parent, skin.joints[0]);
  EXPECT_EQ(s.nodes[size_t(skin.joints[2])].parent, skin.joints[1]);
  const glm::mat4 world = glm::translate(glm::mat4(1.0f), {3, 1, 0});
  ASSERT_EQ(skin.jointMatrices.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    // Joint k sits at the base of bone k: y = -1 + 2k/3; its inverse bind undoes exactly that.
    EXPECT_NEAR(apply(skin.inverseBind[k], {0, 0, 0}).y, 1.0f - 2.0f * float(k) / 3.0f, 1e-6f);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(skin.jointMatrices[k][c][r], world[c][r], 1e-6f);
  }
}

TEST(SceneJsonSkin, TwistAndBendAccumulateAlongTheChain) {
  // Two bones of a unit cylinder: joint 1 at y = 0 turns by the whole twist and bend.
  Scene s = parseOk(R"({"objects": [{"name": "a", "mesh": {"type": "cylinder", "bones": 2},
    "skin": {"bend": 90, "method": "dual-quaternion"}},
    {"name": "b", "mesh": {"type": "cylinder", "bones": 3}, "skin": {"twist": 90}}]})");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].skinning, SkinningMethod::DualQuaternion);
  // Bend 90° about +Z at y = 0: the top centre (0, 0.5, 0) goes to (-0.5, 0, 0); the bottom stays.
  const Skin& a = s.skins.at(size_t(s.objects[0].skin));
  EXPECT_LT(glm::distance(apply(a.jointMatrices[1], {0, 0.5f, 0}), glm::vec3(-0.5f, 0, 0)), 1e-6f);
  EXPECT_LT(glm::distance(apply(a.jointMatrices[0], {0, -0.5f, 0}), glm::vec3(0, -0.5f, 0)), 1e-6f);
  // Three bones, twist 90: each of joints 1 and 2 turns 45° about the axis, so the top bone has turned 90°:
  // a top-cap vertex (0.5, 0.5, 0), blended by bone 2 alone, goes to (0, 0.5, -0.5).
  const Object& b = s.objects[1];
  const Mesh& mb = s.meshes[size_t(b.mesh)];
  size_t top = mb.vertices.size();
  for (size_t i = 0; i < mb.vertices.size(); ++i)
    if (glm::distance(mb.vertices[i].position, glm::vec3(0.5f, 0.5f, 0)) < 1e-6f) top = i;
  ASSERT_LT(top, mb.vertices.size());
  EXPECT_EQ(mb.joints[top].x, 2);
  EXPECT_LT(glm::distance(blend(s, b, top), glm::vec3(0, 0.5f, -0.5f)), 1e-5f);
}

TEST(SceneJsonSkin, AnimatedTwistDrivesEveryJoint) {
  Scene s = parseOk(R"({"objects": [{"name": "a", "mesh": {"type": "cylinder", "bones": 3},
    "skin": {"twist": 30, "animation": {"times": [0, 1], "twist": [0, 180]}}}]})");
  ASSERT_EQ(s.animations.size(), 1u);
  EXPECT_EQ(s.animations[0].channels.size(), 2u) << "joints 1 and 2";
  const Skin& skin = s.skins[0];
  // Loaded at the first key (twist 0): the top joint matrix is the identity.
  EXPECT_LT(glm::distance(apply(skin.jointMatrices[2], {0.5f, 0.5f, 0}), glm::vec3(0.5f, 0.5f, 0)), 1e-6f);
  auto r = poseAt(s, 0.5f); // twist 90: 45° per joint
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_LT(glm::distance(apply(s.skins[0].jointMatrices[2], {0.5f, 0.5f, 0}), glm::vec3(0, 0.5f, -0.5f)),
            1e-5f);
}

// The cube face (0..5: +X, -X, +Y, -Y, +Z, -Z) a point on the cube's surface lies on.
int faceOf(glm::vec3 p) {
  const glm::vec3 a = glm::abs(p);
  const int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
  return 2 * axis + (p[axis] > 0.0f ? 0 : 1);
}

glm::vec3 faceNormal(int face) {
  glm::vec3 n(0.0f);
  n[face / 2] = face % 2 ? -1.0f : 1.0f;
  return n;
}

TEST(SceneJsonSkin, ProjectedMorphTargetsLandOnTheShape) {
  Mesh sphere = makeUvSphere(0.5f, 32, 16);
  addProjectedMorphTarget(sphere, MorphShape::Cube, 1.0f);
  addProjectedMorphTarget(sphere, MorphShape::Sphere, 2.0f);
  ASSERT_EQ(sphere.morphTargets.size(), 2u);
  EXPECT_EQ(sphere.defaultWeights, (std::vector<float>{0.0f, 0.0f}));
  const size_t n = sphere.vertices.size();
  std::vector<glm::vec3> onCube(n);
  for (size_t i = 0; i < n; ++i) {
    const gfx::Vertex& v = sphere.vertices[i];
    onCube[i] = v.position + sphere.morphTargets[0].position[i];
    const glm::vec3 a = glm::abs(onCube[i]);
    ASSERT_NEAR(std::max({a.x, a.y, a.z}), 0.5f, 1e-6f) << "on the unit cube's surface";
    ASSERT_LT(glm::length(glm::cross(onCube[i], v.position)), 1e-6f) << "along the ray through the vertex";
    const glm::vec3 cubeNormal = v.normal + sphere.morphTargets[0].normal[i];
    ASSERT_NEAR(glm::length(cubeNormal), 1.0f, 1e-5f);
    // Outward: near the direction from the centre (it is that direction at face centres, edges and corners).
    ASSERT_GT(glm::dot(cubeNormal, glm::normalize(onCube[i])), 0.5f) << "outward";
    const glm::vec3 onSphere = v.position + sphere.morphTargets[1].position[i];
    ASSERT_NEAR(glm::length(onSphere), 2.0f, 1e-5f);
    ASSERT_LT(glm::distance(v.normal + sphere.morphTargets[1].normal[i], onSphere / 2.0f), 1e-5f);
  }
  // Where every triangle around a vertex lies on one face, the cube normal is that face's normal: the
  // faces shade flat. (Seam and pole vertices are welded with copies whose triangles are not listed here.)
  std::vector<int> faceAround(n,
                              -2); // -2: none seen yet, -1: triangles on different faces or astride an edge
  for (size_t t = 0; t < sphere.indices.size(); t += 3) {
    const uint32_t a = sphere.indices[t], b = sphere.indices[t + 1], c = sphere.indices[t + 2];
    const int f = faceOf(onCube[a]) == faceOf(onCube[b]) && faceOf(onCube[b]) == faceOf(onCube[c])
                      ? faceOf(onCube[a])
                      : -1;
    for (uint32_t v : {a, b, c}) faceAround[v] = faceAround[v] == -2 || faceAround[v] == f ? f : -1;
  }
  int flat = 0;
  for (size_t i = 0; i < n; ++i) {
    const float u = sphere.vertices[i].uv0.x, w = sphere.vertices[i].uv0.y;
    if (faceAround[i] < 0 || u == 0.0f || u == 1.0f || w == 0.0f || w == 1.0f) continue;
    ++flat;
    EXPECT_LT(glm::distance(sphere.vertices[i].normal + sphere.morphTargets[0].normal[i],
                            faceNormal(faceAround[i])),
              1e-5f)
        << "vertex " << i;
  }
  EXPECT_GT(flat, int(n) / 4) << "most vertices are inside a face";
}

} // namespace
} // namespace rtr::scene
