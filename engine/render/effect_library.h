#pragma once
// Effects by name or path, loaded once: the built-ins ("lit", "lit-flat") from the text and SPIR-V
// embedded at build time, effect files from disk with their GLSL compiled at run time by glslang.
// Shaders of effect files may #include "lib/shading.glsl" and "lib/interface.glsl" (served from the
// embedded copies), so custom effects use the engine's interface and shading formulas.
#include "core/result.h"
#include "scene/effect.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace rtr::render {

struct LoadedEffect {
  scene::Effect effect;
  std::vector<uint32_t> vertex, geometry, fragment; // SPIR-V words (geometry empty when absent)
};

class EffectLibrary {
public:
  Result<const LoadedEffect*> get(const std::string& nameOrPath);
  // Drops every loaded effect (get() loads again; built-ins cost only their embedded parse).
  void clear() { effects_.clear(); }

private:
  std::map<std::string, std::unique_ptr<LoadedEffect>> effects_;
};

} // namespace rtr::render
