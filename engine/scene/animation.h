#pragma once
// The scene's transform hierarchy and what moves it (note §4: transforms, quaternions, vertex blending,
// morphing): nodes with local T·R·S, skins (joints + inverse bind matrices, §4.4), and key-frame
// animations (glTF 2.0 §3.11: samplers with STEP, LINEAR and CUBICSPLINE interpolation driving a node's
// translation, rotation (slerp for LINEAR), scale, or morph weights).
//
// poseAt(scene, t) evaluates everything at time t and writes the results where the renderers read them:
// Object::transforms, Object::morphWeights and Skin::jointMatrices.
#include "core/result.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

namespace rtr::scene {

struct Scene;

struct Node {
  std::string name;
  int parent = -1;                            // index into Scene::nodes; parents come before their children
  glm::vec3 translation{0.0f};                // local = T * R * S (glTF's order)
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f}; // glm::quat is (w, x, y, z)
  glm::vec3 scale{1.0f};
  std::optional<glm::mat4> matrix; // a fixed local matrix instead of T*R*S (glTF "matrix"; not animatable)
  std::vector<float> weights;      // morph target weights of the node's mesh (empty: the mesh's defaults)
  glm::mat4 world{1.0f};           // parent's world * local, written by poseAt()
};

// Vertex blending (note §4.4): each skinned vertex is blended by up to four joints.
struct Skin {
  std::string name;
  std::vector<int> joints;            // node indices
  std::vector<glm::mat4> inverseBind; // per joint: bind-pose world -> joint space (glTF inverseBindMatrices)
  std::vector<glm::mat4> jointMatrices; // per joint: world(joint) * inverseBind, written by poseAt()
};

enum class SkinningMethod : uint8_t { Linear, DualQuaternion, Count }; // LBS, DQS (Kavan et al.)

enum class Interpolation : uint8_t { Step, Linear, CubicSpline, Count };
enum class AnimatedProperty : uint8_t { Translation, Rotation, Scale, Weights, Count };

struct AnimationSampler {
  std::vector<float> input;  // key times in seconds, strictly increasing
  std::vector<float> output; // per key `components` floats (CUBICSPLINE: in-tangent, value, out-tangent)
  int components = 3; // 3 (translation, scale), 4 (rotation quaternion x, y, z, w), weights: target count
  Interpolation interpolation = Interpolation::Linear;
};

struct AnimationChannel {
  int sampler = -1; // index into Animation::samplers
  int node = -1;    // index into Scene::nodes
  AnimatedProperty property = AnimatedProperty::Translation;
};

struct Animation {
  std::string name;
  std::vector<AnimationSampler> samplers;
  std::vector<AnimationChannel> channels;
  float start = 0.0f, end = 0.0f; // the first and last key time over all samplers
};

// Evaluates every animation at `seconds` (clamped to each animation's [start, end]; a scene without
// animations is unchanged), then the node hierarchy's world matrices, then every Object with a node
// (transforms = {world(node)}, morphWeights = the node's weights or the mesh's defaults) and every Skin's
// joint matrices. Fails (one line) only on data that cannot be evaluated (e.g. a channel naming a missing
// node); loaders check that before.
Result<void> poseAt(Scene& scene, float seconds);

// The time span the scene's animations cover: [min start, max end], or {0, 0} without animations.
std::pair<float, float> animationRange(const Scene& scene);

} // namespace rtr::scene
