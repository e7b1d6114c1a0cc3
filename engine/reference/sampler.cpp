// Vulkan 1.3 texel input operations for the CPU reference, 2D and 2D arrays; formulas named as in the spec
// (see sampler.h). Cube maps: sampler_cube.cpp; anisotropy: sampler_aniso.cpp; lavapipe's 8-bit path:
// sampler_unorm8.cpp.
#include "reference/sampler.h"

#include "reference/pipeline.h"
#include "reference/sampler_detail.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace rtr::ref {
namespace {

using gfx::AddressMode;
using gfx::Filter;

// Floored modulo: the spec's "mod" is non-negative for a positive divisor.
int64_t floorMod(int64_t a, int64_t b) {
  int64_t r = a % b;
  return r < 0 ? r + b : r;
}

// The spec's mirror(n): n for n >= 0, else -(1 + n).
int64_t mirror(int64_t n) {
  return n >= 0 ? n : -(1 + n);
}

glm::vec2 toTexels(const gfx::SamplerDesc& desc, const Texture& tex, int level, glm::vec2 st) {
  if (desc.unnormalizedCoordinates) return st;
  return {st.x * float(tex.width(level)), st.y * float(tex.height(level))};
}

// float -> int truncation (cvttps2dq) for in-range values; NaN gives 0 (lavapipe's result there is
// undefined, every address mode then clamps or masks it).
int32_t truncToInt(float x) {
  if (!(x == x)) return 0;
  constexpr float kLimit = 1073741824.0f; // 2^30
  return int32_t(std::trunc(x < -kLimit ? -kLimit : (x > kLimit ? kLimit : x)));
}

// lavapipe's nearest texel index along one axis (see sampler.h, lavapipeWrap), before the border test:
// in [0, size) except for ClampToBorder, which may return anything outside (the border colour).
int32_t lavapipeNearest(AddressMode mode, float s, int32_t size, bool normalized) {
  const float len = float(size);
  const float scaled = normalized ? s * len : s;
  switch (mode) {
  case AddressMode::Repeat:
    if ((size & (size - 1)) == 0) return detail::floorToInt(scaled) & (size - 1);
    {
      // lp_build_fract_safe: s - floor(s), kept below 1; then times the size, truncated.
      const float f = std::isfinite(s) ? std::min(s - std::floor(s), 0.99999994f) : 0.0f;
      return std::clamp(truncToInt(f * len), 0, size - 1);
    }
  case AddressMode::ClampToEdge:
    return std::clamp(truncToInt(scaled), 0, size - 1);
  case AddressMode::ClampToBorder:
    return std::clamp(detail::floorToInt(scaled), -1, size);
  case AddressMode::MirroredRepeat: {
    // lp_build_coord_mirror: 2 (s/2 - round(s/2)) in [-1, 1], its absolute value (NaN -> 0), then scaled.
    float c = s * 0.5f;
    c = c - std::nearbyint(c); // roundps: to nearest, ties to even
    c = c + c;
    c = std::fabs(c);
    if (!(c > 0.0f)) c = 0.0f;
    return std::min(truncToInt(c * len), size - 1);
  }
  case AddressMode::MirrorClampToEdge:
    return std::min(truncToInt(std::fabs(scaled)), size - 1);
  case AddressMode::Count:
    break;
  }
  return 0;
}

std::array<float, 4> xs(const Quad2& q) {
  return {q[0].x, q[1].x, q[2].x, q[3].x};
}
std::array<float, 4> ys(const Quad2& q) {
  return {q[0].y, q[1].y, q[2].y, q[3].y};
}

} // namespace

namespace detail {

LevelPick pickLevels(const gfx::SamplerDesc& desc, int levels, float lambda) {
  LevelPick p;
  if (lambda <= 0.0f || levels <= 1 || desc.unnormalizedCoordinates) {
    p.filter = lambda <= 0.0f ? desc.magFilter : desc.minFilter; // magnified: d' = 0
    return p;
  }
  p.filter = desc.minFilter;
  const float q = float(levels - 1);
  const float d = std::min(lambda, q); // d' = clamp(lambda, 0, q), lambda > 0 here
  if (desc.mipmapMode == gfx::MipmapMode::Nearest) {
    // ceil(d' + 0.5) - 1 rounds to the nearest level, halves going down (d' = 1.5 selects level 1).
    p.hi = p.lo = std::clamp(int(std::ceil(d + 0.5f) - 1.0f), 0, levels - 1);
    return p;
  }
  p.hi = int(std::floor(d));
  p.lo = std::min(p.hi + 1, levels - 1);
  p.delta = d - std::floor(d);
  return p;
}

} // namespace detail

