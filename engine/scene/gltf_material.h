#pragma once
// Internal to the glTF importer: glTF's metallic-roughness materials -> rtr's Blinn-Phong Material
// (note §5.5: L_o = (c_diff/π + (m+8)/(8π) cos^m θ_h c_spec) ⊗ E_L cos θ_i).
//
// Mapping (docs/gltf.md), with base = baseColorFactor, metal = metallicFactor, r = roughnessFactor:
//   c_diff    = base.rgb * (1 - metal)       metals have no diffuse term (glTF spec, Appendix B)
//   c_spec    = mix(0.04, base.rgb, metal)   dielectric F0 = 0.04, metals reflect their colour
//   shininess = clamp(2 / r^4 - 2, 1, 2048)  Blinn-Phong exponent of the same width as GGX with α = r²
//   alpha     = base.a; emissive = emissiveFactor (x KHR_materials_emissive_strength)
// KHR_materials_unlit: effect "unlit", baseColor = base (not darkened by metal).
// Textures (gltf_texture.h): baseColorTexture -> slot BaseColor (sRGB), emissiveTexture -> Emissive (sRGB),
// occlusionTexture -> Occlusion (linear, scale = strength), normalTexture -> Normal (linear, scale = normal
// scale); the factors stay and multiply the texels as in glTF. metallicRoughnessTexture has no
// counterpart (Blinn-Phong here has one shininess and one specular colour per material): a warning.
#include "scene/gltf_context.h"
#include "scene/gltf_texture.h"
#include "scene/scene.h"

namespace rtr::scene::gltf {

inline constexpr float kMinShininess = 1.0f;
inline constexpr float kMaxShininess = 2048.0f;

float shininessFromRoughness(float roughness);

// Fails for a bad texture reference or image (one line with its JSON path).
Result<Material> convertMaterial(Context& ctx, size_t index, TextureTable& textures);

// For primitives without a material. The glTF default material is white with metallic = 1, which in
// Blinn-Phong (no environment light) would render black; rtr uses a white dielectric instead
// (base colour 1, metallic 0, roughness 1, single-sided, opaque).
Material defaultMaterial();

} // namespace rtr::scene::gltf
