// glTF 2.0 JSON (.gltf) through scene::loadScene, as `rtr render model.gltf` loads it: tinygltf's parse,
// rtr's preflight checks, then the import of meshes, materials, textures (data: URIs decoded by OpenImageIO),
// skins, morph targets, cameras, lights and animations. The input is model.gltf in the harness's temp dir.
#include "fuzz_support.h"
#include "scene/load.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = rtr::fuzz::writeInput("model.gltf", data, size);
  rtr::fuzz::checkResult(rtr::scene::loadScene(path), "loadScene(model.gltf)");
  return 0;
}
