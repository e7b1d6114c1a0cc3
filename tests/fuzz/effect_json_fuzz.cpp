// Effect JSON (docs/effects.md) through scene::loadEffect, as `rtr play --effect` and scene files load it.
// The input is effect.json in the harness's temp dir, beside three valid shader files (e.vert.glsl,
// e.frag.glsl, e.geom.glsl) so that inputs naming them get past the shader-file checks to the rest.
#include "fuzz_support.h"
#include "scene/effect.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  rtr::fuzz::writeInput("e.vert.glsl", "void main() { gl_Position = vec4(0.0); }\n");
  rtr::fuzz::writeInput("e.frag.glsl", "layout(location = 0) out vec4 c;\nvoid main() { c = vec4(1.0); }\n");
  rtr::fuzz::writeInput("e.geom.glsl",
                        "layout(triangles) in;\nlayout(triangle_strip, max_vertices = 3) out;\n"
                        "void main() {}\n");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = rtr::fuzz::writeInput("effect.json", data, size);
  rtr::fuzz::checkResult(rtr::scene::loadEffect(path), "loadEffect(effect.json)");
  return 0;
}
