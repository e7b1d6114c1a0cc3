// glTF skins -> Scene::skins (see gltf_skin.h).
#include "scene/gltf_skin.h"

#include "scene/gltf_accessor.h"

#include <cmath>

namespace rtr::scene::gltf {
namespace {

Result<std::vector<glm::mat4>> inverseBindMatrices(Context& ctx, const tinygltf::Skin& s, size_t jointCount,
                                                   const std::string& where) {
  if (s.inverseBindMatrices < 0) return std::vector<glm::mat4>(jointCount, glm::mat4(1.0f));
  auto count = accessorCount(ctx, s.inverseBindMatrices, where);
  RTR_TRY(count);
  if (*count < jointCount)
    return ctx.error(where, "accessor " + std::to_string(s.inverseBindMatrices) + " has " +
                                std::to_string(*count) + " matrices but the skin has " +
                                std::to_string(jointCount) + " joints");
  RTR_TRY(ctx.chargeAnimationFloats(*count * 16, where));
  auto values = readFloats(ctx, s.inverseBindMatrices, where, {TINYGLTF_TYPE_MAT4},
                           {{TINYGLTF_COMPONENT_TYPE_FLOAT, NormalizedRule::Forbidden}});
  RTR_TRY(values);
  std::vector<glm::mat4> out(jointCount);
  for (size_t j = 0; j < jointCount; ++j)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) {
        const float v = values->values[j * 16 + size_t(c * 4 + r)]; // column-major, as GLM
        if (!std::isfinite(v)) return ctx.error(where, "matrix " + std::to_string(j) + " is not finite");
        out[j][c][r] = v;
      }
  return out;
}

} // namespace

Result<SkinTable> convertSkins(Context& ctx, const NodeTree& tree) {
  SkinTable table;
  const size_t nodeCount = ctx.model.nodes.size();
  for (size_t i = 0; i < ctx.model.skins.size(); ++i) {
    const tinygltf::Skin& s = ctx.model.skins[i];
    const std::string where = jsonPath("skins", i);
    Skin skin;
    skin.name = s.name.empty() ? "skin" + std::to_string(i) : s.name;
    std::string unusable;
    if (s.joints.empty()) return ctx.error(where + ".joints", "must list at least one joint node");
    std::vector<bool> seen(nodeCount, false);
    for (size_t j = 0; j < s.joints.size(); ++j) {
      const int node = s.joints[j];
      const std::string at = where + ".joints[" + std::to_string(j) + "]";
      if (node < 0 || size_t(node) >= nodeCount)
        return ctx.error(at, "node " + std::to_string(node) + " does not exist (the file has " +
                                 std::to_string(nodeCount) + ")");
      if (seen[size_t(node)]) return ctx.error(at, "node " + std::to_string(node) + " is listed twice");
      seen[size_t(node)] = true;
      const int placed = tree.sceneIndex[size_t(node)];
      if (placed < 0 && unusable.empty())
        unusable = at + ": joint node " + std::to_string(node) + " is not in the shown scene";
      skin.joints.push_back(placed);
    }
    auto ibm = inverseBindMatrices(ctx, s, s.joints.size(), where + ".inverseBindMatrices");
    RTR_TRY(ibm);
    skin.inverseBind = std::move(*ibm);
    if (!unusable.empty()) skin.joints.clear(), skin.inverseBind.clear();
    table.skins.push_back(std::move(skin));
    table.unusable.push_back(std::move(unusable));
  }
  return table;
}

} // namespace rtr::scene::gltf
