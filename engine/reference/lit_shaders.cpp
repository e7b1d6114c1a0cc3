// The lit shaders as C++: each function follows its GLSL twin line by line (same names, same order), so a
// reader can hold the two side by side.
#include "reference/lit_shaders.h"

#include "gfx/shading.h"
#include "gfx/skinning.h"
#include "reference/lit_texturing.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace rtr::ref {
namespace {

using glm::vec3;
using glm::vec4;

// shadeAllLights() of shaders/lib/interface.glsl:
//   L_o = emissive + o K_a ⊗ c_v + Σ_k (K_d ⊗ c_v + K_s cos^m θ_h) ⊗ E_Lk cos θ_ik
vec3 shadeAllLights(const LitBindings& b, vec3 P, vec3 n, vec3 diffuseScale, float occlusion, vec3 emissive) {
  const vec3 v = shading::viewVector(vec4(vec3(b.frame->eye), b.variant.orthographic ? 0.0f : 1.0f), P);
  const vec3 Kd = vec3(b.material.Kd) * diffuseScale;
  vec3 Lo = emissive + occlusion * vec3(b.material.Ka) * diffuseScale;
  for (int k = 0; k < b.variant.lightCount; ++k)
    Lo += shading::blinnPhongDirectional(n, v, vec3(b.lights[k].toLight), vec3(b.lights[k].irradiance), Kd,
                                         vec3(b.material.Ks), b.material.Ks.w);
  return Lo;
}
vec3 shadeAllLights(const LitBindings& b, vec3 P, vec3 n, vec3 diffuseScale) {
  return shadeAllLights(b, P, n, diffuseScale, 1.0f, vec3(b.material.emissive));
}

void put(std::array<float, kMaxVaryings>& out, int slot, vec3 v) {
  out[slot] = v.x, out[slot + 1] = v.y, out[slot + 2] = v.z;
}
void put(std::array<float, kMaxVaryings>& out, int slot, vec4 v) {
  out[slot] = v.x, out[slot + 1] = v.y, out[slot + 2] = v.z, out[slot + 3] = v.w;
}
vec3 get3(const std::array<float, kMaxVaryings>& in, int slot) {
  return vec3(in[slot], in[slot + 1], in[slot + 2]);
}
vec4 get4(const std::array<float, kMaxVaryings>& in, int slot) {
  return vec4(in[slot], in[slot + 1], in[slot + 2], in[slot + 3]);
}

using skinning::DeformedVertex;

// rtrMorph() of shaders/lib/vertex_inputs.glsl: p = p_0 + Σ w_k Δp_k, n = normalize(n_0 + Σ w_k Δn_k).
DeformedVertex morph(const LitBindings& b, uint32_t v, vec3 p, vec3 n) {
  if (b.variant.morphTargets == 0) return {p, n};
  const glm::uvec4 draw = b.material.draw;
  for (int k = 0; k < b.variant.morphTargets; ++k) {
    const float w = b.morphWeights[draw.y + uint32_t(k)];
    const uint32_t d = draw.z + 2u * (uint32_t(k) * draw.w + v);
    p += w * vec3(b.morphDeltas[d]);
    n += w * vec3(b.morphDeltas[d + 1u]);
  }
  return {p, glm::normalize(n)};
}

// rtrSkin() of shaders/lib/vertex_inputs.glsl: the vertex's four joints, blended linearly or as dual
// quaternions, to world space.
DeformedVertex skin(const LitBindings& b, uint32_t vertexIndex, DeformedVertex v) {
  if (b.variant.skinning == 0) return v; // unskinned meshes have no joint streams
  const uint32_t palette = b.material.draw.x;
  const glm::u16vec4 joints = b.joints[vertexIndex];
  const vec4 weights = b.weights[vertexIndex];
  if (b.variant.skinning == 1) {
    vec4 row0(0.0f), row1(0.0f), row2(0.0f);
    for (int i = 0; i < 4; ++i) {
      const uint32_t j = palette + 3u * uint32_t(joints[i]);
      row0 += weights[i] * b.skinning[j];
      row1 += weights[i] * b.skinning[j + 1u];
      row2 += weights[i] * b.skinning[j + 2u];
    }
    return skinning::linearBlendSkin(row0, row1, row2, v.position, v.normal);
  }
  if (b.variant.skinning == 2) {
    const vec4 first = b.skinning[palette + 2u * uint32_t(joints[0])];
    vec4 real(0.0f), dual(0.0f);
    for (int i = 0; i < 4; ++i) {
      const uint32_t j = palette + 2u * uint32_t(joints[i]);
      const float w = skinning::dualQuaternionBlendWeight(first, b.skinning[j], weights[i]);
      real += w * b.skinning[j];
      dual += w * b.skinning[j + 1u];
    }
    return skinning::dualQuaternionSkin(real, dual, v.position, v.normal);
  }
  return v;
}

} // namespace

VaryingLayout litVaryings(const gfx::ShaderVariant& variant) {
  VaryingLayout l;
  l.count = variant.textures != 0 ? kLitTexturedVaryingCount : kLitVaryingCount;
  for (auto& m : l.mode) m = Interpolation::Perspective;
  return l;
}

