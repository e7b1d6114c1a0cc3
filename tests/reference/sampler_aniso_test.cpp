// Anisotropic filtering: the spec's probe approximation (kSpec) and lavapipe's elliptical weighted average
// (kLavapipe) against their formulas evaluated here for 1:8 footprints.
#include "reference/sampler.h"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>

namespace rtr::ref {
namespace {

using gfx::Filter;
using gfx::MipmapMode;

// 64x64 float texture, `levels` levels; level L texel (x, y) = (f(x), 0, L, 1) with f from `columns`.
Texture makeTexture(int levels, float (*columns)(int x)) {
  TextureImage img;
  img.width = img.height = 64;
  img.format = TexelFormat::RGBA32_SFLOAT;
  for (int l = 0; l < levels; ++l) {
    const int s = 64 >> l;
    std::vector<float> f;
    for (int y = 0; y < s; ++y)
      for (int x = 0; x < s; ++x) f.insert(f.end(), {columns(x), 0.0f, float(l), 1.0f});
    MipLevel m{s, s, std::vector<uint8_t>(f.size() * 4)};
    std::memcpy(m.bytes.data(), f.data(), m.bytes.size());
    img.levels.push_back(std::move(m));
  }
  return Texture::build(img).value();
}

float constant(int) {
  return 0.625f;
}
float stripes(int x) {
  return float(x & 1);
}

gfx::SamplerDesc anisoDesc(float maxAniso) {
  gfx::SamplerDesc d;
  d.anisotropy = true;
  d.maxAnisotropy = maxAniso;
  return d;
}

TEST(SamplerAniso, ProbeCountAndLodForAOneToEightFootprint) {
  const Texture tex = makeTexture(7, constant);
  // 8 texels per pixel along x, 1 along y: rho_max / rho_min = 8.
  const glm::vec2 dx(8.0f / 64, 0), dy(0, 1.0f / 64);
  AnisoProbes p = anisoProbes(anisoDesc(16), tex, dx, dy);
  EXPECT_EQ(p.count, 8);                  // min(ceil(8 / 1), 16)
  EXPECT_NEAR(p.lambdaBase, 0.0f, 1e-6f); // log2(8 / 8)
  EXPECT_EQ(p.step, dx);
  p = anisoProbes(anisoDesc(4), tex, dx, dy);
  EXPECT_EQ(p.count, 4);                       // clamped by maxAnisotropy
  EXPECT_NEAR(p.lambdaBase, 1.0f, 1e-6f);      // log2(8 / 4)
  p = anisoProbes(anisoDesc(16), tex, dy, dx); // major axis along y now
  EXPECT_EQ(p.count, 8);
  EXPECT_EQ(p.step, dx);
}

TEST(SamplerAniso, ProbesSelectTheLevelOfRhoMaxOverN) {
  const Texture tex = makeTexture(7, constant);
  gfx::SamplerDesc d = anisoDesc(4);
  d.mipmapMode = MipmapMode::Nearest;
  const glm::vec2 dx(8.0f / 64, 0), dy(0, 1.0f / 64);
  EXPECT_EQ(textureGrad(d, tex, {0.3f, 0.3f}, dx, dy, 0, kSpec).z, 1.0f); // lambda = 1
  d.maxAnisotropy = 16;
  EXPECT_EQ(textureGrad(d, tex, {0.3f, 0.3f}, dx, dy, 0, kSpec).z, 0.0f); // lambda = 0
  // Isotropic sampling of the same footprint uses rho_max: lambda = 3.
  d.anisotropy = false;
  EXPECT_EQ(textureGrad(d, tex, {0.3f, 0.3f}, dx, dy, 0, kSpec).z, 3.0f);
}

TEST(SamplerAniso, EwaLevelAndBoundingBox) {
  const Texture tex = makeTexture(7, constant);
  const gfx::SamplerDesc d = anisoDesc(16);
  // Level: trunc(0.5 log2(pmin^2)). pmin = 1 -> 0; pmin = 2 -> 1; pmin = 3 -> 0.5 * (3 + 9/8 - 1) = 1.5625
  // -> 1.
  EXPECT_EQ(ewaFootprint(d, tex, {0.5f, 0.5f}, {8.0f / 64, 0}, {0, 1.0f / 64}).level, 0);
  EXPECT_EQ(ewaFootprint(d, tex, {0.5f, 0.5f}, {16.0f / 64, 0}, {0, 2.0f / 64}).level, 1);
  EXPECT_EQ(ewaFootprint(d, tex, {0.5f, 0.5f}, {24.0f / 64, 0}, {0, 3.0f / 64}).level, 1);
  // 1:8 at level 0 centred on texel 32 (s = 32.5/64 -> tex_u = 32): A = 0 + 1 + 1 = 2, B = 0,
  // C = 64 + 1 = 65, F = 130, d = 520; box_u = 2/d sqrt(d C F) = 8.062, box_v = 2/d sqrt(A d F) = 1.414.
  const double A = 2, C = 65, F = A * C, dd = 4 * A * C;
  const double boxU = 2 / dd * std::sqrt(dd * C * F), boxV = 2 / dd * std::sqrt(A * dd * F);
  const EwaFootprint f = ewaFootprint(d, tex, {32.5f / 64, 20.5f / 64}, {8.0f / 64, 0}, {0, 1.0f / 64});
  EXPECT_EQ(f.u0, int(std::floor(32 - boxU)));
  EXPECT_EQ(f.u1, int(std::ceil(32 + boxU)));
  EXPECT_EQ(f.v0, int(std::floor(20 - boxV)));
  EXPECT_EQ(f.v1, int(std::ceil(20 + boxV)));
  EXPECT_EQ(f.u1 - f.u0, 18);
  EXPECT_EQ(f.v1 - f.v0, 4);
}

TEST(SamplerAniso, EwaAveragesAlongTheMajorAxis) {
  const gfx::SamplerDesc d = anisoDesc(16);
  const glm::vec2 dx(8.0f / 64, 0), dy(0, 1.0f / 64), st(32.5f / 64, 20.5f / 64);
  // Normalised weights: a constant texture stays constant.
  EXPECT_NEAR(textureGrad(d, makeTexture(7, constant), st, dx, dy).x, 0.625f, 1e-6f);
  // Alternating 0/1 columns: the ellipse spans ~16 columns, so the weighted mean is near 1/2. Nearest
  // sampling of the centre texel (column 32) would give 0.
  const Texture tex = makeTexture(7, stripes);
  const float got = textureGrad(d, tex, st, dx, dy).x;
  EXPECT_NEAR(got, 0.5f, 0.05f);
  // In lavapipe 22.3 the value of maxAnisotropy (> 1) does not change the result.
  EXPECT_EQ(textureGrad(anisoDesc(2), tex, st, dx, dy).x, got);
}

} // namespace
} // namespace rtr::ref
