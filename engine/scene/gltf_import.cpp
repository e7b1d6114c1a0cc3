// glTF 2.0 (.gltf with external or data: buffers, .glb) -> Scene. docs/gltf.md describes what is mapped
// and how; the steps live in gltf_load (file -> tinygltf model), gltf_material, gltf_mesh (+ gltf_blend),
// gltf_nodes, gltf_skin, gltf_animation and gltf_cameras_lights. This file puts them together:
//   every accessor checked against its buffer view first, used or not;
//   materials in file order, then a default material if some primitive has none;
//   meshes: each primitive of each glTF mesh, in file order (a mesh used by several nodes is stored once);
//   nodes: the shown scene's hierarchy, depth-first (Scene::nodes); skins and animations in file order;
//   objects: one per (node, primitive) of the shown scene, depth-first, bound to their node (and skin);
//   then poseAt(scene, 0) fills the objects' transforms, morph weights and the skins' joint matrices;
//   cameras and directional lights: in node index order, placed by their node's world transform at t = 0.
// The pose at t = 0: a node no animation drives keeps its own TRS; an animated property takes its
// sampler's value at t = 0, which is the first key's value when the keys start later (samplers hold their
// first value before their first key), so a static render and `--time 0` show the same thing.
// No lights in the file: Scene::lights stays empty and the renderer adds its default light. The ambient
// term and clear colour keep their defaults (glTF has neither).
#include "scene/gltf_accessor.h"
#include "scene/gltf_animation.h"
#include "scene/gltf_blend.h"
#include "scene/gltf_cameras_lights.h"
#include "scene/gltf_context.h"
#include "scene/gltf_load.h"
#include "scene/gltf_material.h"
#include "scene/gltf_mesh.h"
#include "scene/gltf_nodes.h"
#include "scene/gltf_skin.h"
#include "scene/load.h"

#include <algorithm>
#include <new>

namespace rtr::scene {
namespace {

using namespace gltf;

constexpr const char* kSupportedExtensions[] = {"KHR_materials_unlit", "KHR_lights_punctual",
                                                "KHR_mesh_quantization", "KHR_materials_emissive_strength",
                                                "KHR_texture_transform"};

// glTF 2.0 §3.12: a loader that does not support a required extension must fail.
Result<void> checkRequiredExtensions(const Context& ctx) {
  const auto& required = ctx.model.extensionsRequired;
  for (size_t i = 0; i < required.size(); ++i)
    if (std::find_if(std::begin(kSupportedExtensions), std::end(kSupportedExtensions),
                     [&](const char* e) { return required[i] == e; }) == std::end(kSupportedExtensions))
      return ctx.error("$.extensionsRequired[" + std::to_string(i) + "]",
                       "extension '" + required[i] + "' is required but not supported");
  return {};
}

// Index of each glTF mesh's first primitive in Scene::meshes.
Result<std::vector<int>> convertMeshes(Context& ctx, Scene& scene) {
  std::vector<int> first(ctx.model.meshes.size());
  for (size_t m = 0; m < ctx.model.meshes.size(); ++m) {
    first[m] = int(scene.meshes.size());
    for (size_t p = 0; p < ctx.model.meshes[m].primitives.size(); ++p) {
      auto mesh = convertPrimitive(ctx, m, p);
      RTR_TRY(mesh);
      scene.meshes.push_back(std::move(*mesh));
    }
  }
  return first;
}

struct ObjectBuilder {
  Context& ctx;
  Scene& scene;
  const std::vector<int>& firstMesh;
  const SkinTable& skins;
  int defaultIndex = -1; // the default material, appended on first use

  Result<int> material(int index, const std::string& where) {
    if (index < 0) {
      if (defaultIndex < 0) {
        defaultIndex = int(scene.materials.size());
        scene.materials.push_back(defaultMaterial());
      }
      return defaultIndex;
    }
    if (size_t(index) >= ctx.model.materials.size())
      return ctx.error(where, "material " + std::to_string(index) + " does not exist (the file has " +
                                  std::to_string(ctx.model.materials.size()) + ")");
    return index; // glTF materials come first in Scene::materials, in file order
  }

  // The node's skin index (-1: none), after checking it exists and is usable.
  Result<int> skin(const tinygltf::Node& node, const std::string& where) {
    if (node.skin < 0) return -1;
    if (size_t(node.skin) >= skins.skins.size())
      return ctx.error(where + ".skin", "skin " + std::to_string(node.skin) +
                                            " does not exist (the file has " +
                                            std::to_string(skins.skins.size()) + ")");
    if (!skins.unusable[size_t(node.skin)].empty())
      return ctx.error(where + ".skin", "skin " + std::to_string(node.skin) +
                                            " cannot be used: " + skins.unusable[size_t(node.skin)]);
    return node.skin;
  }

  // The node's weights must match its mesh's morph targets (glTF 2.0 §3.7.2.2).
  Result<void> checkWeights(const tinygltf::Node& node, const std::string& where) {
    if (node.weights.empty()) return {};
    const auto& primitives = ctx.model.meshes[size_t(node.mesh)].primitives;
    const size_t targets = primitives.empty() ? 0 : primitives[0].targets.size();
    if (node.weights.size() != targets)
      return ctx.error(where + ".weights", "has " + std::to_string(node.weights.size()) +
                                               " weights but mesh " + std::to_string(node.mesh) + " has " +
                                               std::to_string(targets) + " morph targets");
    return {};
  }

