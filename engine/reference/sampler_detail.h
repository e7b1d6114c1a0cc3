#pragma once
// Internals shared by sampler.cpp, sampler_cube.cpp, sampler_aniso.cpp and sampler_unorm8.cpp (not part of
// the reference's interface; see sampler.h for what they implement).
#include "reference/sampler.h"

#include <cmath>
#include <cstdint>

namespace rtr::ref::detail {

// floor(x) as an integer, safe for huge, infinite or NaN coordinates (a shader can pass anything): beyond
// +-2^30 texels every address mode has long since settled, and NaN fetches texel 0.
inline int32_t floorToInt(float x) {
  if (!(x == x)) return 0;
  constexpr float kLimit = 1073741824.0f; // 2^30
  return int32_t(std::floor(x < -kLimit ? -kLimit : (x > kLimit ? kLimit : x)));
}

inline float fracSafe(float x) {
  return std::isfinite(x) ? x - std::floor(x) : 0.0f;
}

inline glm::vec4 mix(const glm::vec4& a, const glm::vec4& b, float t) {
  return a * (1.0f - t) + b * t;
}

// The spec's linear filter over four taps fetched by `fetch(i, j)` at texel-space (u, v).
template <class Fetch>
glm::vec4 bilinear(float u, float v, const Fetch& fetch) {
  const float uc = u - 0.5f, vc = v - 0.5f;
  const int32_t i0 = floorToInt(uc), j0 = floorToInt(vc);
  const float a = fracSafe(uc), b = fracSafe(vc);
  return (1.0f - a) * (1.0f - b) * fetch(i0, j0) + a * (1.0f - b) * fetch(i0 + 1, j0) +
         (1.0f - a) * b * fetch(i0, j0 + 1) + a * b * fetch(i0 + 1, j0 + 1);
}

// The nearest filter's texel of (level, layer) at st: the spec's floor and wrap (model.lavapipeWrap off) or
// lavapipe's per-mode arithmetic (see sampler.h); the border colour where ClampToBorder leaves the level.
glm::vec4 nearestTexel(const gfx::SamplerDesc& desc, const Texture& tex, int level, int layer, glm::vec2 st,
                       const SamplerModel& model);

// Image level(s) selection for a clamped lambda (the spec's d', nearest and linear mipmapping).
struct LevelPick {
  gfx::Filter filter = gfx::Filter::Nearest; // magFilter when magnified, else minFilter
  int hi = 0, lo = 0;                        // levels to filter; lo == hi when only one
  float delta = 0;                           // weight of lo
};
LevelPick pickLevels(const gfx::SamplerDesc& desc, int levels, float lambda);

// lambda_base from rho^2 (exact or llvmpipe's fast log2).
inline float lodFromRho2(float rho2, const SamplerModel& model) {
  if (!(rho2 > 0.0f)) return -INFINITY;
  return 0.5f * (model.fastLog2 ? fastLog2(rho2) : std::log2(rho2));
}

// lavapipe's AoS 8-bit fixed-point path applies (see sampler.h, unorm8Fixed).
bool unorm8PathApplies(const gfx::SamplerDesc& desc, const Texture& tex, const SamplerModel& model);
// The whole isotropic sample of (layer, st) at `lambda` on that path (sampler_unorm8.cpp).
glm::vec4 sampleUnorm8(const gfx::SamplerDesc& desc, const Texture& tex, int layer, glm::vec2 st,
                       float lambda);

} // namespace rtr::ref::detail
