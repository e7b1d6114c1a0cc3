#pragma once
// Internal to the glTF importer: glTF textures, images and samplers -> Scene::textures and the
// TextureSlots of materials (note §6; docs/gltf.md "Textures").
//
// Images: PNG or JPEG from a data: URI, a buffer view (.glb or not) or an external file (any format
// OpenImageIO reads, recognised by content), decoded by core/texture_image's loadTextureFromMemory.
// One scene texture per (image, colour space) pair, made on first use, so an image used both as sRGB
// colour (base colour, emissive) and as linear data (occlusion, normal) becomes two textures with the
// same bytes and different formats (R8G8B8A8_SRGB / _UNORM). Every texture gets its CPU mip chain
// (box filter, in linear light; MipSource::Image), so both backends sample the same bytes at every level.
// Samplers: magFilter 9728 NEAREST / 9729 LINEAR; minFilter NEAREST / LINEAR (no mipmaps: mipmapMode
// nearest and maxLod 0.25, the Vulkan spec's way to sample level 0 only) and the four *_MIPMAP_* modes;
// wrapS / wrapT 33071 CLAMP_TO_EDGE, 33648 MIRRORED_REPEAT, 10497 REPEAT -> address U / V; absent:
// linear, linear-mipmap-linear, repeat (glTF's defaults; the texture has no sampler: the same).
// KHR_texture_transform: offset, rotation, scale -> TextureSlot::transform = T · R · S, with
//   T = [1 0 ox; 0 1 oy; 0 0 1], R = [cos r  sin r  0; −sin r  cos r  0; 0 0 1], S = diag(sx, sy, 1)
// (rows as printed in the extension's README; so u' = cos r·u + sin r·v, v' = −sin r·u + cos r·v, which is
// what the README's worked example, the Khronos sample viewer and TextureTransformTest expect), and its
// texCoord overrides the textureInfo's.
// texCoord: 0 or 1 (TEXCOORD_0 / TEXCOORD_1); a larger set is not supported: a warning, and set 0 is used.
// Limits: an image may be at most kMaxTextureDimension texels on a side, and the decoded level-0 texels of
// all textures together at most kMaxTextureTexels (both errors naming the image).
#include "scene/gltf_context.h"
#include "scene/scene.h"

#include <map>
#include <string>
#include <utility>

namespace rtr::scene::gltf {

inline constexpr int kMaxTextureDimension = 16384;
inline constexpr size_t kMaxTextureTexels = size_t(1) << 28; // 1 GiB of RGBA8, summed over all textures

// A glTF textureInfo (or normal / occlusion textureInfo) as the three kinds share it.
struct TextureRef {
  int index = -1;
  int texCoord = 0;
  const tinygltf::ExtensionMap* extensions = nullptr;
};

class TextureTable {
public:
  TextureTable(Context& ctx, std::vector<Texture>& textures) : ctx_(ctx), textures_(textures) {}

  // The slot for `ref` read as `colorSpace` (its texture decoded on first use). `where` is the JSON path of
  // the textureInfo, e.g. "$.materials[0].pbrMetallicRoughness.baseColorTexture".
  Result<TextureSlot> slot(const TextureRef& ref, ColorSpace colorSpace, const std::string& where);

private:
  Result<int> sceneTexture(int image, ColorSpace colorSpace);
  Result<TextureImage> decode(int image, ColorSpace colorSpace);

  Context& ctx_;
  std::vector<Texture>& textures_;
  std::map<std::pair<int, ColorSpace>, int> made_; // (glTF image, colour space) -> Scene::textures index
  size_t texels_ = 0;
};

// The SamplerDesc of glTF sampler `index` (-1: the defaults), checked.
Result<gfx::SamplerDesc> convertSampler(const Context& ctx, int index, const std::string& where);

// The KHR_texture_transform matrix T · R · S (see above).
glm::mat3 textureTransform(glm::vec2 offset, float rotation, glm::vec2 scale);

} // namespace rtr::scene::gltf
