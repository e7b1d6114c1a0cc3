#include "render/deformation.h"

#include "core/dual_quaternion.h"

#include <algorithm>
#include <string>

namespace rtr::render {
namespace {

std::string meshName(const scene::Mesh& mesh, int index) {
  return "mesh '" + (mesh.name.empty() ? std::to_string(index) : mesh.name) + "'";
}

} // namespace

bool isSkinned(const scene::Scene& scene, const scene::Object& object) {
  if (object.skin < 0 || object.mesh < 0 || object.mesh >= int(scene.meshes.size())) return false;
  const scene::Mesh& mesh = scene.meshes[size_t(object.mesh)];
  return !mesh.joints.empty() && !mesh.weights.empty();
}

Result<uint32_t> DeformationPacker::palette(int skin, scene::SkinningMethod method, const scene::Mesh& mesh,
                                            int meshIndex) {
  const scene::Skin& s = scene_.skins[size_t(skin)];
  const std::string skinName = "skin '" + (s.name.empty() ? std::to_string(skin) : s.name) + "'";
  if (mesh.joints.size() != mesh.vertices.size() || mesh.weights.size() != mesh.vertices.size())
    return makeError(meshName(mesh, meshIndex) + " has " + std::to_string(mesh.joints.size()) +
                     " joint and " + std::to_string(mesh.weights.size()) + " weight records for " +
                     std::to_string(mesh.vertices.size()) + " vertices");
  if (!checked_.count({meshIndex, skin})) {
    uint32_t maxJoint = 0;
    for (const glm::u16vec4& j : mesh.joints)
      maxJoint = std::max({maxJoint, uint32_t(j.x), uint32_t(j.y), uint32_t(j.z), uint32_t(j.w)});
    if (maxJoint >= s.jointMatrices.size())
      return makeError(meshName(mesh, meshIndex) + " uses joint " + std::to_string(maxJoint) + " but " +
                       skinName + " has " + std::to_string(s.jointMatrices.size()) + " joint matrices");
    checked_.insert({meshIndex, skin});
  }
  const std::pair<int, int> key{skin, int(method)};
  if (auto it = palettes_.find(key); it != palettes_.end()) return it->second;
  const uint32_t first = uint32_t(skinning_.size());
  for (const glm::mat4& m : s.jointMatrices) {
    if (method == scene::SkinningMethod::DualQuaternion) {
      const DualQuat d = dualQuatFromMatrix(m); // rigid part only (see the header)
      skinning_.emplace_back(d.real.x, d.real.y, d.real.z, d.real.w);
      skinning_.emplace_back(d.dual.x, d.dual.y, d.dual.z, d.dual.w);
    } else {
      for (int r = 0; r < 3; ++r)
        skinning_.emplace_back(m[0][r], m[1][r], m[2][r], m[3][r]); // rows of the 3x4
    }
  }
  palettes_[key] = first;
  return first;
}

Result<uint32_t> DeformationPacker::deltas(const scene::Mesh& mesh, int meshIndex) {
  if (auto it = deltas_.find(meshIndex); it != deltas_.end()) return it->second;
  const size_t n = mesh.vertices.size();
  for (size_t k = 0; k < mesh.morphTargets.size(); ++k) {
    const scene::MorphTarget& t = mesh.morphTargets[k];
    if ((!t.position.empty() && t.position.size() != n) || (!t.normal.empty() && t.normal.size() != n))
      return makeError(meshName(mesh, meshIndex) + ": morph target " + std::to_string(k) + " has " +
                       std::to_string(t.position.size()) + " position and " +
                       std::to_string(t.normal.size()) + " normal deltas for " + std::to_string(n) +
                       " vertices");
  }
  const uint32_t first = uint32_t(morphDeltas_.size());
  for (const scene::MorphTarget& t : mesh.morphTargets)
    for (size_t v = 0; v < n; ++v) {
      morphDeltas_.emplace_back(t.position.empty() ? glm::vec3(0.0f) : t.position[v], 0.0f);
      morphDeltas_.emplace_back(t.normal.empty() ? glm::vec3(0.0f) : t.normal[v], 0.0f);
    }
  deltas_[meshIndex] = first;
  return first;
}

Result<ObjectDeformation> DeformationPacker::add(const scene::Object& object) {
  ObjectDeformation out;
  const scene::Mesh& mesh = scene_.meshes[size_t(object.mesh)];
  if (isSkinned(scene_, object)) {
    if (object.skin >= int(scene_.skins.size()))
      return makeError("object '" + object.name + "' names skin " + std::to_string(object.skin) +
                       ", which does not exist");
    auto first = palette(object.skin, object.skinning, mesh, object.mesh);
    if (!first) return first.error().prefixed("object '" + object.name + "': ");
    out.skinning = object.skinning == scene::SkinningMethod::DualQuaternion ? 2 : 1;
    out.draw.x = *first;
    out.restToWorld = &scene_.skins[size_t(object.skin)].jointMatrices[0];
  }
  if (!mesh.morphTargets.empty()) {
    auto first = deltas(mesh, object.mesh);
    if (!first) return first.error().prefixed("object '" + object.name + "': ");
    out.morphTargets = int32_t(mesh.morphTargets.size());
    out.draw.y = uint32_t(morphWeights_.size());
    out.draw.z = *first;
    out.draw.w = uint32_t(mesh.vertices.size());
    for (size_t k = 0; k < mesh.morphTargets.size(); ++k) {
      const float fallback = k < mesh.defaultWeights.size() ? mesh.defaultWeights[k] : 0.0f;
      morphWeights_.push_back(k < object.morphWeights.size() ? object.morphWeights[k] : fallback);
    }
  }
  return out;
}

void DeformationPacker::finish(std::vector<glm::vec4>& skinning, std::vector<glm::vec4>& morphDeltas,
                               std::vector<float>& morphWeights) {
  if (skinning_.empty()) skinning_.emplace_back(0.0f);
  if (morphDeltas_.empty()) morphDeltas_.emplace_back(0.0f);
  if (morphWeights_.empty()) morphWeights_.push_back(0.0f);
  skinning = std::move(skinning_);
  morphDeltas = std::move(morphDeltas_);
  morphWeights = std::move(morphWeights_);
}

} // namespace rtr::render
