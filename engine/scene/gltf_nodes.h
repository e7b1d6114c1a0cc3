#pragma once
// Internal to the glTF importer: the node hierarchy of the scene to show, as Scene::nodes.
//
// Scene: `scene` if set, else scenes[0]; a file with no scenes shows every root node (a node nobody lists
// as a child). Local transform: `matrix` (column-major) or translation, rotation (a unit quaternion x, y,
// z, w; normalized here, in double) and scale, composed T·R·S by poseAt(). Nodes must form disjoint trees
// (glTF 2.0 §3.5.3): a node that is its own ancestor (a cycle) or has two parents is an error. The walk is
// iterative, so a deep hierarchy cannot exhaust the stack. Nodes outside the shown scene are left out.
#include "scene/gltf_context.h"
#include "scene/scene.h"

#include <glm/mat4x4.hpp>
#include <vector>

namespace rtr::scene::gltf {

struct NodeTree {
  // Depth-first: scene roots in their listed order, children in theirs, so a parent precedes its children.
  std::vector<Node> nodes;
  std::vector<int> gltfIndex;  // per entry of `nodes`: its glTF node index
  std::vector<int> sceneIndex; // per glTF node: its index in `nodes`, -1 when not in the shown scene
};

Result<NodeTree> buildNodeTree(Context& ctx);

// A glTF node (by its glTF index) and its world transform, for cameras and lights.
struct PlacedNode {
  int node = -1;
  glm::mat4 world{1.0f};
};

} // namespace rtr::scene::gltf
