#pragma once
// The texture units of a draw (note §6), decided once for both backends: for each binding of set 1
// (gfx/shader_interface.h) which scene texture it holds and with which sampler, the TextureBlock (texture
// matrices, projector, base colour size), and the variant bits. Each backend turns a TextureSet into its
// own objects (a descriptor set; the reference sampler's bindings).
#include "core/result.h"
#include "gfx/shader_interface.h"
#include "scene/scene.h"

#include <array>

namespace rtr::render {

inline constexpr int kTextureBindings = int(gfx::kTextureSlotCount) + 1; // five 2D slots, one cube

struct TextureSet {
  std::array<int, kTextureBindings> texture; // index into Scene::textures; -1: the backend's white texture
  std::array<gfx::SamplerDesc, kTextureBindings> sampler{};
  gfx::GpuTextureBlock block{};
  int32_t bits = 0;      // ShaderVariant::textures
  int32_t projector = 0; // ShaderVariant::projector
  int32_t filter = 0;    // ShaderVariant::textureFilter
  TextureSet() { texture.fill(-1); }
};

// The texture set of a material. Fails with one line naming the material for a texture index out of
// range, a cube map in a 2D slot, a cube-map projector without a cube map, or an array texture.
Result<TextureSet> textureSetFor(const scene::Scene& scene, const scene::Material& material);

} // namespace rtr::render
