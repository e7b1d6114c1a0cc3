// lavapipe's 8-bit fixed-point ("AoS") texture filtering for RGBA8_UNORM (gallivm lp_bld_sample_aos.c,
// Mesa 22.3), modelled from its arithmetic: see sampler.h, unorm8Fixed.
#include "reference/sampler_detail.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace rtr::ref::detail {
namespace {

using Rgba8 = std::array<int, 4>;

Rgba8 fetch8(const gfx::SamplerDesc& desc, const Texture& tex, int level, int layer, int32_t i, int32_t j) {
  const glm::vec4 v = fetchTexel(desc, tex, level, layer, i, j); // byte * kUnorm8Scale: lround recovers it
  return {int(std::lround(v.r * 255.0f)), int(std::lround(v.g * 255.0f)), int(std::lround(v.b * 255.0f)),
          int(std::lround(v.a * 255.0f))};
}

// v0 + round_half_up(w (v1 - v0) / 256): pmulhrsw of w with (v1 - v0) << 7, then an 8-bit add.
Rgba8 lerp8(int w, const Rgba8& a, const Rgba8& b) {
  Rgba8 r;
  for (size_t c = 0; c < 4; ++c) {
    const int d = b[c] - a[c];
    r[c] = a[c] + int(std::floor((double(w) * d + 128.0) / 256.0));
  }
  return r;
}

// u * 256 rounded (to nearest even, as cvtps2dq does), minus half a texel: the integer part selects the
// taps, the low 8 bits are the weight of the second tap.
void fixedCoord(float u, int32_t& i0, int& w) {
  constexpr float kLimit = 8388608.0f; // 2^23: keep the integer conversion defined
  const float scaled = std::clamp(std::isfinite(u) ? u * 256.0f : 0.0f, -kLimit, kLimit);
  const int32_t f = int32_t(std::nearbyint(scaled)) - 128;
  i0 = f >> 8; // arithmetic shift: floor
  w = f & 255;
}

Rgba8 filter8(const gfx::SamplerDesc& desc, const Texture& tex, int level, int layer, gfx::Filter filter,
              glm::vec2 st) {
  const float u = desc.unnormalizedCoordinates ? st.x : st.x * float(tex.width(level));
  const float v = desc.unnormalizedCoordinates ? st.y : st.y * float(tex.height(level));
  if (filter ==
      gfx::Filter::Nearest) { // the SoA path's texel choice (the AoS one is the same for these modes)
    const glm::vec4 t = nearestTexel(desc, tex, level, layer, st, kLavapipe);
    return {int(std::lround(t.r * 255.0f)), int(std::lround(t.g * 255.0f)), int(std::lround(t.b * 255.0f)),
            int(std::lround(t.a * 255.0f))};
  }
  int32_t i0, j0;
  int wu, wv;
  fixedCoord(u, i0, wu);
  fixedCoord(v, j0, wv);
  const Rgba8 top =
      lerp8(wu, fetch8(desc, tex, level, layer, i0, j0), fetch8(desc, tex, level, layer, i0 + 1, j0));
  const Rgba8 bottom =
      lerp8(wu, fetch8(desc, tex, level, layer, i0, j0 + 1), fetch8(desc, tex, level, layer, i0 + 1, j0 + 1));
  return lerp8(wv, top, bottom);
}

} // namespace

bool unorm8PathApplies(const gfx::SamplerDesc& desc, const Texture& tex, const SamplerModel& model) {
  auto simple = [](gfx::AddressMode m) {
    return m == gfx::AddressMode::Repeat || m == gfx::AddressMode::ClampToEdge;
  };
  const bool linear = desc.minFilter == gfx::Filter::Linear || desc.magFilter == gfx::Filter::Linear;
  return model.unorm8Fixed && tex.format() == TexelFormat::RGBA8_UNORM && !desc.compare &&
         !anisotropic(desc) && simple(desc.addressU) && simple(desc.addressV) && !(tex.cube() && linear);
}

glm::vec4 sampleUnorm8(const gfx::SamplerDesc& desc, const Texture& tex, int layer, glm::vec2 st,
                       float lambda) {
  const LevelPick p = pickLevels(desc, tex.levels(), lambda);
  Rgba8 c = filter8(desc, tex, p.hi, layer, p.filter, st);
  if (p.lo != p.hi) {
    const int w = int(p.delta * 256.0f); // FPToSI: truncation; 0 skips the second level
    if (w > 0) c = lerp8(w, c, filter8(desc, tex, p.lo, layer, p.filter, st));
  }
  return glm::vec4(float(c[0]), float(c[1]), float(c[2]), float(c[3])) * kUnorm8Scale; // as a fetch
}

} // namespace rtr::ref::detail
