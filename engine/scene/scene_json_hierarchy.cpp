// "parent" in scene files: objects placed relative to other objects (note §4.1.3 concatenation; the
// glTF node model). An entry gets a Scene::Node when it takes part in a hierarchy or moves: it names a
// parent, is named as one, has an "animation" or a "skin", or is a glTF file with nodes. Other objects keep
// fixed transforms and no node, as before (instanced objects must: their copies are fixed).
// Nodes are emitted parents first (poseAt() relies on it); the walks are iterative, so a long parent chain
// cannot exhaust the stack.
#include "scene/scene_json_parts.h"

namespace rtr::scene::detail {

using Entry = SceneBuild::Entry;

namespace {

bool resolveParents(SceneBuild& build) {
  std::vector<Entry>& entries = build.entries;
  std::map<std::string, std::vector<int>> byName;
  std::vector<std::string> names; // in file order, for suggestions
  for (size_t i = 0; i < entries.size(); ++i) {
    auto& list = byName[entries[i].name];
    if (list.empty()) names.push_back(entries[i].name);
    list.push_back(int(i));
  }
  for (size_t i = 0; i < entries.size(); ++i) {
    Entry& e = entries[i];
    if (!e.parent) continue;
    auto it = byName.find(e.parentName);
    if (it == byName.end()) return e.parent->fail(json::unknownNameMessage("object", e.parentName, names));
    if (it->second.size() > 1)
      return e.parent->fail(std::to_string(it->second.size()) + " objects are named '" + e.parentName +
                            "'; a parent's name must be unique");
    const int j = it->second[0];
    if (j == int(i)) return e.parent->fail("an object cannot be its own parent");
    if (entries[size_t(j)].instanced)
      return e.parent->fail("'" + e.parentName +
                            "' has \"instances\" and cannot be a parent (its copies have fixed transforms)");
    e.parentEntry = j;
  }
  // A cycle: walking up from i comes back to i. Taking i in file order reports each cycle at its first
  // member; walks are bounded by the entry count (a walk into a cycle elsewhere stops there).
  for (size_t i = 0; i < entries.size(); ++i) {
    int k = entries[i].parentEntry;
    for (size_t steps = 0; k >= 0 && k != int(i) && steps < entries.size(); ++steps)
      k = entries[size_t(k)].parentEntry;
    if (k != int(i)) continue;
    std::string chain = entries[i].name;
    for (k = entries[i].parentEntry; k != int(i); k = entries[size_t(k)].parentEntry)
      chain += " -> " + entries[size_t(k)].name;
    return entries[i].parent->fail("parent cycle: " + chain + " -> " + entries[i].name);
  }
  return true;
}

Node nodeOf(const Entry& e, int parentNode) {
  Node n;
  n.name = e.name;
  n.parent = parentNode;
  if (e.local.matrix) {
    n.matrix = e.local.matrix;
  } else {
    n.translation = e.local.translation;
    n.rotation = e.local.rotation;
    n.scale = e.local.scale;
  }
  return n;
}

// Creates the node of every entry that needs one, each after its parent's.
bool emitNodes(SceneBuild& build) {
  std::vector<Entry>& entries = build.entries;
  std::vector<char> isParent(entries.size(), 0);
  for (const Entry& e : entries)
    if (e.parentEntry >= 0) isParent[size_t(e.parentEntry)] = 1;
  for (size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    if (e.group && !isParent[i])
      return e.self->fail("missing required key 'mesh' (an entry without a mesh is a group, which must be "
                          "some object's \"parent\")");
  }
  for (size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    const bool needs =
        e.parentEntry >= 0 || isParent[i] || e.animation || e.skin || (e.gltf && !e.gltf->nodes.empty());
    if (!needs || e.node >= 0) continue;
    std::vector<int> chain; // i and its ancestors without a node yet, child first
    for (int k = int(i); k >= 0 && entries[size_t(k)].node < 0; k = entries[size_t(k)].parentEntry)
      chain.push_back(k);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      Entry& c = entries[size_t(*it)];
      const int parentNode = c.parentEntry >= 0 ? entries[size_t(c.parentEntry)].node : -1;
      c.node = int(build.scene.nodes.size());
      build.scene.nodes.push_back(nodeOf(c, parentNode));
    }
  }
  return true;
}

// A glTF entry with a node: the file's nodes, skins and animations are copied under it (a copy per entry:
// each has its own placement), and its objects are attached to their copied nodes. An object the file left
// without a node gets a fixed child node holding its transform.
bool attachGltf(SceneBuild& build, Entry& e) {
  Scene& scene = build.scene;
  const SceneBuild::Imported& g = *e.gltf;
  const int nodeBase = int(scene.nodes.size()), skinBase = int(scene.skins.size());
  for (Node n : g.nodes) {
    n.parent = n.parent < 0 ? e.node : n.parent + nodeBase;
    scene.nodes.push_back(std::move(n));
  }
  for (Skin s : g.skins) {
    for (int& j : s.joints) j += nodeBase;
    scene.skins.push_back(std::move(s));
  }
  for (Animation a : g.animations) {
    for (AnimationChannel& c : a.channels) c.node += nodeBase;
    a.name = e.name + "/" + a.name;
    scene.animations.push_back(std::move(a));
  }
  for (size_t i = 0; i < e.objects.size(); ++i) {
    Object& o = scene.objects[size_t(e.objects[i])];
    const Object& src = g.objects[size_t(e.gltfObjects[i])];
    if (src.skin >= 0) o.skin = src.skin + skinBase;
    if (src.node >= 0) {
      o.node = src.node + nodeBase;
      continue;
    }
    if (src.transforms.size() != 1)
      return e.self->fail("glTF object '" + src.name + "' is drawn " + std::to_string(src.transforms.size()) +
                          " times and cannot be placed under a node");
    Node n;
    n.name = o.name;
    n.parent = e.node;
    n.matrix = src.transforms[0];
    o.node = int(scene.nodes.size());
    scene.nodes.push_back(std::move(n));
  }
  return true;
}

} // namespace

bool buildHierarchy(SceneBuild& build) {
  if (!resolveParents(build) || !emitNodes(build)) return false;
  Scene& scene = build.scene;
  for (Entry& e : build.entries) {
    if (e.node < 0) continue;
    if (e.gltf) {
      if (!attachGltf(build, e)) return false;
      continue;
    }
    for (int i : e.objects) {
      Object& o = scene.objects[size_t(i)];
      o.node = e.node;
      scene.nodes[size_t(e.node)].weights = o.morphWeights;
    }
  }
  for (Entry& e : build.entries) {
    int morphTargets = 0;
    if (!e.gltf && e.objects.size() == 1)
      morphTargets = int(scene.meshes[size_t(scene.objects[size_t(e.objects[0])].mesh)].morphTargets.size());
    if (e.animation && !readAnimation(*e.animation, build, e.node, e.name, morphTargets)) return false;
    if (e.skin && !readSkin(*e.skin, build, e)) return false;
  }
  // The pose at t = 0 (every track's first key: key times are >= 0), so a scene renders posed without a
  // poseAt() call of its own.
  if (auto posed = poseAt(scene, 0.0f); !posed)
    return build.entries.empty() ? false : build.entries[0].self->fail(posed.error().message);
  return true;
}

} // namespace rtr::scene::detail
