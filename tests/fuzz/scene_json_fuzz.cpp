// Scene JSON (docs/scene-format.md) through scene::loadScene, as `rtr render` and `rtr view` load it. The
// input is written as scene.json in the harness's temp dir, so relative paths inside it (meshes, effects,
// textures) resolve there and usually name missing files, which must also give one clean line.
#include "fuzz_support.h"
#include "scene/load.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = rtr::fuzz::writeInput("scene.json", data, size);
  rtr::fuzz::checkResult(rtr::scene::loadScene(path), "loadScene(scene.json)");
  return 0;
}
