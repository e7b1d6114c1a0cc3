// Anisotropic filtering for the CPU reference (implementation-defined in Vulkan): lavapipe 22.3's elliptical
// weighted average (gallivm lp_build_sample_aniso / lp_build_pmin, after Heckbert) and the spec's suggested
// probe approximation. See sampler.h for the formulas and the limits.
#include "reference/sampler.h"
#include "reference/sampler_detail.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace rtr::ref {
namespace {

constexpr int kLutSize = 1024;    // llvmpipe's WEIGHT_LUT_SIZE
constexpr float kBoxCap = 256.0f; // texels each side of the centre (the reference's limit, not lavapipe's)

glm::vec2 texels0(const Texture& tex, glm::vec2 d) {
  return {d.x * float(tex.width(0)), d.y * float(tex.height(0))};
}

// lambda of the EWA path: 0.5 log2(pmin^2) with pmin the shorter footprint axis in level-0 texels. (22.3
// intends pmin = max(pmin, pmax / maxAnisotropy) but its test is never true; see sampler.h.)
float ewaLambda(const gfx::SamplerDesc& desc, const Texture& tex, glm::vec2 dPdx, glm::vec2 dPdy,
                float bias) {
  const glm::vec2 px = texels0(tex, dPdx), py = texels0(tex, dPdy);
  const float pmin2 = std::min(px.x * px.x + px.y * px.y, py.x * py.x + py.y * py.y);
  return lodClamped(desc, 0.5f * fastLog2(pmin2), bias);
}

} // namespace

bool anisotropic(const gfx::SamplerDesc& desc) {
  return desc.anisotropy && desc.maxAnisotropy > 1.0f && !desc.unnormalizedCoordinates;
}

AnisoProbes anisoProbes(const gfx::SamplerDesc& desc, const Texture& tex, glm::vec2 dPdx, glm::vec2 dPdy) {
  AnisoProbes p;
  if (tex.levels() == 0) return p;
  const float rx = glm::length(texels0(tex, dPdx)), ry = glm::length(texels0(tex, dPdy));
  const float rmax = std::max(rx, ry), rmin = std::min(rx, ry);
  const float maxAniso = std::clamp(desc.maxAnisotropy, 1.0f, gfx::kMaxAnisotropyLimit);
  // N = min(ceil(rho_max / rho_min), maxAnisotropy); a zero rho_min (a line footprint) takes the maximum.
  const float ratio = rmin > 0.0f ? std::ceil(rmax / rmin) : maxAniso;
  p.count = std::max(1, int(std::min(ratio, std::floor(maxAniso))));
  p.lambdaBase = rmax > 0.0f ? std::log2(rmax / float(p.count)) : -INFINITY;
  p.step = rx >= ry ? dPdx : dPdy;
  return p;
}

EwaFootprint ewaFootprint(const gfx::SamplerDesc& desc, const Texture& tex, glm::vec2 st, glm::vec2 dPdx,
                          glm::vec2 dPdy, float shaderBias) {
  EwaFootprint f;
  if (tex.levels() == 0) return f;
  const float lambda = ewaLambda(desc, tex, dPdx, dPdy, shaderBias);
  // One level, lambda truncated toward zero (itrunc), clamped to the chain; no mag/min distinction.
  f.level = std::clamp(std::isfinite(lambda) ? int(lambda) : (lambda > 0 ? tex.levels() - 1 : 0), 0,
                       tex.levels() - 1);
  const float scale = std::ldexp(1.0f, -f.level);
  const glm::vec2 px = texels0(tex, dPdx) * scale, py = texels0(tex, dPdy) * scale;
  // Heckbert's ellipse with ux, vx the x derivatives of (u, v) and uy, vy the y ones, plus 1 on the
  // diagonal (the reconstruction filter's unit radius).
  const float A = py.y * py.y + px.y * px.y + 1.0f; // vx^2 + vy^2 + 1
  const float B = -2.0f * (px.x * px.y + py.x * py.y);
  const float C = px.x * px.x + py.x * py.x + 1.0f;
  const float F = A * C - B * B / 4.0f;
  const float d = 4.0f * A * C - B * B;
  const float boxU = std::min(2.0f / d * std::sqrt(d * C * F), kBoxCap);
  const float boxV = std::min(2.0f / d * std::sqrt(A * d * F), kBoxCap);
  const float texU = st.x * float(tex.width(0)) * scale - 0.5f;
  const float texV = st.y * float(tex.height(0)) * scale - 0.5f;
  f.u0 = detail::floorToInt(texU - boxU);
  f.u1 = -detail::floorToInt(-(texU + boxU)); // ceil
  f.v0 = detail::floorToInt(texV - boxV);
  f.v1 = -detail::floorToInt(-(texV + boxV));
  return f;
}

