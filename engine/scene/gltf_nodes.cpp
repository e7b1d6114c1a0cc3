// glTF node hierarchy -> Scene::nodes (see gltf_nodes.h).
#include "scene/gltf_nodes.h"

#include <cmath>
#include <cstdint>
#include <glm/gtc/quaternion.hpp>

namespace rtr::scene::gltf {
namespace {

enum class Mark : uint8_t { Unvisited, OnPath, Done };

bool allFinite(const std::vector<double>& values) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

Result<void> checkSize(const Context& ctx, const std::vector<double>& values, size_t expected,
                       const std::string& where) {
  if (!values.empty() && values.size() != expected)
    return ctx.error(where, "expected " + std::to_string(expected) + " numbers, got " +
                                std::to_string(values.size()));
  if (!allFinite(values)) return ctx.error(where, "numbers must be finite");
  return {};
}

std::vector<float> toFloats(const std::vector<double>& values) {
  return std::vector<float>(values.begin(), values.end());
}

Result<Node> localTransform(const Context& ctx, size_t index) {
  const tinygltf::Node& n = ctx.model.nodes[index];
  const std::string where = jsonPath("nodes", index);
  Node out;
  out.name = n.name.empty() ? "node" + std::to_string(index) : n.name;
  RTR_TRY(checkSize(ctx, n.weights, n.weights.size(), where + ".weights")); // finite; the count is checked
  out.weights = toFloats(n.weights);                                        // against the mesh later
  RTR_TRY(checkSize(ctx, n.matrix, 16, where + ".matrix"));
  if (n.matrix.size() == 16) {
    glm::mat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = float(n.matrix[size_t(c * 4 + r)]); // column-major, as GLM
    out.matrix = m;
    return out;
  }
  RTR_TRY(checkSize(ctx, n.translation, 3, where + ".translation"));
  RTR_TRY(checkSize(ctx, n.rotation, 4, where + ".rotation"));
  RTR_TRY(checkSize(ctx, n.scale, 3, where + ".scale"));
  if (!n.translation.empty())
    out.translation = glm::vec3(float(n.translation[0]), float(n.translation[1]), float(n.translation[2]));
  if (!n.rotation.empty()) {
    // glTF stores (x, y, z, w); glm::quat's constructor takes (w, x, y, z).
    glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    const double len = glm::length(q);
    if (!(len > 1e-6)) return ctx.error(where + ".rotation", "quaternion has zero length");
    out.rotation = glm::quat(q / len);
  }
  if (!n.scale.empty()) out.scale = glm::vec3(float(n.scale[0]), float(n.scale[1]), float(n.scale[2]));
  return out;
}

struct Walk {
  Context& ctx;
  std::vector<Mark> marks;
  NodeTree out;
  struct Frame {
    int node;    // glTF index
    int placed;  // index in out.nodes
    size_t next; // next child to visit
  };
  std::vector<Frame> stack;

  // `where` names the reference to `node` (a scene root or a children entry).
  Result<void> enter(int node, int parent, const std::string& where) {
    if (node < 0 || size_t(node) >= ctx.model.nodes.size())
      return ctx.error(where, "node " + std::to_string(node) + " does not exist (the file has " +
                                  std::to_string(ctx.model.nodes.size()) + ")");
    if (marks[size_t(node)] == Mark::OnPath)
      return ctx.error(where, "node " + std::to_string(node) +
                                  " is its own ancestor (a cycle in the node hierarchy)");
    if (marks[size_t(node)] == Mark::Done)
      return ctx.error(where,
                       "node " + std::to_string(node) + " is reached twice (glTF nodes must form trees)");
    auto local = localTransform(ctx, size_t(node));
    RTR_TRY(local);
    marks[size_t(node)] = Mark::OnPath;
    local->parent = parent;
    const int placed = int(out.nodes.size());
    out.nodes.push_back(std::move(*local));
    out.gltfIndex.push_back(node);
    out.sceneIndex[size_t(node)] = placed;
    stack.push_back({node, placed, 0});
    return {};
  }

  Result<void> tree(int root, const std::string& where) {
    RTR_TRY(enter(root, -1, where));
    while (!stack.empty()) {
      Frame& top = stack.back();
      const std::vector<int>& children = ctx.model.nodes[size_t(top.node)].children;
      if (top.next == children.size()) {
        marks[size_t(top.node)] = Mark::Done;
        stack.pop_back();
        continue;
      }
      const size_t k = top.next++;
      const int parent = top.placed; // `top` dangles once enter() pushes
      const std::string childWhere =
          jsonPath("nodes", size_t(top.node)) + ".children[" + std::to_string(k) + "]";
      RTR_TRY(enter(children[k], parent, childWhere));
    }
    return {};
  }
};

// Roots of the scene to show, each with the JSON path that lists it.
Result<std::vector<std::pair<int, std::string>>> sceneRoots(Context& ctx) {
  const tinygltf::Model& m = ctx.model;
  std::vector<std::pair<int, std::string>> roots;
  if (m.scenes.empty()) {
    std::vector<bool> isChild(m.nodes.size(), false);
    for (const tinygltf::Node& n : m.nodes)
      for (int c : n.children)
        if (c >= 0 && size_t(c) < m.nodes.size()) isChild[size_t(c)] = true;
    for (size_t i = 0; i < m.nodes.size(); ++i)
      if (!isChild[i]) roots.emplace_back(int(i), jsonPath("nodes", i));
    if (!m.nodes.empty()) ctx.warn("no scenes defined: showing all root nodes");
    return roots;
  }
  if (m.defaultScene >= 0 && size_t(m.defaultScene) >= m.scenes.size())
    return ctx.error("$.scene", "scene " + std::to_string(m.defaultScene) + " does not exist (the file has " +
                                    std::to_string(m.scenes.size()) + ")");
  const size_t s = m.defaultScene >= 0 ? size_t(m.defaultScene) : 0;
  for (size_t k = 0; k < m.scenes[s].nodes.size(); ++k)
    roots.emplace_back(m.scenes[s].nodes[k], jsonPath("scenes", s) + ".nodes[" + std::to_string(k) + "]");
  return roots;
}

} // namespace

Result<NodeTree> buildNodeTree(Context& ctx) {
  auto roots = sceneRoots(ctx);
  RTR_TRY(roots);
  Walk walk{ctx, std::vector<Mark>(ctx.model.nodes.size(), Mark::Unvisited), {}, {}};
  walk.out.sceneIndex.assign(ctx.model.nodes.size(), -1);
  for (const auto& [root, where] : *roots) RTR_TRY(walk.tree(root, where));
  return std::move(walk.out);
}

} // namespace rtr::scene::gltf