  // Objects of the glTF node `index`, which is Scene::nodes[placed].
  Result<void> add(int index, int placed) {
    const tinygltf::Node& node = ctx.model.nodes[size_t(index)];
    const std::string where = jsonPath("nodes", size_t(index));
    if (node.mesh < 0) {
      if (!node.weights.empty()) return ctx.error(where + ".weights", "a node without a mesh has no weights");
      if (node.skin >= 0) ctx.warn(where + ".skin: a node without a mesh has nothing to skin, ignored");
      return {};
    }
    if (size_t(node.mesh) >= ctx.model.meshes.size())
      return ctx.error(where + ".mesh", "mesh " + std::to_string(node.mesh) +
                                            " does not exist (the file has " +
                                            std::to_string(ctx.model.meshes.size()) + ")");
    RTR_TRY(checkWeights(node, where));
    auto skinIndex = skin(node, where);
    RTR_TRY(skinIndex);
    const auto& primitives = ctx.model.meshes[size_t(node.mesh)].primitives;
    RTR_TRY(ctx.chargeObjects(primitives.size(), where));
    for (size_t p = 0; p < primitives.size(); ++p) {
      const std::string primWhere =
          jsonPath("meshes", size_t(node.mesh)) + ".primitives[" + std::to_string(p) + "]";
      auto mat = material(primitives[p].material, primWhere + ".material");
      RTR_TRY(mat);
      Object object;
      object.name = node.name.empty() ? std::string("node") + std::to_string(index) : node.name;
      if (primitives.size() > 1) (object.name += '#') += std::to_string(p);
      object.mesh = firstMesh[size_t(node.mesh)] + int(p);
      object.material = *mat;
      object.node = placed;
      object.skin = *skinIndex;
      if (object.skin >= 0) {
        Mesh& mesh = scene.meshes[size_t(object.mesh)];
        if (mesh.joints.empty())
          return ctx.error(primWhere + ".attributes", "JOINTS_0 and WEIGHTS_0 are missing (" + where +
                                                          " binds the mesh to skin " +
                                                          std::to_string(object.skin) + ")");
        RTR_TRY(
            checkJointIndices(ctx, mesh, scene.skins[size_t(object.skin)].joints.size(), primWhere, where));
      }
      scene.objects.push_back(std::move(object));
    }
    return {};
  }
};

// Cameras and lights of the shown nodes, in glTF node index order, at their world transform after poseAt.
Result<void> placeCamerasAndLights(Context& ctx, const NodeTree& tree, Scene& scene) {
  std::vector<PlacedNode> byIndex;
  for (size_t i = 0; i < tree.nodes.size(); ++i) byIndex.push_back({tree.gltfIndex[i], scene.nodes[i].world});
  std::sort(byIndex.begin(), byIndex.end(),
            [](const PlacedNode& a, const PlacedNode& b) { return a.node < b.node; });
  for (const PlacedNode& p : byIndex) {
    if (ctx.model.nodes[size_t(p.node)].camera >= 0) {
      auto camera = convertCamera(ctx, p);
      RTR_TRY(camera);
      scene.cameras.push_back(std::move(*camera));
    }
    RTR_TRY(convertLight(ctx, p, scene.lights));
  }
  return {};
}

Result<Scene> convert(Context& ctx, const std::filesystem::path& path) {
  RTR_TRY(checkRequiredExtensions(ctx));
  RTR_TRY(checkAllAccessors(ctx));
  Scene scene;
  scene.source = path;
  TextureTable textures(ctx, scene.textures);
  for (size_t i = 0; i < ctx.model.materials.size(); ++i) {
    auto material = convertMaterial(ctx, i, textures);
    RTR_TRY(material);
    scene.materials.push_back(std::move(*material));
  }
  auto firstMesh = convertMeshes(ctx, scene);
  RTR_TRY(firstMesh);
  auto tree = buildNodeTree(ctx);
  RTR_TRY(tree);
  scene.nodes = tree->nodes;
  auto skins = convertSkins(ctx, *tree);
  RTR_TRY(skins);
  scene.skins = skins->skins;
  ObjectBuilder objects{ctx, scene, *firstMesh, *skins};
  for (size_t i = 0; i < tree->nodes.size(); ++i) RTR_TRY(objects.add(tree->gltfIndex[i], int(i)));
  auto animations = convertAnimations(ctx, *tree);
  RTR_TRY(animations);
  scene.animations = std::move(*animations);
  if (auto posed = poseAt(scene, 0.0f); !posed.ok()) return ctx.error("$", posed.error().message);
  RTR_TRY(placeCamerasAndLights(ctx, *tree, scene));
  scene.warnings = std::move(ctx.warnings);
  return scene;
}

} // namespace

Result<Scene> importGltf(const std::filesystem::path& path) {
  try {
    auto loaded = loadModel(path);
    RTR_TRY(loaded);
    Context ctx(loaded->model, path.string());
    ctx.warnings = std::move(loaded->warnings);
    return convert(ctx, path);
  } catch (const std::bad_alloc&) {
    return makeError(path.string() + ": out of memory while importing");
  }
}

} // namespace rtr::scene