int32_t wrapTexel(AddressMode mode, int32_t i, int32_t size) {
  if (size <= 0) return 0;
  const int64_t n = size;
  switch (mode) {
  case AddressMode::Repeat:
    return int32_t(floorMod(i, n));
  case AddressMode::MirroredRepeat:
    return int32_t((n - 1) - mirror(floorMod(i, 2 * n) - n));
  case AddressMode::ClampToEdge:
    return int32_t(std::clamp<int64_t>(i, 0, n - 1));
  case AddressMode::ClampToBorder:
    return int32_t(std::clamp<int64_t>(i, -1, n));
  case AddressMode::MirrorClampToEdge:
    return int32_t(std::clamp<int64_t>(mirror(i), 0, n - 1));
  case AddressMode::Count:
    break;
  }
  return 0;
}

glm::vec4 borderColor(const gfx::SamplerDesc& desc) {
  switch (desc.borderColor) {
  case gfx::BorderColor::FloatOpaqueBlack:
  case gfx::BorderColor::IntOpaqueBlack:
    return {0, 0, 0, 1};
  case gfx::BorderColor::FloatOpaqueWhite:
  case gfx::BorderColor::IntOpaqueWhite:
    return {1, 1, 1, 1};
  case gfx::BorderColor::FloatCustom:
    return {desc.customBorderColor[0], desc.customBorderColor[1], desc.customBorderColor[2],
            desc.customBorderColor[3]};
  default:
    return {0, 0, 0, 0};
  }
}

float fastLog2(float x) {
  if (!(x > 0.0f)) return -INFINITY;
  if (std::isinf(x)) return INFINITY;
  uint32_t bits;
  std::memcpy(&bits, &x, 4);
  const int e = int((bits >> 23) & 0xffu) - 127; // denormals read as 2^-127 * (1 + m), as llvmpipe's bits do
  uint32_t mb = (bits & 0x7fffffu) | 0x3f800000u;
  float m;
  std::memcpy(&m, &mb, 4);
  return float(e - 1) + m;
}

bool unnormalizedAllowed(const gfx::SamplerDesc& d, const Texture& tex) {
  auto clampMode = [](AddressMode m) {
    return m == AddressMode::ClampToEdge || m == AddressMode::ClampToBorder;
  };
  return d.minFilter == d.magFilter && d.mipmapMode == gfx::MipmapMode::Nearest && d.minLod == 0.0f &&
         d.maxLod == 0.0f && clampMode(d.addressU) && clampMode(d.addressV) && !d.anisotropy && !d.compare &&
         !tex.cube() && tex.layers() == 1;
}

glm::vec4 fetchTexel(const gfx::SamplerDesc& desc, const Texture& tex, int level, int layer, int32_t i,
                     int32_t j) {
  const int32_t w = tex.width(level), h = tex.height(level);
  const int32_t x = wrapTexel(desc.addressU, i, w);
  const int32_t y = wrapTexel(desc.addressV, j, h);
  if (x < 0 || x >= w || y < 0 || y >= h) return borderColor(desc); // only ClampToBorder gets here
  return tex.texel(level, layer, x, y);
}

namespace detail {

glm::vec4 nearestTexel(const gfx::SamplerDesc& desc, const Texture& tex, int level, int layer, glm::vec2 st,
                       const SamplerModel& model) {
  if (!model.lavapipeWrap) {
    const glm::vec2 uv = toTexels(desc, tex, level, st);
    return fetchTexel(desc, tex, level, layer, floorToInt(uv.x), floorToInt(uv.y));
  }
  const int32_t w = tex.width(level), h = tex.height(level);
  const bool normalized = !desc.unnormalizedCoordinates;
  const int32_t x = lavapipeNearest(desc.addressU, st.x, w, normalized);
  const int32_t y = lavapipeNearest(desc.addressV, st.y, h, normalized);
  if (x < 0 || x >= w || y < 0 || y >= h) return borderColor(desc); // only ClampToBorder gets here
  return tex.texel(level, layer, x, y);
}

} // namespace detail

