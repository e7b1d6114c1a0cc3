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

void warnIgnoredTextures(Context& ctx, const tinygltf::Material& g, const std::string& name) {
  const std::pair<const char*, int> slots[] = {
      {"baseColorTexture", g.pbrMetallicRoughness.baseColorTexture.index},
      {"metallicRoughnessTexture", g.pbrMetallicRoughness.metallicRoughnessTexture.index},
      {"normalTexture", g.normalTexture.index},
      {"occlusionTexture", g.occlusionTexture.index},
      {"emissiveTexture", g.emissiveTexture.index},
  };
  for (const auto& [slot, texture] : slots)
    if (texture >= 0)
      ctx.warn("material '" + name + "': " + slot + " ignored (textures arrive in a later version)");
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

Material convertMaterial(Context& ctx, size_t index) {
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
  warnIgnoredTextures(ctx, g, m.name);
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
