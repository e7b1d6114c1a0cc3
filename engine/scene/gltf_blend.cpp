// Joints, weights and morph targets of a glTF primitive (see gltf_blend.h).
#include "scene/gltf_blend.h"

#include "scene/gltf_accessor.h"
#include "scene/gltf_limits.h"

#include <cmath>
#include <set>

namespace rtr::scene::gltf {
namespace {

using N = NormalizedRule;

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE;
constexpr int kUByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT;
constexpr int kUShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;

// Accessor `index` (named at `where`) after checking it has one element per vertex.
Result<FloatArray> readPerVertex(Context& ctx, int index, const std::string& where, size_t vertexCount,
                                 std::initializer_list<int> types,
                                 std::initializer_list<ComponentRule> rules) {
  auto count = accessorCount(ctx, index, where);
  RTR_TRY(count);
  if (*count != vertexCount)
    return ctx.error(where, "accessor " + std::to_string(index) + " has " + std::to_string(*count) +
                                " elements but POSITION has " + std::to_string(vertexCount));
  return readFloats(ctx, index, where, types, rules);
}

int attribute(const tinygltf::Primitive& prim, const char* name) {
  const auto it = prim.attributes.find(name);
  return it == prim.attributes.end() ? -1 : it->second;
}

std::vector<glm::vec3> toVec3(const FloatArray& a) {
  std::vector<glm::vec3> out(a.count);
  for (size_t i = 0; i < a.count; ++i) out[i] = {a.values[3 * i], a.values[3 * i + 1], a.values[3 * i + 2]};
  return out;
}

Result<void> checkFinite(const Context& ctx, const FloatArray& a, const std::string& where) {
  for (size_t i = 0; i < a.values.size(); ++i)
    if (!std::isfinite(a.values[i]))
      return ctx.error(where, "element " + std::to_string(i / size_t(a.components)) + " is not finite");
  return {};
}

} // namespace

Result<void> readSkinAttributes(Context& ctx, const tinygltf::Primitive& prim, const std::string& where,
                                Mesh& mesh) {
  const int joints = attribute(prim, "JOINTS_0"), weights = attribute(prim, "WEIGHTS_0");
  if (joints < 0 && weights < 0) return {};
  const std::string at = where + ".attributes.";
  if (joints < 0 || weights < 0)
    return ctx.error(at + (joints < 0 ? "WEIGHTS_0" : "JOINTS_0"),
                     std::string("needs ") + (joints < 0 ? "JOINTS_0" : "WEIGHTS_0") + " as well");
  const size_t n = mesh.vertices.size();
  auto j = readPerVertex(ctx, joints, at + "JOINTS_0", n, {TINYGLTF_TYPE_VEC4},
                         {{kUByte, N::Forbidden}, {kUShort, N::Forbidden}});
  RTR_TRY(j);
  auto w = readPerVertex(ctx, weights, at + "WEIGHTS_0", n, {TINYGLTF_TYPE_VEC4},
                         {{kFloat, N::Forbidden}, {kUByte, N::Required}, {kUShort, N::Required}});
  RTR_TRY(w);
  if (attribute(prim, "JOINTS_1") >= 0 || attribute(prim, "WEIGHTS_1") >= 0)
    ctx.warn(at + "JOINTS_1: more than four joints per vertex are not supported; only JOINTS_0 and "
                  "WEIGHTS_0 are used (renormalised)");
  mesh.joints.resize(n);
  mesh.weights.resize(n);
  for (size_t v = 0; v < n; ++v) {
    const float* wv = &w->values[4 * v];
    double sum = 0.0;
    for (int k = 0; k < 4; ++k) {
      if (!std::isfinite(wv[k]) || wv[k] < 0.0f)
        return ctx.error(at + "WEIGHTS_0", "weight " + std::to_string(k) + " of vertex " + std::to_string(v) +
                                               " is negative or not finite");
      sum += wv[k];
    }
    if (!(sum > 0.0))
      return ctx.error(at + "WEIGHTS_0", "the weights of vertex " + std::to_string(v) + " sum to 0");
    for (int k = 0; k < 4; ++k) {
      mesh.joints[v][k] = uint16_t(j->values[4 * v + size_t(k)]); // exact: integers <= 65535
      mesh.weights[v][k] = float(wv[k] / sum);
    }
  }
  return {};
}

Result<void> readMorphTargets(Context& ctx, size_t meshIndex, size_t primitiveIndex, Mesh& mesh) {
  const tinygltf::Mesh& gm = ctx.model.meshes[meshIndex];
  const tinygltf::Primitive& prim = gm.primitives[primitiveIndex];
  const std::string meshWhere = jsonPath("meshes", meshIndex);
  const std::string where = meshWhere + ".primitives[" + std::to_string(primitiveIndex) + "].targets";
  const size_t targets = prim.targets.size();
  if (targets != gm.primitives[0].targets.size())
    return ctx.error(where, "has " + std::to_string(targets) + " morph targets but primitive 0 has " +
                                std::to_string(gm.primitives[0].targets.size()) +
                                " (all primitives of a mesh must have the same number)");
  if (!gm.weights.empty() && gm.weights.size() != targets)
    return ctx.error(meshWhere + ".weights", "has " + std::to_string(gm.weights.size()) +
                                                 " weights but the mesh has " + std::to_string(targets) +
                                                 " morph targets");
  if (targets > kMaxMorphTargets)
    return ctx.error(where, std::to_string(targets) + " morph targets exceed this importer's limit of " +
                                std::to_string(kMaxMorphTargets));
  for (size_t k = 0; k < gm.weights.size(); ++k)
    if (!std::isfinite(gm.weights[k]))
      return ctx.error(meshWhere + ".weights[" + std::to_string(k) + "]", "must be finite");
  mesh.defaultWeights.assign(targets, 0.0f);
  for (size_t k = 0; k < gm.weights.size(); ++k) mesh.defaultWeights[k] = float(gm.weights[k]);
  const size_t n = mesh.vertices.size();
  mesh.morphTargets.resize(targets);
  std::set<std::string> warned;
  for (size_t t = 0; t < targets; ++t) {
    const std::string at = where + "[" + std::to_string(t) + "].";
    for (const auto& [name, index] : prim.targets[t]) {
      const bool isPosition = name == "POSITION";
      if (!isPosition && name != "NORMAL") {
        if (primitiveIndex == 0 && warned.insert(name).second)
          ctx.warn(at + name + ": morph target " + name + " deltas are not supported, ignored");
        continue;
      }
      RTR_TRY(ctx.chargeVertices(n, at + name));
      auto deltas =
          isPosition ? readPerVertex(ctx, index, at + name, n, {TINYGLTF_TYPE_VEC3},
                                     {{kFloat, N::Forbidden}, {kByte, N::Either}, {kShort, N::Either}})
                     : readPerVertex(ctx, index, at + name, n, {TINYGLTF_TYPE_VEC3},
                                     {{kFloat, N::Forbidden}, {kByte, N::Required}, {kShort, N::Required}});
      RTR_TRY(deltas);
      RTR_TRY(checkFinite(ctx, *deltas, at + name));
      (isPosition ? mesh.morphTargets[t].position : mesh.morphTargets[t].normal) = toVec3(*deltas);
    }
  }
  return {};
}

void extendBlendData(Mesh& mesh, size_t originalCount, const std::vector<uint32_t>& copiedFrom) {
  auto extend = [&](auto& values) {
    if (values.size() != originalCount) return; // empty: nothing to copy
    for (uint32_t from : copiedFrom) values.push_back(values[from]);
  };
  extend(mesh.joints);
  extend(mesh.weights);
  for (MorphTarget& t : mesh.morphTargets) {
    extend(t.position);
    extend(t.normal);
  }
}

Result<void> checkJointIndices(Context& ctx, Mesh& mesh, size_t jointCount, const std::string& meshWhere,
                               const std::string& nodeWhere) {
  for (size_t v = 0; v < mesh.joints.size(); ++v)
    for (int k = 0; k < 4; ++k) {
      if (mesh.joints[v][k] < jointCount) continue;
      if (mesh.weights[v][k] == 0.0f) {
        mesh.joints[v][k] = 0;
        continue;
      }
      return ctx.error(meshWhere + ".attributes.JOINTS_0",
                       "joint " + std::to_string(mesh.joints[v][k]) + " of vertex " + std::to_string(v) +
                           " is out of range (the skin of " + nodeWhere + " has " +
                           std::to_string(jointCount) + " joints)");
    }
  return {};
}

} // namespace rtr::scene::gltf
