#pragma once
// Internal to the glTF importer: skins (glTF 2.0 §3.7.3) -> Scene::skins, in file order.
//
// joints: at least one, each an existing node, no node twice; mapped to Scene::nodes indices. A joint
// outside the shown scene makes the skin unusable: it is kept without joints and `unusable` says why,
// which is an error only if a shown node uses the skin. inverseBindMatrices: a MAT4 FLOAT accessor with at
// least one matrix per joint (the first ones are used), finite; absent: identity matrices (the joints'
// bind pose is then their rest pose in world space). `skeleton` is only a hint and is not used.
#include "scene/gltf_nodes.h"

#include <string>
#include <vector>

namespace rtr::scene::gltf {

struct SkinTable {
  std::vector<Skin> skins;
  std::vector<std::string> unusable; // per skin: empty, or why a node cannot use it
};

Result<SkinTable> convertSkins(Context& ctx, const NodeTree& tree);

} // namespace rtr::scene::gltf
