// Key-frame sampling and the pose of the node hierarchy (see animation.h).
//
// Interpolation follows glTF 2.0 §3.11 and Appendix C. With keys t_k < t_{k+1} around t,
// s = (t - t_k) / (t_{k+1} - t_k) and Δt = t_{k+1} - t_k:
//   STEP         v_k
//   LINEAR       (1 - s) v_k + s v_{k+1}; rotations: slerp(q_k, q_{k+1}, s) along the shortest arc
//   CUBICSPLINE  (2s³ - 3s² + 1) v_k + (s³ - 2s² + s) Δt b_k + (-2s³ + 3s²) v_{k+1} + (s³ - s²) Δt a_{k+1}
//                (a: in-tangent, b: out-tangent, stored per key as a, v, b; the tangents are per second,
//                hence the Δt), rotations normalised afterwards.
// Before the first key the first value holds, after the last key the last one (no extrapolation).
// What is GLM's: slerp (glm::slerp already negates one end when their dot product is negative, so it takes
// the shortest arc, and falls back to a linear blend when the ends nearly coincide), mat4_cast, translate
// and scale. Ours: the key search, the Hermite spline, normalisation, and the order of evaluation.
#include "scene/animation.h"

#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace rtr::scene {
namespace {

Error poseError(const std::string& message) {
  return makeError("poseAt: " + message);
}

// Where t falls among the keys: between key k and key `next` at fraction s (next == k, s = 0 when t is at
// or outside the ends, or there is one key).
struct KeySpan {
  size_t k = 0, next = 0;
  float s = 0.0f, dt = 0.0f;
};

KeySpan findKeys(const std::vector<float>& input, float t) {
  const size_t n = input.size();
  if (n == 1 || t <= input.front()) return {};
  if (t >= input.back()) return {n - 1, n - 1, 0.0f, 0.0f};
  const size_t next = size_t(std::upper_bound(input.begin(), input.end(), t) - input.begin()); // t_next > t
  const size_t k = next - 1;
  const float dt = input[next] - input[k];
  return {k, next, (t - input[k]) / dt, dt};
}

// The value (not a tangent) of key k, component i.
float keyValue(const AnimationSampler& s, size_t k, int i) {
  const size_t c = size_t(s.components);
  return s.interpolation == Interpolation::CubicSpline ? s.output[(3 * k + 1) * c + size_t(i)]
                                                       : s.output[k * c + size_t(i)];
}

glm::dquat keyQuat(const AnimationSampler& s, size_t k) { // output stores (x, y, z, w)
  return glm::normalize(
      glm::dquat(keyValue(s, k, 3), keyValue(s, k, 0), keyValue(s, k, 1), keyValue(s, k, 2)));
}

// The sampler at t, `components` floats; rotation samplers give a unit quaternion as (x, y, z, w).
std::vector<float> sample(const AnimationSampler& s, float t, bool rotation) {
  const KeySpan span = findKeys(s.input, t);
  const int c = s.components;
  std::vector<float> out(static_cast<size_t>(c));
  if (span.next == span.k || s.interpolation == Interpolation::Step) {
    for (int i = 0; i < c; ++i) out[size_t(i)] = keyValue(s, span.k, i);
  } else if (s.interpolation == Interpolation::Linear && rotation) {
    const glm::dquat q =
        glm::normalize(glm::slerp(keyQuat(s, span.k), keyQuat(s, span.next), double(span.s)));
    out = {float(q.x), float(q.y), float(q.z), float(q.w)};
    return out;
  } else if (s.interpolation == Interpolation::Linear) {
    for (int i = 0; i < c; ++i)
      out[size_t(i)] = (1.0f - span.s) * keyValue(s, span.k, i) + span.s * keyValue(s, span.next, i);
  } else {
    const double u = span.s, u2 = u * u, u3 = u2 * u, dt = span.dt;
    const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    const size_t n = size_t(c);
    for (size_t i = 0; i < n; ++i) {
      const double v0 = s.output[(3 * span.k + 1) * n + i], b0 = s.output[(3 * span.k + 2) * n + i];
      const double v1 = s.output[(3 * span.next + 1) * n + i], a1 = s.output[3 * span.next * n + i];
      out[i] = float(h00 * v0 + h10 * dt * b0 + h01 * v1 + h11 * dt * a1);
    }
  }
  if (rotation) { // keys need not be exactly unit, and the spline leaves the sphere
    glm::dquat q(out[3], out[0], out[1], out[2]);
    const double len = glm::length(q);
    q = len > 1e-12 && std::isfinite(len) ? q / len : keyQuat(s, span.k);
    out = {float(q.x), float(q.y), float(q.z), float(q.w)};
  }
  return out;
}

int componentsOf(AnimatedProperty p) {
  return p == AnimatedProperty::Rotation ? 4 : p == AnimatedProperty::Weights ? 0 : 3; // 0: any
}

// Checks what sample() and the write to the node rely on; `what` names the channel.
Result<void> checkChannel(const Scene& scene, const Animation& a, const AnimationChannel& ch,
                          const std::string& what) {
  if (ch.sampler < 0 || size_t(ch.sampler) >= a.samplers.size())
    return poseError(what + ": sampler " + std::to_string(ch.sampler) +
                     " does not exist (the animation has " + std::to_string(a.samplers.size()) + ")");
  if (ch.node < 0 || size_t(ch.node) >= scene.nodes.size())
    return poseError(what + ": node " + std::to_string(ch.node) + " does not exist (the scene has " +
                     std::to_string(scene.nodes.size()) + ")");
  if (ch.property >= AnimatedProperty::Count) return poseError(what + ": unknown property");
  if (scene.nodes[size_t(ch.node)].matrix && ch.property != AnimatedProperty::Weights)
    return poseError(what + ": node " + std::to_string(ch.node) +
                     " has a fixed matrix and cannot be animated");
  const AnimationSampler& s = a.samplers[size_t(ch.sampler)];
  const int expected = componentsOf(ch.property);
  if (s.components < 1 || (expected && s.components != expected))
    return poseError(what + ": the sampler has " + std::to_string(s.components) + " components per key");
  if (s.interpolation >= Interpolation::Count) return poseError(what + ": unknown interpolation");
  const size_t perKey = size_t(s.components) * (s.interpolation == Interpolation::CubicSpline ? 3 : 1);
  if (s.input.empty() || s.output.size() != s.input.size() * perKey)
    return poseError(what + ": the sampler has " + std::to_string(s.input.size()) + " key times and " +
                     std::to_string(s.output.size()) + " output values (expected " + std::to_string(perKey) +
                     " per key)");
  for (size_t k = 0; k < s.input.size(); ++k)
    if (!std::isfinite(s.input[k]) || (k > 0 && !(s.input[k] > s.input[k - 1])))
      return poseError(what + ": key times must be finite and strictly increasing (key " + std::to_string(k) +
                       ")");
  return {};
}

// Clamping t to the animation's [start, end] is left to each sampler: every sampler holds its first value
// before its first key and its last after its last, so the result is the same as clamping to the span of
// all keys first, and does not depend on start/end having been filled in.
void applyAnimation(Scene& scene, const Animation& a, float t) {
  for (const AnimationChannel& ch : a.channels) {
    const bool rotation = ch.property == AnimatedProperty::Rotation;
    const std::vector<float> v = sample(a.samplers[size_t(ch.sampler)], t, rotation);
    Node& node = scene.nodes[size_t(ch.node)];
    switch (ch.property) {
    case AnimatedProperty::Translation:
      node.translation = {v[0], v[1], v[2]};
      break;
    case AnimatedProperty::Rotation:
      node.rotation = glm::quat(v[3], v[0], v[1], v[2]);
      break;
    case AnimatedProperty::Scale:
      node.scale = {v[0], v[1], v[2]};
      break;
    default:
      node.weights = v;
      break;
    }
  }
}

double norm2(const glm::quat& q) {
  return glm::dot(glm::dquat(q), glm::dquat(q));
}

// local = T * R * S, composed as the importer always did (translate, then rotate, then scale the columns)
// so a static node gets bit for bit the matrix it had before nodes were kept. A rotation that is unit to
// float precision is used as it is; any other is normalised (in double).

glm::mat4 localMatrix(const Node& n) {
  if (n.matrix) return *n.matrix;
  glm::quat q = n.rotation;
  const double len2 = norm2(q);
  if (std::abs(len2 - 1.0) > 1e-6) q = glm::quat(glm::dquat(q) / std::sqrt(len2));
  glm::mat4 m = glm::translate(glm::mat4(1.0f), n.translation);
  m = m * glm::mat4_cast(q);
  return glm::scale(m, n.scale);
}

// Everything poseAt relies on, checked before anything is written (so a failure leaves the scene as it was).
Result<void> check(const Scene& scene) {
  for (size_t a = 0; a < scene.animations.size(); ++a)
    for (size_t c = 0; c < scene.animations[a].channels.size(); ++c)
      RTR_TRY(checkChannel(scene, scene.animations[a], scene.animations[a].channels[c],
                           "animation " + std::to_string(a) + " channel " + std::to_string(c)));
  for (size_t i = 0; i < scene.nodes.size(); ++i) {
    const Node& n = scene.nodes[i];
    if (n.parent >= int(i))
      return poseError("node " + std::to_string(i) + ": parent " + std::to_string(n.parent) +
                       " does not come before it");
    const double len2 = norm2(n.rotation);
    if (!n.matrix && !(len2 > 1e-24 && std::isfinite(len2)))
      return poseError("node " + std::to_string(i) + ": rotation has zero length");
  }
  for (const Object& o : scene.objects)
    if (o.node >= 0 && size_t(o.node) >= scene.nodes.size())
      return poseError("object '" + o.name + "': node " + std::to_string(o.node) +
                       " does not exist (the scene has " + std::to_string(scene.nodes.size()) + ")");
  for (size_t s = 0; s < scene.skins.size(); ++s)
    for (size_t j = 0; j < scene.skins[s].joints.size(); ++j) {
      const int node = scene.skins[s].joints[j];
      if (node < 0 || size_t(node) >= scene.nodes.size())
        return poseError("skin " + std::to_string(s) + " joint " + std::to_string(j) + ": node " +
                         std::to_string(node) + " does not exist (the scene has " +
                         std::to_string(scene.nodes.size()) + ")");
    }
  return {};
}

void updateWorld(Scene& scene) {
  for (Node& n : scene.nodes) {
    const glm::mat4 local = localMatrix(n);
    n.world = n.parent >= 0 ? scene.nodes[size_t(n.parent)].world * local : local;
  }
}

void updateObjects(Scene& scene) {
  for (Object& o : scene.objects) {
    if (o.node < 0) continue; // placed by its own transforms (rtr JSON objects)
    const Node& n = scene.nodes[size_t(o.node)];
    o.transforms = {n.world};
    // One weight per morph target of the mesh, so a renderer can index by target without checking.
    const Mesh* mesh =
        o.mesh >= 0 && size_t(o.mesh) < scene.meshes.size() ? &scene.meshes[size_t(o.mesh)] : nullptr;
    const std::vector<float>& w = !n.weights.empty() || !mesh ? n.weights : mesh->defaultWeights;
    o.morphWeights.assign(mesh ? mesh->morphTargets.size() : w.size(), 0.0f);
    std::copy_n(w.begin(), std::min(w.size(), o.morphWeights.size()), o.morphWeights.begin());
  }
}

void updateSkins(Scene& scene) {
  for (Skin& skin : scene.skins) {
    skin.jointMatrices.resize(skin.joints.size());
    for (size_t j = 0; j < skin.joints.size(); ++j) {
      const glm::mat4& world = scene.nodes[size_t(skin.joints[j])].world;
      skin.jointMatrices[j] = j < skin.inverseBind.size() ? world * skin.inverseBind[j] : world;
    }
  }
}

} // namespace

Result<void> poseAt(Scene& scene, float seconds) {
  if (!std::isfinite(seconds)) return poseError("the time must be a finite number of seconds");
  RTR_TRY(check(scene));
  for (const Animation& a : scene.animations) applyAnimation(scene, a, seconds);
  updateWorld(scene);
  updateObjects(scene);
  updateSkins(scene);
  return {};
}

std::pair<float, float> animationRange(const Scene& scene) {
  if (scene.animations.empty()) return {0.0f, 0.0f};
  std::pair<float, float> range{scene.animations[0].start, scene.animations[0].end};
  for (const Animation& a : scene.animations) {
    range.first = std::min(range.first, a.start);
    range.second = std::max(range.second, a.end);
  }
  return range;
}

} // namespace rtr::scene
