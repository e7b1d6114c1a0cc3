// shaders/lib/textures.glsl and the texturing lines of lit.frag.glsl as C++, function by function.
// dFdx / dFdy are lavapipe's (lp_bld_quad.c): each pixel differences along its own row and down its own
// column of the quad, not the quad's top-left pair; a distance field's width is so nonlinear that the
// coarse form moved its 0.5 threshold by up to 115/255 at untuned sizes.
#include "reference/lit_texturing.h"

#include "gfx/texturing.h"
#include "reference/sampler.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

namespace rtr::ref {
namespace {

using glm::vec2;
using glm::vec3;
using glm::vec4;
using Quad2 = std::array<vec2, 4>;
using Quad3 = std::array<vec3, 4>;
using Quad4 = std::array<vec4, 4>;

// GLSL dFdx / dFdy of a vector at pixel i of the quad, as llvmpipe computes them (quadDfdxAt in pipeline.h:
// along the pixel's own row, down its own column).
template <class V>
V dFdxAt(const std::array<V, 4>& q, int i) {
  return i < 2 ? q[1] - q[0] : q[3] - q[2];
}
template <class V>
V dFdyAt(const std::array<V, 4>& q, int i) {
  return (i & 1) == 0 ? q[2] - q[0] : q[3] - q[1];
}

constexpr int kBaseColor = 0, kEmissive = 1, kOcclusion = 2, kNormal = 3, kDetail = 4;

bool has(const LitBindings& b, int slot) {
  return (b.variant.textures & (1 << slot)) != 0;
}

vec3 worldPosition(const FragmentQuad& q, int i) {
  return vec3(q.varyings[i][kLitWorldPosition], q.varyings[i][kLitWorldPosition + 1],
              q.varyings[i][kLitWorldPosition + 2]);
}
vec4 uvs(const FragmentQuad& q, int i) {
  return vec4(q.varyings[i][kLitUV], q.varyings[i][kLitUV + 1], q.varyings[i][kLitUV + 2],
              q.varyings[i][kLitUV + 3]);
}

// rtrSlotUv()
vec2 slotUv(const LitBindings& b, int slot, vec4 uv) {
  const gfx::GpuTextureSlot& s = b.textureBlock->slot[slot];
  const vec2 set = (b.variant.uvSets == 2 && s.row0.w > 0.5f) ? vec2(uv.z, uv.w) : vec2(uv.x, uv.y);
  return shading::rtrTextureTransform(s.row0, s.row1, set);
}
Quad2 slotUvs(const LitBindings& b, int slot, const FragmentQuad& q) {
  Quad2 st;
  for (int i = 0; i < 4; ++i) st[i] = slotUv(b, slot, uvs(q, i));
  return st;
}

// rtrBaseColorUv()
vec2 baseColorUv(const LitBindings& b, vec3 world, vec4 uv) {
  const int projector = b.variant.projector;
  if (projector == 0) return slotUv(b, kBaseColor, uv);
  const vec3 p = vec3(b.textureBlock->projector * vec4(world, 1.0f));
  const vec2 st = projector == 1   ? shading::rtrPlanarProjector(p)
                  : projector == 2 ? shading::rtrSphericalProjector(p)
                                   : shading::rtrCylindricalProjector(p);
  const gfx::GpuTextureSlot& s = b.textureBlock->slot[kBaseColor];
  return shading::rtrTextureTransform(s.row0, s.row1, st);
}

const BoundTexture& bound(const LitBindings& b, int binding) {
  return b.textures[size_t(binding)];
}

// rtrSampleBicubic(): 16 level-0 fetches at texel centres through the sampler.
vec4 sampleBicubic(const LitBindings& b, vec2 uv) {
  const BoundTexture& t = bound(b, kBaseColor);
  const vec4 size = b.textureBlock->size;
  const vec2 x = uv * vec2(size) - 0.5f;
  const vec2 i = glm::floor(x);
  const vec4 wx = shading::rtrCatmullRomWeights(x.x - i.x), wy = shading::rtrCatmullRomWeights(x.y - i.y);
  vec4 sum(0.0f);
  for (int r = 0; r < 4; ++r) {
    vec4 row(0.0f);
    for (int c = 0; c < 4; ++c)
      row += wx[c] * sampleLod(t.sampler, *t.texture,
                               (i + vec2(float(c - 1), float(r - 1)) + 0.5f) * vec2(size.z, size.w), 0.0f);
    sum += wy[r] * row;
  }
  return sum;
}

// rtrSampleSummedArea(): the footprint box from the quad's uv derivatives, four corner fetches.
Quad4 sampleSummedArea(const LitBindings& b, const Quad2& st) {
  const BoundTexture& t = bound(b, kBaseColor);
  const vec2 size(b.textureBlock->size), inv(b.textureBlock->size.z, b.textureBlock->size.w);
  Quad4 out;
  for (int i = 0; i < 4; ++i) {
    const vec2 du = glm::abs(dFdxAt(st, i)), dv = glm::abs(dFdyAt(st, i));
    const vec2 half = 0.5f * glm::max(vec2(du.x + dv.x, du.y + dv.y) * size, vec2(1.0f));
    const vec2 lo = glm::clamp(st[i] * size - half, vec2(0.0f), size);
    const vec2 hi = glm::clamp(st[i] * size + half, vec2(0.0f), size);
    const float area = std::max((hi.x - lo.x) * (hi.y - lo.y), 1e-6f);
    const auto at = [&](vec2 corner) {
      return sampleLod(t.sampler, *t.texture, (corner - 0.5f) * inv, 0.0f);
    };
    out[i] = shading::rtrSummedAreaMean(at(hi), at(vec2(lo.x, hi.y)), at(vec2(hi.x, lo.y)), at(lo), area) +
             b.textureBlock->tableOffset;
  }
  return out;
}

// rtrBaseColorTexel() for the quad.
Quad4 baseColorTexels(const LitBindings& b, const FragmentQuad& q) {
  if (b.variant.projector == 4) {
    const BoundTexture& t = bound(b, int(gfx::kCubeTextureBinding));
    std::array<vec3, 4> dir;
    for (int i = 0; i < 4; ++i) dir[i] = vec3(b.textureBlock->projector * vec4(worldPosition(q, i), 1.0f));
    return sampleCubeQuad(t.sampler, *t.texture, dir);
  }
  Quad2 st;
  for (int i = 0; i < 4; ++i) st[i] = baseColorUv(b, worldPosition(q, i), uvs(q, i));
  const BoundTexture& t = bound(b, kBaseColor);
  switch (b.variant.textureFilter) {
  case 1: {
    Quad4 out;
    for (int i = 0; i < 4; ++i) out[i] = sampleBicubic(b, st[i]);
    return out;
  }
  case 2: {
    const Quad4 texel = sampleQuad(t.sampler, *t.texture, st);
    const std::array<float, 4> d = {texel[0].r, texel[1].r, texel[2].r, texel[3].r};
    Quad4 out;
    for (int i = 0; i < 4; ++i) {
      const float width = std::abs(quadDfdxAt(d, i)) + std::abs(quadDfdyAt(d, i)); // fwidth, per pixel
      out[i] = vec4(1.0f, 1.0f, 1.0f, shading::rtrDistanceCoverage(d[i], width));
    }
    return out;
  }
  case 3:
    return sampleSummedArea(b, st);
  default:
    return sampleQuad(t.sampler, *t.texture, st);
  }
}

Quad4 sampleSlot(const LitBindings& b, int slot, const Quad2& st) {
  const BoundTexture& t = bound(b, slot);
  return sampleQuad(t.sampler, *t.texture, st);
}

} // namespace

void sampleQuadTextures(const LitBindings& b, const FragmentQuad& q, const std::array<vec3, 4>& normal,
                        QuadTexels& out) {
  const vec3 emission(b.material.emissive);
  for (int i = 0; i < 4; ++i) {
    out.base[i] = vec4(1.0f);
    out.emissive[i] = emission;
    out.occlusion[i] = 1.0f;
    out.normal[i] = normal[i];
  }
  if (has(b, kBaseColor)) out.base = baseColorTexels(b, q);
  if (has(b, kDetail)) {
    const Quad4 detail = sampleSlot(b, kDetail, slotUvs(b, kDetail, q));
    for (int i = 0; i < 4; ++i)
      out.base[i] = vec4(shading::rtrApplyDetail(vec3(out.base[i]), vec3(detail[i])), out.base[i].a);
  }
  if (has(b, kNormal)) {
    const Quad2 st = slotUvs(b, kNormal, q);
    const Quad4 texel = sampleSlot(b, kNormal, st);
    const float scale = b.textureBlock->slot[kNormal].row1.w;
    const Quad3 world = {worldPosition(q, 0), worldPosition(q, 1), worldPosition(q, 2), worldPosition(q, 3)};
    for (int i = 0; i < 4; ++i) {
      vec3 t = vec3(texel[i]) * 2.0f - 1.0f;
      t.x *= scale;
      t.y *= scale;
      out.normal[i] = shading::rtrPerturbNormal(normal[i], dFdxAt(world, i), dFdyAt(world, i), dFdxAt(st, i),
                                                dFdyAt(st, i), t);
    }
  }
  if (has(b, kOcclusion)) {
    const Quad4 texel = sampleSlot(b, kOcclusion, slotUvs(b, kOcclusion, q));
    const float strength = b.textureBlock->slot[kOcclusion].row1.w;
    for (int i = 0; i < 4; ++i) out.occlusion[i] = 1.0f + strength * (texel[i].r - 1.0f);
  }
  if (has(b, kEmissive)) {
    const Quad4 texel = sampleSlot(b, kEmissive, slotUvs(b, kEmissive, q));
    for (int i = 0; i < 4; ++i) out.emissive[i] = emission * vec3(texel[i]);
  }
}

} // namespace rtr::ref