namespace {

glm::vec4 sampleEwa(const gfx::SamplerDesc& desc, const Texture& tex, int layer, glm::vec2 st, glm::vec2 dPdx,
                    glm::vec2 dPdy, float bias) {
  const EwaFootprint f = ewaFootprint(desc, tex, st, dPdx, dPdy, bias);
  const float scale = std::ldexp(1.0f, -f.level);
  const glm::vec2 px = texels0(tex, dPdx) * scale, py = texels0(tex, dPdy) * scale;
  const float A = py.y * py.y + px.y * px.y + 1.0f;
  const float B = -2.0f * (px.x * px.y + py.x * py.y);
  const float C = px.x * px.x + py.x * py.x + 1.0f;
  const float F = A * C - B * B / 4.0f;
  const float formScale = float(kLutSize - 1) / F; // q scaled so that the ellipse edge is 1023
  const float texU = st.x * float(tex.width(0)) * scale - 0.5f;
  const float texV = st.y * float(tex.height(0)) * scale - 0.5f;
  glm::vec4 sum(0.0f);
  float den = 0.0f;
  for (int32_t v = f.v0; v <= f.v1; ++v) {
    const float V = float(v) - texV;
    for (int32_t u = f.u0; u <= f.u1; ++u) {
      const float U = float(u) - texU;
      const float q = (A * U * U + B * U * V + C * V * V) * formScale;
      if (!(q < float(kLutSize))) continue; // outside the ellipse (also NaN)
      const int idx = std::max(0, int(q));  // the table index: trunc(q)
      const float w = std::exp(-2.0f * float(idx) / float(kLutSize - 1));
      sum += w * fetchTexel(desc, tex, f.level, layer, u, v); // nearest fetch of texel (u, v), wrapped
      den += w;
    }
  }
  return den > 0.0f ? sum / den : glm::vec4(0.0f);
}

glm::vec4 sampleProbes(const gfx::SamplerDesc& desc, const Texture& tex, int layer, glm::vec2 st,
                       glm::vec2 dPdx, glm::vec2 dPdy, float bias, const SamplerModel& model) {
  const AnisoProbes p = anisoProbes(desc, tex, dPdx, dPdy);
  const float lambda = lodClamped(desc, p.lambdaBase, bias);
  glm::vec4 sum(0.0f);
  for (int i = 1; i <= p.count; ++i) {
    const float k = float(i) / float(p.count + 1) - 0.5f;
    sum += sampleAtLod(desc, tex, layer, st + k * p.step, lambda, model);
  }
  return sum / float(p.count);
}

} // namespace

glm::vec4 sampleAniso(const gfx::SamplerDesc& desc, const Texture& tex, int layer, glm::vec2 st,
                      glm::vec2 dPdx, glm::vec2 dPdy, float shaderBias, const SamplerModel& model) {
  if (tex.levels() == 0) return glm::vec4(0.0f);
  if (model.aniso == AnisoMethod::Ewa) return sampleEwa(desc, tex, layer, st, dPdx, dPdy, shaderBias);
  return sampleProbes(desc, tex, layer, st, dPdx, dPdy, shaderBias, model);
}

} // namespace rtr::ref
