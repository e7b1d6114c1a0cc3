// Vulkan 1.3 texel input operations for the CPU reference; formulas named as in the spec (see sampler.h).
#include "reference/sampler.h"

#include "reference/pipeline.h"

#include <algorithm>
#include <cmath>

namespace rtr::ref {
namespace {

// Floored modulo: the spec's "mod" is non-negative for a positive divisor.
int64_t floorMod(int64_t a, int64_t b) {
  int64_t r = a % b;
  return r < 0 ? r + b : r;
}

// The spec's mirror(n): n for n >= 0, else -(1 + n).
int64_t mirror(int64_t n) {
  return n >= 0 ? n : -(1 + n);
}

// floor(x) as an integer, safe for huge, infinite or NaN coordinates (a shader can pass anything): beyond
// +-2^30 texels every address mode has long since settled, and NaN fetches texel 0.
int32_t floorToInt(float x) {
  if (!(x == x)) return 0;
  constexpr float kLimit = 1073741824.0f; // 2^30
  return int32_t(std::floor(std::clamp(x, -kLimit, kLimit)));
}

glm::vec4 mix(const glm::vec4& a, const glm::vec4& b, float t) {
  return a * (1.0f - t) + b * t;
}

} // namespace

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
  }
  return 0;
}

glm::vec4 fetchTexel(const SamplerState& s, const TextureLevel& level, int32_t i, int32_t j) {
  if (level.width == 0 || level.height == 0 || level.texels == nullptr) return glm::vec4(0.0f);
  const int32_t w = int32_t(level.width), h = int32_t(level.height);
  const int32_t x = wrapTexel(s.addressU, i, w);
  const int32_t y = wrapTexel(s.addressV, j, h);
  if (x < 0 || x >= w || y < 0 || y >= h) return s.borderColor; // only ClampToBorder gets here
  const float* t = level.texels + (size_t(y) * size_t(w) + size_t(x)) * 4;
  return glm::vec4(t[0], t[1], t[2], t[3]);
}

glm::vec4 filterLevel(const SamplerState& s, const TextureLevel& level, TexFilter filter, glm::vec2 st) {
  const float u = st.x * float(level.width);
  const float v = st.y * float(level.height);
  if (filter == TexFilter::Nearest) return fetchTexel(s, level, floorToInt(u), floorToInt(v));
  // Linear: texel centres sit at half integers, so the four neighbours are floor(u - 0.5) and the next,
  // weighted by the fraction (the spec's alpha, beta).
  const float uc = u - 0.5f, vc = v - 0.5f;
  const int32_t i0 = floorToInt(uc), j0 = floorToInt(vc);
  const float alpha = std::isfinite(uc) ? uc - std::floor(uc) : 0.0f;
  const float beta = std::isfinite(vc) ? vc - std::floor(vc) : 0.0f;
  const glm::vec4 t00 = fetchTexel(s, level, i0, j0), t10 = fetchTexel(s, level, i0 + 1, j0);
  const glm::vec4 t01 = fetchTexel(s, level, i0, j0 + 1), t11 = fetchTexel(s, level, i0 + 1, j0 + 1);
  return (1.0f - alpha) * (1.0f - beta) * t00 + alpha * (1.0f - beta) * t10 + (1.0f - alpha) * beta * t01 +
         alpha * beta * t11;
}

float lodBase(const TextureView& tex, glm::vec2 dSdx, glm::vec2 dSdy) {
  if (tex.levels.empty()) return -INFINITY;
  const float w = float(tex.levels[0].width), h = float(tex.levels[0].height);
  // Derivatives in level-0 texels (the spec's w_base, h_base scaling); isotropic rho_max (eta = 1).
  const float rhoX = std::sqrt((dSdx.x * w) * (dSdx.x * w) + (dSdx.y * h) * (dSdx.y * h));
  const float rhoY = std::sqrt((dSdy.x * w) * (dSdy.x * w) + (dSdy.y * h) * (dSdy.y * h));
  return std::log2(std::max(rhoX, rhoY)); // log2(0) = -inf
}

float lodClamped(const SamplerState& s, float lambdaBase, float shaderBias) {
  const float lambda = lambdaBase + s.lodBias + shaderBias;
  if (!(lambda == lambda)) return s.minLod;
  // max then min: a (non-conforming) minLod > maxLod resolves to maxLod instead of being undefined.
  return std::min(std::max(lambda, s.minLod), s.maxLod);
}

glm::vec4 sampleAtLod(const SamplerState& s, const TextureView& tex, glm::vec2 st, float lambda) {
  if (tex.levels.empty()) return glm::vec4(0.0f);
  if (lambda <= 0.0f) return filterLevel(s, tex.levels[0], s.magFilter, st); // magnified: d' = 0
  const float q = float(tex.levels.size() - 1);
  const float d = std::min(lambda, q); // d' = clamp(lambda, 0, q), lambda > 0 here
  if (s.mipmapMode == MipmapMode::Nearest) {
    // ceil(d' + 0.5) - 1 rounds to the nearest level, halves going down (d' = 1.5 selects level 1).
    const size_t level = size_t(std::max(0.0f, std::ceil(d + 0.5f) - 1.0f));
    return filterLevel(s, tex.levels[std::min(level, tex.levels.size() - 1)], s.minFilter, st);
  }
  const size_t hi = size_t(std::floor(d));
  const size_t lo = std::min(hi + 1, tex.levels.size() - 1);
  const float delta = d - std::floor(d);
  const glm::vec4 tauHi = filterLevel(s, tex.levels[hi], s.minFilter, st);
  if (delta == 0.0f) return tauHi;
  return mix(tauHi, filterLevel(s, tex.levels[lo], s.minFilter, st), delta);
}

std::array<glm::vec4, 4> sampleQuad(const SamplerState& s, const TextureView& tex,
                                    const std::array<glm::vec2, 4>& st, float shaderBias) {
  const std::array<float, 4> ss = {st[0].x, st[1].x, st[2].x, st[3].x};
  const std::array<float, 4> tt = {st[0].y, st[1].y, st[2].y, st[3].y};
  const glm::vec2 dx(quadDfdx(ss), quadDfdx(tt));
  const glm::vec2 dy(quadDfdy(ss), quadDfdy(tt));
  const float lambda = lodClamped(s, lodBase(tex, dx, dy), shaderBias);
  std::array<glm::vec4, 4> out;
  for (size_t i = 0; i < 4; ++i) out[i] = sampleAtLod(s, tex, st[i], lambda);
  return out;
}

glm::vec4 sampleLod(const SamplerState& s, const TextureView& tex, glm::vec2 st, float lod) {
  return sampleAtLod(s, tex, st, lodClamped(s, lod));
}

} // namespace rtr::ref