glm::vec4 filterLevel(const gfx::SamplerDesc& desc, const Texture& tex, int level, int layer, Filter filter,
                      glm::vec2 st, const SamplerModel& model) {
  if (filter == Filter::Nearest) return detail::nearestTexel(desc, tex, level, layer, st, model);
  const glm::vec2 uv = toTexels(desc, tex, level, st);
  return detail::bilinear(uv.x, uv.y,
                          [&](int32_t i, int32_t j) { return fetchTexel(desc, tex, level, layer, i, j); });
}

float lodBase(const Texture& tex, glm::vec2 dSdx, glm::vec2 dSdy, const SamplerModel& model) {
  if (tex.levels() == 0) return -INFINITY;
  const float w = float(tex.width(0)), h = float(tex.height(0));
  // Derivatives in level-0 texels (the spec's w_base, h_base scaling); isotropic rho_max (eta = 1).
  const float rx2 = (dSdx.x * w) * (dSdx.x * w) + (dSdx.y * h) * (dSdx.y * h);
  const float ry2 = (dSdy.x * w) * (dSdy.x * w) + (dSdy.y * h) * (dSdy.y * h);
  return detail::lodFromRho2(std::max(rx2, ry2), model);
}

float lodClamped(const gfx::SamplerDesc& desc, float lambdaBase, float shaderBias) {
  const float lambda = lambdaBase + desc.mipLodBias + shaderBias;
  if (!(lambda == lambda)) return desc.minLod;
  // max then min: a (non-conforming) minLod > maxLod resolves to maxLod instead of being undefined.
  return std::min(std::max(lambda, desc.minLod), desc.maxLod);
}

glm::vec4 sampleAtLod(const gfx::SamplerDesc& desc, const Texture& tex, int layer, glm::vec2 st, float lambda,
                      const SamplerModel& model) {
  if (tex.levels() == 0) return glm::vec4(0.0f);
  if (detail::unorm8PathApplies(desc, tex, model)) return detail::sampleUnorm8(desc, tex, layer, st, lambda);
  const detail::LevelPick p = detail::pickLevels(desc, tex.levels(), lambda);
  const glm::vec4 hi = filterLevel(desc, tex, p.hi, layer, p.filter, st, model);
  if (p.lo == p.hi || p.delta == 0.0f) return hi;
  return detail::mix(hi, filterLevel(desc, tex, p.lo, layer, p.filter, st, model), p.delta);
}

int arrayLayer(const Texture& tex, float r) {
  if (!(r == r)) return 0;
  const float rounded = std::nearbyint(std::clamp(r, -1.0f, float(tex.layers()))); // ties to even
  return std::clamp(int(rounded), 0, tex.layers() - 1);
}

QuadColor sampleQuad(const gfx::SamplerDesc& desc, const Texture& tex, const Quad2& st, float shaderBias,
                     const SamplerModel& model) {
  return sampleQuadArray(desc, tex,
                         {glm::vec3(st[0], 0), glm::vec3(st[1], 0), glm::vec3(st[2], 0), glm::vec3(st[3], 0)},
                         shaderBias, model);
}

QuadColor sampleQuadArray(const gfx::SamplerDesc& desc, const Texture& tex, const Quad3& str,
                          float shaderBias, const SamplerModel& model) {
  QuadColor out{};
  if (tex.levels() == 0) return out;
  const Quad2 st = {glm::vec2(str[0]), glm::vec2(str[1]), glm::vec2(str[2]), glm::vec2(str[3])};
  const glm::vec2 dx(quadDfdx(xs(st)), quadDfdx(ys(st)));
  const glm::vec2 dy(quadDfdy(xs(st)), quadDfdy(ys(st)));
  if (anisotropic(desc)) {
    for (size_t i = 0; i < 4; ++i)
      out[i] = sampleAniso(desc, tex, arrayLayer(tex, str[i].z), st[i], dx, dy, shaderBias, model);
    return out;
  }
  const float lambda = lodClamped(desc, lodBase(tex, dx, dy, model), shaderBias);
  for (size_t i = 0; i < 4; ++i)
    out[i] = sampleAtLod(desc, tex, arrayLayer(tex, str[i].z), st[i], lambda, model);
  return out;
}

