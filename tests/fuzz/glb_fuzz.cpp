// Binary glTF (.glb) through scene::loadScene, as `rtr render model.glb` loads it: rtr's own container
// checks (header, JSON and BIN chunks), then the same import as the gltf harness. The input is model.glb in
// the harness's temp dir.
#include "fuzz_support.h"
#include "scene/load.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = rtr::fuzz::writeInput("model.glb", data, size);
  rtr::fuzz::checkResult(rtr::scene::loadScene(path), "loadScene(model.glb)");
  return 0;
}
