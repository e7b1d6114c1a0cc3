// The issue-4 demo scenes (assets/scenes) hold what their descriptions promise, checked on the loaded and
// posed Scene (the renderers are checked against each other in tests/cross): the skinned cylinders really
// collapse with LBS and keep their volume with DQS, the gimbal reaches the slerped orientation through
// gimbal lock, the slerp path's tip meets the key markers, and so on.
#include "core/dual_quaternion.h"
#include "scene/load.h"
#include "support/paths.h"

#include <cmath>
#include <glm/gtc/matrix_access.hpp>
#include <gtest/gtest.h>

namespace rtr::scene {
namespace {

Scene load(const std::string& name) {
  auto r = loadScene(test::sourceDir() / "assets" / "scenes" / name);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? std::move(*r) : Scene{};
}

void pose(Scene& s, float t) {
  auto r = poseAt(s, t);
  ASSERT_TRUE(r.ok()) << r.error().message;
}

const Object* find(const Scene& s, const std::string& name) {
  for (const Object& o : s.objects)
    if (o.name == name) return &o;
  ADD_FAILURE() << "no object " << name;
  return nullptr;
}

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) {
  return glm::vec3(m * glm::vec4(p, 1.0f));
}

// Largest difference between the images of the unit axes under the rotation parts of a and b.
float rotationDistance(const glm::mat4& a, const glm::mat4& b) {
  float d = 0.0f;
  for (int c = 0; c < 3; ++c)
    d = std::max(d, glm::distance(glm::normalize(glm::vec3(a[c])), glm::normalize(glm::vec3(b[c]))));
  return d;
}

// Mean distance of the skinned mid-height ring of a skinned cylinder from the line through the skinned
// ring's centre, relative to the rest radius; LBS blends matrices (§4.4), DQS dual quaternions.
float midRingRadiusRatio(const Scene& s, const Object& o) {
  const Mesh& m = s.meshes[size_t(o.mesh)];
  const Skin& skin = s.skins[size_t(o.skin)];
  std::vector<glm::vec3> ring;
  float rest = 0.0f;
  for (size_t v = 0; v < m.vertices.size(); ++v) {
    const glm::vec3 p = m.vertices[v].position;
    if (std::fabs(p.y) > 1e-5f || std::fabs(m.vertices[v].normal.y) > 0.5f) continue; // side ring at y = 0
    rest = std::hypot(p.x, p.z);
    glm::vec3 u(0.0f);
    if (o.skinning == SkinningMethod::Linear) {
      for (int i = 0; i < 4; ++i) u += m.weights[v][i] * apply(skin.jointMatrices[m.joints[v][i]], p);
    } else {
      std::vector<DualQuat> d;
      std::vector<float> w;
      for (int i = 0; i < 4; ++i)
        if (m.weights[v][i] > 0.0f) {
          d.push_back(dualQuatFromMatrix(skin.jointMatrices[m.joints[v][i]]));
          w.push_back(m.weights[v][i]);
        }
      u = transformPoint(blend(d, w), p);
    }
    ring.push_back(u);
  }
  EXPECT_GE(ring.size(), 16u);
  glm::vec3 centre(0.0f);
  for (const glm::vec3& p : ring) centre += p / float(ring.size());
  float mean = 0.0f;
  for (const glm::vec3& p : ring) mean += glm::distance(p, centre) / float(ring.size());
  return mean / rest;
}

TEST(DemoScenes, SkinningShowsTheCandyWrapperOnlyWithLinearBlending) {
  Scene s = load("skinning.json");
  const Object* lbs = find(s, "linear");
  const Object* dqs = find(s, "dual-quaternion");
  ASSERT_TRUE(lbs && dqs);
  EXPECT_EQ(lbs->skinning, SkinningMethod::Linear);
  EXPECT_EQ(dqs->skinning, SkinningMethod::DualQuaternion);
  EXPECT_EQ(lbs->mesh, dqs->mesh) << "the same cylinder";
  // 160° of twist between two bones: LBS shrinks the middle ring to about cos(80°) = 0.17 of its radius.
  EXPECT_LT(midRingRadiusRatio(s, *lbs), 0.3f);
  EXPECT_GT(midRingRadiusRatio(s, *dqs), 0.95f);
  pose(s, 2.0f); // untwisted: both keep their radius
  EXPECT_GT(midRingRadiusRatio(s, *find(s, "linear")), 0.9f);
}

TEST(DemoScenes, GimbalReachesTheSlerpedOrientationThroughGimbalLock) {
  Scene s = load("gimbal-lock.json");
  const Object* euler = find(s, "euler-dart");
  const Object* slerp = find(s, "slerp-dart");
  const Object* rollRing = find(s, "roll-ring");
  const Object* pitchRing = find(s, "pitch-ring");
  ASSERT_TRUE(euler && slerp && rollRing && pitchRing);
  // The rings are a parent chain: dart -> head -> pitch -> roll.
  const Node& dartNode = s.nodes[size_t(euler->node)];
  const Node& head = s.nodes[size_t(dartNode.parent)];
  const Node& pitch = s.nodes[size_t(head.parent)];
  EXPECT_EQ(head.name, "head");
  EXPECT_EQ(pitch.name, "pitch");
  EXPECT_EQ(s.nodes[size_t(pitch.parent)].name, "roll");
  EXPECT_LT(rotationDistance(euler->transforms[0], slerp->transforms[0]), 1e-5f) << "same start";
  pose(s, 1.5f);
  EXPECT_GT(rotationDistance(euler->transforms[0], slerp->transforms[0]), 0.5f) << "different paths";
  pose(s, 3.0f);
  EXPECT_LT(rotationDistance(euler->transforms[0], slerp->transforms[0]), 1e-4f) << "same end";
  // Locked: the pitch ring lies in the roll ring's plane (their torus axes, local +Y, are parallel).
  const glm::vec3 rollAxis = glm::normalize(glm::vec3(rollRing->transforms[0][1]));
  const glm::vec3 pitchAxis = glm::normalize(glm::vec3(pitchRing->transforms[0][1]));
  EXPECT_GT(std::fabs(glm::dot(rollAxis, pitchAxis)), 0.9999f);
}

TEST(DemoScenes, SlerpPathTipMeetsTheKeyMarkersAndStaysOnTheSphere) {
  Scene s = load("slerp-path.json");
  const Object* tip = find(s, "tip");
  const Object* keys = find(s, "keys");
  ASSERT_TRUE(tip && keys);
  ASSERT_EQ(keys->transforms.size(), 3u);
  const glm::vec3 pivot(0, 1.3f, 0);
  // The cone's apex is at +height/2 = 0.125 along its axis, which points along the arrow: 1.2 from the pivot.
  auto apex = [&] { return apply(tip->transforms[0], {0, 0.125f, 0}); };
  for (int k = 1; k <= 3; ++k) {
    pose(s, float(k));
    EXPECT_LT(glm::distance(apex(), apply(keys->transforms[size_t(k % 3)], {0, 0, 0})), 1e-4f) << "key " << k;
  }
  for (float t = 0.0f; t <= 4.0f; t += 0.125f) {
    pose(s, t);
    EXPECT_NEAR(glm::distance(apex(), pivot), 1.2f, 1e-4f) << "t " << t;
  }
}

TEST(DemoScenes, InstancingDrawsManyCopiesPerObject) {
  Scene s = load("instancing.json");
  const Object* spiral = find(s, "spiral");
  const Object* tori = find(s, "tori");
  ASSERT_TRUE(spiral && tori);
  EXPECT_EQ(spiral->transforms.size(), 60u);
  EXPECT_EQ(tori->transforms.size(), 5u);
  // Each step scales by 0.975: the last cube is 0.975^59 the size of the first.
  const float first = glm::length(glm::vec3(spiral->transforms.front()[0]));
  const float last = glm::length(glm::vec3(spiral->transforms.back()[0]));
  EXPECT_NEAR(last / first, std::pow(0.975f, 59.0f), 1e-4f);
  // The fourth torus is sheared: its x axis stays, its z axis leans into x.
  EXPECT_NEAR(tori->transforms[3][2][0], 0.8f, 1e-6f);
  EXPECT_TRUE(s.nodes.empty()) << "instanced objects keep fixed transforms";
}

TEST(DemoScenes, MorphRowSpansTheWeights) {
  Scene s = load("morph.json");
  const char* names[] = {"w0", "w25", "w50", "w75", "w100"};
  for (int i = 0; i < 5; ++i) {
    const Object* o = find(s, names[i]);
    ASSERT_TRUE(o);
    ASSERT_EQ(o->morphWeights.size(), 1u);
    EXPECT_FLOAT_EQ(o->morphWeights[0], 0.25f * float(i));
    EXPECT_EQ(o->mesh, find(s, "w0")->mesh) << "one shared mesh";
  }
  EXPECT_LT(find(s, "negative")->morphWeights.at(0), 0.0f);
  pose(s, 1.0f);
  EXPECT_NEAR(find(s, "animated")->morphWeights.at(0), 1.0f, 1e-6f);
}

} // namespace
} // namespace rtr::scene
