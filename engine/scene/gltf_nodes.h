#pragma once
// Internal to the glTF importer: the node hierarchy of the scene to show, flattened to world transforms.
//
// Scene: `scene` if set, else scenes[0]; a file with no scenes shows every root node (a node nobody lists
// as a child). Local transform: `matrix` (column-major) or T·R·S (rotation a unit quaternion x, y, z, w;
// normalized here). World = parent world · local (note §2.3.1's model transform, composed down the tree).
// Nodes must form disjoint trees (glTF 2.0 §3.5.3): a node that is its own ancestor (a cycle) or has two
// parents is an error. The walk is iterative, so a deep hierarchy cannot exhaust the stack.
#include "scene/gltf_context.h"

#include <glm/mat4x4.hpp>
#include <vector>

namespace rtr::scene::gltf {

struct PlacedNode {
  int node = -1;
  glm::mat4 world{1.0f};
};

// In depth-first order: scene roots in their listed order, children in theirs, parent before child.
Result<std::vector<PlacedNode>> placeNodes(Context& ctx);

} // namespace rtr::scene::gltf