glm::vec4 textureLod(const gfx::SamplerDesc& desc, const Texture& tex, glm::vec2 st, float lod, int layer,
                     const SamplerModel& model) {
  if (tex.levels() == 0) return glm::vec4(0.0f);
  return sampleAtLod(desc, tex, std::clamp(layer, 0, tex.layers() - 1), st, lodClamped(desc, lod), model);
}

glm::vec4 textureGrad(const gfx::SamplerDesc& desc, const Texture& tex, glm::vec2 st, glm::vec2 dPdx,
                      glm::vec2 dPdy, int layer, const SamplerModel& model) {
  if (tex.levels() == 0) return glm::vec4(0.0f);
  layer = std::clamp(layer, 0, tex.layers() - 1);
  if (anisotropic(desc)) return sampleAniso(desc, tex, layer, st, dPdx, dPdy, 0.0f, model);
  return sampleAtLod(desc, tex, layer, st, lodClamped(desc, lodBase(tex, dPdx, dPdy, model)), model);
}

glm::vec4 texelFetch(const Texture& tex, int level, glm::ivec2 p, int layer) {
  if (level < 0 || level >= tex.levels() || layer < 0 || layer >= tex.layers()) return glm::vec4(0.0f);
  if (p.x < 0 || p.y < 0 || p.x >= tex.width(level) || p.y >= tex.height(level)) return glm::vec4(0.0f);
  return tex.texel(level, layer, p.x, p.y);
}

glm::ivec2 textureSize(const Texture& tex, int level) {
  if (level < 0 || level >= tex.levels()) return {0, 0};
  return {tex.width(level), tex.height(level)};
}

bool compareDepth(gfx::CompareOp op, float dref, float texel) {
  switch (op) {
  case gfx::CompareOp::Never:
    return false;
  case gfx::CompareOp::Less:
    return dref < texel;
  case gfx::CompareOp::Equal:
    return dref == texel;
  case gfx::CompareOp::LessOrEqual:
    return dref <= texel;
  case gfx::CompareOp::Greater:
    return dref > texel;
  case gfx::CompareOp::NotEqual:
    return dref != texel;
  case gfx::CompareOp::GreaterOrEqual:
    return dref >= texel;
  default:
    return true;
  }
}

std::array<float, 4> sampleQuadShadow(const gfx::SamplerDesc& desc, const Texture& tex, const Quad2& st,
                                      const std::array<float, 4>& dref, float shaderBias,
                                      const SamplerModel& model) {
  std::array<float, 4> out{};
  if (tex.levels() == 0) return out;
  const glm::vec2 dx(quadDfdx(xs(st)), quadDfdx(ys(st)));
  const glm::vec2 dy(quadDfdy(xs(st)), quadDfdy(ys(st)));
  const float lambda = lodClamped(desc, lodBase(tex, dx, dy, model), shaderBias);
  const detail::LevelPick p = detail::pickLevels(desc, tex.levels(), lambda);
  for (size_t k = 0; k < 4; ++k) {
    // The comparison replaces each texel by 0 or 1 before filtering (the spec's depth compare operation).
    auto level = [&](int l) {
      const glm::vec2 uv = toTexels(desc, tex, l, st[k]);
      auto fetch = [&](int32_t i, int32_t j) {
        const float d = fetchTexel(desc, tex, l, 0, i, j).r;
        return glm::vec4(desc.compare ? (compareDepth(desc.compareOp, dref[k], d) ? 1.0f : 0.0f) : d);
      };
      if (p.filter == Filter::Nearest) return fetch(detail::floorToInt(uv.x), detail::floorToInt(uv.y)).r;
      return detail::bilinear(uv.x, uv.y, fetch).r;
    };
    const float hi = level(p.hi);
    out[k] = (p.lo == p.hi || p.delta == 0.0f) ? hi : hi * (1.0f - p.delta) + level(p.lo) * p.delta;
  }
  return out;
}

} // namespace rtr::ref
