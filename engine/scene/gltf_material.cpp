// glTF material -> Blinn-Phong Material (see gltf_material.h for the mapping and why).
#include "scene/gltf_material.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>

namespace rtr::scene::gltf {
namespace {

constexpr float kDielectricSpecular = 0.04f; // F0 of glTF's dielectric BRDF (Appendix B)

float unitClamp(double v) {
  return float(std::clamp(v, 0.0, 1.0));
}

// The four texture units the Blinn-Phong mapping uses (gltf_material.h); metallicRoughnessTexture has no
// counterpart and is reported.
Result<void> convertTextures(Context& ctx, const tinygltf::Material& g, size_t index, TextureTable& table,
                             Material& m) {
  const std::string where = jsonPath("materials", index);
  const auto& pbr = g.pbrMetallicRoughness;
  struct Unit {
    TextureSlotId id;
    TextureRef ref;
    ColorSpace space;
    std::string path;
    float scale;
  };
  const Unit units[] = {
      {TextureSlotId::BaseColor,
       {pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord, &pbr.baseColorTexture.extensions},
       ColorSpace::Srgb,
       where + ".pbrMetallicRoughness.baseColorTexture",
       1.0f},
      {TextureSlotId::Emissive,
       {g.emissiveTexture.index, g.emissiveTexture.texCoord, &g.emissiveTexture.extensions},
       ColorSpace::Srgb,
       where + ".emissiveTexture",
       1.0f},
      {TextureSlotId::Occlusion,
       {g.occlusionTexture.index, g.occlusionTexture.texCoord, &g.occlusionTexture.extensions},
       ColorSpace::Linear,
       where + ".occlusionTexture",
       float(g.occlusionTexture.strength)},
      {TextureSlotId::Normal,
       {g.normalTexture.index, g.normalTexture.texCoord, &g.normalTexture.extensions},
       ColorSpace::Linear,
       where + ".normalTexture",
       float(g.normalTexture.scale)},
  };
  for (const Unit& u : units) {
    if (u.ref.index < 0) continue;
    auto slot = table.slot(u.ref, u.space, u.path);
    RTR_TRY(slot);
    slot->scale = std::isfinite(u.scale) ? u.scale : 1.0f;
    m.slot(u.id) = *slot;
  }
  if (pbr.metallicRoughnessTexture.index >= 0)
    ctx.warn("material '" + m.name +
             "': metallicRoughnessTexture ignored (the Blinn-Phong mapping takes metallicFactor and "
             "roughnessFactor only; it has no per-pixel metalness or roughness)");
  return {};
}

AlphaMode alphaModeOf(Context& ctx, const tinygltf::Material& g, const std::string& name) {
  if (g.alphaMode == "MASK") return AlphaMode::Mask;
  if (g.alphaMode == "BLEND") return AlphaMode::Blend;
  if (!g.alphaMode.empty() && g.alphaMode != "OPAQUE")
    ctx.warn("material '" + name + "': unknown alphaMode '" + g.alphaMode + "', using OPAQUE");
  return AlphaMode::Opaque;
}

float emissiveStrength(const tinygltf::Material& g) {
  const auto it = g.extensions.find("KHR_materials_emissive_strength");
  if (it == g.extensions.end() || !it->second.IsObject()) return 1.0f;
  const tinygltf::Value& strength = it->second.Get("emissiveStrength");
  return strength.IsNumber() ? float(std::max(strength.GetNumberAsDouble(), 0.0)) : 1.0f;
}

} // namespace

float shininessFromRoughness(float roughness) {
  const float r = std::clamp(roughness, 0.0f, 1.0f);
  if (r <= 0.0f) return kMaxShininess;
  const float m = 2.0f / (r * r * r * r) - 2.0f; // inf for tiny r clamps to the maximum
  return std::clamp(m, kMinShininess, kMaxShininess);
}

Result<Material> convertMaterial(Context& ctx, size_t index, TextureTable& textures) {
  const tinygltf::Material& g = ctx.model.materials[index];
  const auto& pbr = g.pbrMetallicRoughness;
  Material m;
  m.name = g.name.empty() ? std::string("material") + std::to_string(index) : g.name;
  glm::vec4 base(1.0f);
  if (pbr.baseColorFactor.size() == 4)
    for (int c = 0; c < 4; ++c) base[c] = unitClamp(pbr.baseColorFactor[size_t(c)]);
  const float metal = unitClamp(pbr.metallicFactor);
  const glm::vec3 rgb(base);
  m.unlit = g.extensions.count("KHR_materials_unlit") != 0;
  m.effect = m.unlit ? "unlit" : "lit";
  m.baseColor = m.unlit ? base : glm::vec4(rgb * (1.0f - metal), base.a);
  m.specular = glm::mix(glm::vec3(kDielectricSpecular), rgb, metal);
  m.shininess = shininessFromRoughness(unitClamp(pbr.roughnessFactor));
  if (g.emissiveFactor.size() == 3)
    for (int c = 0; c < 3; ++c) m.emissive[c] = unitClamp(g.emissiveFactor[size_t(c)]) * emissiveStrength(g);
  m.doubleSided = g.doubleSided;
  m.alphaMode = alphaModeOf(ctx, g, m.name);
  m.alphaCutoff = float(std::max(g.alphaCutoff, 0.0));
  RTR_TRY(convertTextures(ctx, g, index, textures, m));
  return m;
}

Material defaultMaterial() {
  Material m;
  m.name = "gltf-default";
  m.baseColor = glm::vec4(1.0f);
  m.specular = glm::vec3(kDielectricSpecular);
  m.shininess = shininessFromRoughness(1.0f);
  m.doubleSided = false;
  return m;
}

} // namespace rtr::scene::gltf
