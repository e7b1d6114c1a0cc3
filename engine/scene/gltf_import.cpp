// glTF 2.0 (.gltf with external or data: buffers, .glb) -> Scene. docs/gltf.md describes what is mapped
// and how; the steps live in gltf_load (file -> tinygltf model), gltf_material, gltf_mesh, gltf_nodes and
// gltf_cameras_lights. This file puts them together:
//   every accessor checked against its buffer view first, used or not;
//   materials in file order, then a default material if some primitive has none;
//   meshes: each primitive of each glTF mesh, in file order (a mesh used by several nodes is stored once);
//   objects: one per (node, primitive) of the shown scene, depth-first, with the node's world transform;
//   cameras and directional lights: in node index order, placed by their node's world transform.
// No lights in the file: Scene::lights stays empty and the renderer adds its default light. The ambient
// term and clear colour keep their defaults (glTF has neither).
#include "scene/gltf_accessor.h"
#include "scene/gltf_cameras_lights.h"
#include "scene/gltf_context.h"
#include "scene/gltf_load.h"
#include "scene/gltf_material.h"
#include "scene/gltf_mesh.h"
#include "scene/gltf_nodes.h"
#include "scene/load.h"

#include <algorithm>
#include <new>

namespace rtr::scene {
namespace {

using namespace gltf;

constexpr const char* kSupportedExtensions[] = {"KHR_materials_unlit", "KHR_lights_punctual",
                                                "KHR_mesh_quantization", "KHR_materials_emissive_strength"};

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

void warnIgnoredFeatures(Context& ctx) {
  if (!ctx.model.skins.empty()) ctx.warn("skins ignored (skinned meshes are shown unskinned)");
  if (!ctx.model.animations.empty())
    ctx.warn(std::to_string(ctx.model.animations.size()) +
             " animation(s) ignored (the static pose is shown)");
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

  Result<void> add(const PlacedNode& placed) {
    const tinygltf::Node& node = ctx.model.nodes[size_t(placed.node)];
    if (node.mesh < 0) return {};
    const std::string where = jsonPath("nodes", size_t(placed.node));
    if (size_t(node.mesh) >= ctx.model.meshes.size())
      return ctx.error(where + ".mesh", "mesh " + std::to_string(node.mesh) +
                                            " does not exist (the file has " +
                                            std::to_string(ctx.model.meshes.size()) + ")");
    const auto& primitives = ctx.model.meshes[size_t(node.mesh)].primitives;
    RTR_TRY(ctx.chargeObjects(primitives.size(), where));
    for (size_t p = 0; p < primitives.size(); ++p) {
      auto mat = material(primitives[p].material, jsonPath("meshes", size_t(node.mesh)) + ".primitives[" +
                                                      std::to_string(p) + "].material");
      RTR_TRY(mat);
      Object object;
      object.name = node.name.empty() ? std::string("node") + std::to_string(placed.node) : node.name;
      if (primitives.size() > 1) (object.name += '#') += std::to_string(p);
      object.mesh = firstMesh[size_t(node.mesh)] + int(p);
      object.material = *mat;
      object.transforms = {placed.world};
      scene.objects.push_back(std::move(object));
    }
    return {};
  }
};

Result<Scene> convert(Context& ctx, const std::filesystem::path& path) {
  RTR_TRY(checkRequiredExtensions(ctx));
  RTR_TRY(checkAllAccessors(ctx));
  Scene scene;
  scene.source = path;
  for (size_t i = 0; i < ctx.model.materials.size(); ++i) scene.materials.push_back(convertMaterial(ctx, i));
  auto firstMesh = convertMeshes(ctx, scene);
  RTR_TRY(firstMesh);
  auto placed = placeNodes(ctx);
  RTR_TRY(placed);
  ObjectBuilder objects{ctx, scene, *firstMesh};
  for (const PlacedNode& p : *placed) RTR_TRY(objects.add(p));
  std::vector<PlacedNode> byIndex = *placed;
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
  warnIgnoredFeatures(ctx);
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
