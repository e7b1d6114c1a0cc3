// glTF animations -> Scene::animations (see gltf_animation.h).
#include "scene/gltf_animation.h"

#include "scene/gltf_accessor.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

namespace rtr::scene::gltf {
namespace {

using N = NormalizedRule;

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

// What a channel needs of its sampler's output.
struct OutputShape {
  AnimatedProperty property;
  int components; // per key value: 3, 4, or the morph target count
};

std::optional<AnimatedProperty> propertyOf(const std::string& path) {
  if (path == "translation") return AnimatedProperty::Translation;
  if (path == "rotation") return AnimatedProperty::Rotation;
  if (path == "scale") return AnimatedProperty::Scale;
  if (path == "weights") return AnimatedProperty::Weights;
  return std::nullopt;
}

const char* pathOf(AnimatedProperty p) {
  switch (p) {
  case AnimatedProperty::Translation:
    return "translation";
  case AnimatedProperty::Rotation:
    return "rotation";
  case AnimatedProperty::Scale:
    return "scale";
  default:
    return "weights";
  }
}

Result<Interpolation> interpolationOf(const Context& ctx, const std::string& name, const std::string& where) {
  if (name == "LINEAR") return Interpolation::Linear;
  if (name == "STEP") return Interpolation::Step;
  if (name == "CUBICSPLINE") return Interpolation::CubicSpline;
  return ctx.error(where, "unknown interpolation '" + name + "' (expected LINEAR, STEP or CUBICSPLINE)");
}

size_t targetCount(const Context& ctx, const tinygltf::Node& node) {
  if (node.mesh < 0 || size_t(node.mesh) >= ctx.model.meshes.size()) return 0;
  const auto& primitives = ctx.model.meshes[size_t(node.mesh)].primitives;
  return primitives.empty() ? 0 : primitives[0].targets.size();
}

Result<std::vector<float>> readKeyTimes(Context& ctx, int accessor, const std::string& where) {
  auto count = accessorCount(ctx, accessor, where);
  RTR_TRY(count);
  RTR_TRY(ctx.chargeAnimationFloats(*count, where));
  auto times = readFloats(ctx, accessor, where, {TINYGLTF_TYPE_SCALAR}, {{kFloat, N::Forbidden}});
  RTR_TRY(times);
  const std::vector<float>& t = times->values;
  for (size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(t[k]) || t[k] < 0.0f)
      return ctx.error(where, "key time " + std::to_string(k) + " (" + std::to_string(t[k]) +
                                  ") must be a finite number of seconds >= 0");
    if (k > 0 && !(t[k] > t[k - 1]))
      return ctx.error(where, "key times must strictly increase: key " + std::to_string(k) + " (" +
                                  std::to_string(t[k]) + ") is not after key " + std::to_string(k - 1) +
                                  " (" + std::to_string(t[k - 1]) + ")");
  }
  return std::move(times->values);
}

Result<std::vector<float>> readKeyValues(Context& ctx, int accessor, const std::string& where,
                                         const OutputShape& shape, size_t keys, Interpolation interpolation) {
  auto count = accessorCount(ctx, accessor, where);
  RTR_TRY(count);
  const bool vec = shape.property != AnimatedProperty::Weights;
  const size_t perKey =
      (interpolation == Interpolation::CubicSpline ? 3 : 1) * (vec ? 1 : size_t(shape.components));
  if (*count != keys * perKey)
    return ctx.error(where, "accessor " + std::to_string(accessor) + " has " + std::to_string(*count) +
                                " elements, expected " + std::to_string(keys * perKey) + " (" +
                                std::to_string(perKey) + " per key time for " + pathOf(shape.property) +
                                (interpolation == Interpolation::CubicSpline ? ", CUBICSPLINE" : "") + ")");
  RTR_TRY(ctx.chargeAnimationFloats(*count * (vec ? size_t(shape.components) : 1), where));
  const std::initializer_list<ComponentRule> normalizedToo = {
      {kFloat, N::Forbidden},
      {TINYGLTF_COMPONENT_TYPE_BYTE, N::Required},
      {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, N::Required},
      {TINYGLTF_COMPONENT_TYPE_SHORT, N::Required},
      {TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, N::Required}};
  auto values = shape.property == AnimatedProperty::Rotation
                    ? readFloats(ctx, accessor, where, {TINYGLTF_TYPE_VEC4}, normalizedToo)
                : vec ? readFloats(ctx, accessor, where, {TINYGLTF_TYPE_VEC3}, {{kFloat, N::Forbidden}})
                      : readFloats(ctx, accessor, where, {TINYGLTF_TYPE_SCALAR}, normalizedToo);
  RTR_TRY(values);
  const std::vector<float>& v = values->values;
  for (size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return ctx.error(where, "value " + std::to_string(i) + " is not finite");
  if (shape.property == AnimatedProperty::Rotation) {
    const bool cubic = interpolation == Interpolation::CubicSpline;
    for (size_t k = 0; k < keys; ++k) {
      const float* q = &v[(cubic ? 3 * k + 1 : k) * 4];
      if (!(double(q[0]) * q[0] + double(q[1]) * q[1] + double(q[2]) * q[2] + double(q[3]) * q[3] > 1e-12))
        return ctx.error(where, "the rotation of key " + std::to_string(k) + " has zero length");
    }
  }
  return std::move(values->values);
}

struct AnimationBuilder {
  Context& ctx;
  const NodeTree& tree;
  const tinygltf::Animation& source;
  const std::string where; // "$.animations[i]"

  // The channel's property and output shape, after checking its references; nullopt: dropped.
  Result<std::optional<AnimationChannel>> channel(size_t c, std::vector<std::optional<OutputShape>>& shapes,
                                                  std::set<std::pair<int, int>>& driven) {
    const tinygltf::AnimationChannel& ch = source.channels[c];
    const std::string at = where + ".channels[" + std::to_string(c) + "]";
    if (ch.sampler < 0 || size_t(ch.sampler) >= source.samplers.size())
      return ctx.error(at + ".sampler", "sampler " + std::to_string(ch.sampler) +
                                            " does not exist (the animation has " +
                                            std::to_string(source.samplers.size()) + ")");
    const size_t nodeCount = ctx.model.nodes.size();
    if (ch.target_node < 0 || size_t(ch.target_node) >= nodeCount)
      return ctx.error(at + ".target.node", "node " + std::to_string(ch.target_node) +
                                                " does not exist (the file has " + std::to_string(nodeCount) +
                                                ")");
    const auto property = propertyOf(ch.target_path);
    if (!property)
      return ctx.error(at + ".target.path", "unsupported path '" + ch.target_path +
                                                "' (expected translation, rotation, scale or weights)");
    const tinygltf::Node& node = ctx.model.nodes[size_t(ch.target_node)];
    OutputShape shape{*property, *property == AnimatedProperty::Rotation ? 4 : 3};
    if (*property == AnimatedProperty::Weights) {
      shape.components = int(targetCount(ctx, node));
      if (shape.components == 0)
        return ctx.error(at + ".target.node", "node " + std::to_string(ch.target_node) +
                                                  " has no mesh with morph targets for 'weights'");
    } else if (node.matrix.size() == 16) {
      return ctx.error(at + ".target.node", "node " + std::to_string(ch.target_node) +
                                                " has a matrix; an animated node must use translation, "
                                                "rotation and scale");
    }
    if (!driven.insert({ch.target_node, int(*property)}).second)
      return ctx.error(at, "another channel of this animation already drives " + ch.target_path +
                               " of node " + std::to_string(ch.target_node));
    std::optional<OutputShape>& used = shapes[size_t(ch.sampler)];
    const bool sameShape =
        used && used->components == shape.components &&
        (used->property == AnimatedProperty::Rotation) == (shape.property == AnimatedProperty::Rotation) &&
        (used->property == AnimatedProperty::Weights) == (shape.property == AnimatedProperty::Weights);
    if (used && !sameShape)
      return ctx.error(at + ".sampler", "sampler " + std::to_string(ch.sampler) + " is also used for " +
                                            pathOf(used->property) + ", which needs values of another shape");
    used = shape;
    const int placed = tree.sceneIndex[size_t(ch.target_node)];
    if (placed < 0) {
      ctx.warn(at + ": node " + std::to_string(ch.target_node) +
               " is not in the shown scene, channel ignored");
      return std::optional<AnimationChannel>();
    }
    return std::optional<AnimationChannel>(AnimationChannel{ch.sampler, placed, *property});
  }

  Result<AnimationSampler> sampler(size_t s, const std::optional<OutputShape>& shape) {
    const tinygltf::AnimationSampler& gs = source.samplers[s];
    const std::string at = where + ".samplers[" + std::to_string(s) + "]";
    AnimationSampler out;
    auto interpolation = interpolationOf(ctx, gs.interpolation, at + ".interpolation");
    RTR_TRY(interpolation);
    out.interpolation = *interpolation;
    if (!shape) return out; // no channel uses it
    auto input = readKeyTimes(ctx, gs.input, at + ".input");
    RTR_TRY(input);
    auto output = readKeyValues(ctx, gs.output, at + ".output", *shape, input->size(), out.interpolation);
    RTR_TRY(output);
    out.input = std::move(*input);
    out.output = std::move(*output);
    out.components = shape->components;
    return out;
  }

  Result<Animation> build(size_t index) {
    Animation a;
    a.name = source.name.empty() ? "animation" + std::to_string(index) : source.name;
    std::vector<std::optional<OutputShape>> shapes(source.samplers.size());
    std::set<std::pair<int, int>> driven;
    for (size_t c = 0; c < source.channels.size(); ++c) {
      auto ch = channel(c, shapes, driven);
      RTR_TRY(ch);
      if (*ch) a.channels.push_back(**ch);
    }
    bool first = true;
    for (size_t s = 0; s < source.samplers.size(); ++s) {
      auto sm = sampler(s, shapes[s]);
      RTR_TRY(sm);
      if (!sm->input.empty()) {
        a.start = first ? sm->input.front() : std::min(a.start, sm->input.front());
        a.end = first ? sm->input.back() : std::max(a.end, sm->input.back());
        first = false;
      }
      a.samplers.push_back(std::move(*sm));
    }
    return a;
  }
};

} // namespace

Result<std::vector<Animation>> convertAnimations(Context& ctx, const NodeTree& tree) {
  std::vector<Animation> out;
  for (size_t i = 0; i < ctx.model.animations.size(); ++i) {
    AnimationBuilder builder{ctx, tree, ctx.model.animations[i], jsonPath("animations", i)};
    auto a = builder.build(i);
    RTR_TRY(a);
    out.push_back(std::move(*a));
  }
  return out;
}

} // namespace rtr::scene::gltf