// shaders/lit.vert.glsl
void LitVertexStage::run(uint32_t vertexIndex, uint32_t instanceIndex, ClipVertex& out) const {
  const gfx::Vertex& in = b_.vertices[vertexIndex];
  const gfx::InstanceData& inst = b_.instances[instanceIndex];
  const DeformedVertex v = skin(b_, vertexIndex, morph(b_, vertexIndex, in.position, in.normal));
  // rtrWorldPosition(), rtrWorldNormal() of shaders/lib/vertex_inputs.glsl
  const bool skinned = b_.variant.skinning != 0;
  const vec4 world = skinned ? vec4(v.position, 1.0f) : inst.model * vec4(v.position, 1.0f);
  const glm::mat3 normalMatrix(vec3(inst.normal[0]), vec3(inst.normal[1]), vec3(inst.normal[2]));
  const vec3 n = skinned                   ? v.normal
                 : b_.variant.normalMatrix ? normalMatrix * v.normal
                                           : glm::mat3(inst.model) * v.normal;
  out.position = b_.frame->viewProj * world;
  if (b_.variant.shadingFrequency == 1) {
    const vec4 vertexColor = b_.variant.vertexColor ? in.color : vec4(1.0f);
    const vec4 color =
        b_.variant.unlit
            ? b_.material.baseColor * vertexColor
            : vec4(shadeAllLights(b_, vec3(world), shading::normalizeOrZero(n), vec3(vertexColor)),
                   b_.material.baseColor.a * vertexColor.a);
    put(out.varyings, kLitColor, color);
  } else {
    put(out.varyings, kLitNormal, n);
    put(out.varyings, kLitColor, b_.variant.vertexColor ? in.color : vec4(0.0f));
  }
  if (b_.variant.shadingFrequency != 1 || b_.variant.textures != 0)
    put(out.varyings, kLitWorldPosition, vec3(world));
  if (b_.variant.textures != 0) {
    const bool second = b_.variant.uvSets == 2 && vertexIndex < b_.uv1.size();
    put(out.varyings, kLitUV, vec4(in.uv0, second ? b_.uv1[vertexIndex] : in.uv0));
  }
}

// shaders/lit_flat.geom.glsl
void LitFlatGeometryStage::run(const std::array<ClipVertex, 3>& in,
                               std::vector<std::array<ClipVertex, 3>>& out) const {
  const vec3 p0 = get3(in[0].varyings, kLitWorldPosition), p1 = get3(in[1].varyings, kLitWorldPosition),
             p2 = get3(in[2].varyings, kLitWorldPosition);
  vec3 faceNormal = glm::normalize(glm::cross(p1 - p0, p2 - p0));
  const vec3 center = (p0 + p1 + p2) / 3.0f;
  const vec3 nsum =
      get3(in[0].varyings, kLitNormal) + get3(in[1].varyings, kLitNormal) + get3(in[2].varyings, kLitNormal);
  if (glm::dot(faceNormal, nsum) < 0.0f) faceNormal = -faceNormal;
  if (b_.variant.doubleSided &&
      glm::dot(faceNormal,
               shading::viewVector(vec4(vec3(b_.frame->eye), b_.variant.orthographic ? 0.0f : 1.0f),
                                   center)) < 0.0f)
    faceNormal = -faceNormal;
  const vec4 vertexColor = b_.variant.vertexColor
                               ? (get4(in[0].varyings, kLitColor) + get4(in[1].varyings, kLitColor) +
                                  get4(in[2].varyings, kLitColor)) /
                                     3.0f
                               : vec4(1.0f);
  const vec4 shaded = b_.variant.unlit ? b_.material.baseColor * vertexColor
                                       : vec4(shadeAllLights(b_, center, faceNormal, vec3(vertexColor)),
                                              b_.material.baseColor.a * vertexColor.a);
  std::array<ClipVertex, 3>& tri = out.emplace_back(in);
  for (ClipVertex& v : tri) {
    put(v.varyings, kLitNormal, faceNormal);
    put(v.varyings, kLitColor, shaded);
  }
}

// shaders/lit.frag.glsl
void LitFragmentStage::run(const FragmentQuad& quad, FragmentQuadOutput& out) const {
  const gfx::ShaderVariant& k = b_.variant;
  std::array<vec3, 4> normal{};
  if (k.shadingFrequency == 2 && !k.unlit)
    for (int i = 0; i < 4; ++i) { // helper pixels too: normal mapping differentiates across the quad
      normal[i] = shading::normalizeOrZero(get3(quad.varyings[i], kLitNormal));
      if (k.doubleSided && !quad.frontFacing) normal[i] = -normal[i]; // single-sided back faces are culled
    }
  QuadTexels texels;
  if (k.textures != 0) sampleQuadTextures(b_, quad, normal, texels);
  for (int i = 0; i < 4; ++i) {
    if (!(quad.liveMask >> i & 1)) continue; // helper pixel: its outputs are discarded
    const auto& in = quad.varyings[i];
    const vec4 texel = k.textures != 0 ? texels.base[i] : vec4(1.0f);
    vec4 color;
    if (k.shadingFrequency != 2) {
      color = get4(in, kLitColor) * texel; // already shaded per vertex or per primitive
    } else {
      const vec4 vertexColor = (k.vertexColor ? get4(in, kLitColor) : vec4(1.0f)) * texel;
      if (k.unlit) {
        color = b_.material.baseColor * vertexColor;
      } else if (k.textures != 0) {
        color = vec4(shadeAllLights(b_, get3(in, kLitWorldPosition), texels.normal[i], vec3(vertexColor),
                                    texels.occlusion[i], texels.emissive[i]),
                     b_.material.baseColor.a * vertexColor.a);
      } else {
        color = vec4(shadeAllLights(b_, get3(in, kLitWorldPosition), normal[i], vec3(vertexColor)),
                     b_.material.baseColor.a * vertexColor.a);
      }
    }
    if (k.alphaMask && color.a < b_.material.Kd.w) {
      out.discardMask |= uint8_t(1u << i);
      continue;
    }
    out.pixel[i].color[0] = vec4(vec3(color), k.alphaBlend ? color.a : 1.0f);
  }
}

} // namespace rtr::ref
