// Cube-map sampling against the spec's face selection table and edge rules worked by hand here.
#include "reference/sampler.h"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>

namespace rtr::ref {
namespace {

using gfx::Filter;
using gfx::MipmapMode;

// Cube with n x n faces and `levels` levels; texel (x, y) of face f at level L has
// r = f * 100 + y * 10 + x, g = L.
Texture makeCube(int n, int levels) {
  TextureImage img;
  img.width = img.height = n;
  img.format = TexelFormat::RGBA32_SFLOAT;
  img.layers = 6;
  img.cube = true;
  for (int l = 0; l < levels; ++l) {
    const int s = std::max(1, n >> l);
    std::vector<float> f;
    for (int face = 0; face < 6; ++face)
      for (int y = 0; y < s; ++y)
        for (int x = 0; x < s; ++x) f.insert(f.end(), {float(face * 100 + y * 10 + x), float(l), 0.0f, 1.0f});
    MipLevel m{s, s, std::vector<uint8_t>(f.size() * 4)};
    std::memcpy(m.bytes.data(), f.data(), m.bytes.size());
    img.levels.push_back(std::move(m));
  }
  return Texture::build(img).value();
}

float code(int face, int x, int y) {
  return float(face * 100 + y * 10 + x);
}

TEST(SamplerCube, FaceSelectionForTheSixAxesAndOffAxis) {
  struct Case {
    glm::vec3 dir;
    int face;
    float s, t;
  };
  // Spec table: +X sc=-rz tc=-ry; -X sc=+rz tc=-ry; +Y sc=+rx tc=+rz; -Y sc=+rx tc=-rz; +Z sc=+rx tc=-ry;
  // -Z sc=-rx tc=-ry; s = sc / (2|ma|) + 1/2. Off-axis direction (a, b, c) = (0.25, -0.5) on the minor axes.
  const Case cases[] = {
      {{1, 0, 0}, 0, 0.5f, 0.5f},         {{-1, 0, 0}, 1, 0.5f, 0.5f}, {{0, 1, 0}, 2, 0.5f, 0.5f},
      {{0, -1, 0}, 3, 0.5f, 0.5f},        {{0, 0, 1}, 4, 0.5f, 0.5f},  {{0, 0, -1}, 5, 0.5f, 0.5f},
      {{2, 1, -0.5f}, 0, 0.625f, 0.25f},  // sc = 0.5, tc = -1, |ma| = 2
      {{-2, 1, -0.5f}, 1, 0.375f, 0.25f}, // sc = -0.5, tc = -1
      {{0.5f, 2, -1}, 2, 0.625f, 0.25f},  // sc = 0.5, tc = -1
      {{0.5f, -2, -1}, 3, 0.625f, 0.75f}, // sc = 0.5, tc = 1
      {{0.5f, 1, 2}, 4, 0.625f, 0.25f},   // sc = 0.5, tc = -1
      {{0.5f, 1, -2}, 5, 0.375f, 0.25f},  // sc = -0.5, tc = -1
      {{1, 1, 0}, 2, 1.0f, 0.5f},         // tie |x| = |y|: y (llvmpipe); sc = rx = 1, tc = rz = 0
      {{1, 1, 1}, 4, 1.0f, 0.0f},         // three-way tie: z; sc = rx = 1, tc = -ry = -1
  };
  for (const Case& c : cases) {
    const CubeCoord got = cubeFace(c.dir);
    EXPECT_EQ(got.face, c.face) << c.dir.x << " " << c.dir.y << " " << c.dir.z;
    EXPECT_NEAR(got.s, c.s, 1e-6f) << "face " << c.face;
    EXPECT_NEAR(got.t, c.t, 1e-6f) << "face " << c.face;
  }
}

TEST(SamplerCube, TexelsBeyondAnEdgeComeFromTheAdjacentFace) {
  const Texture tex = makeCube(4, 1);
  // +X, s = 0 edge: sc = -1 -> rz = +1 -> +Z face, where sc = rx = 1 (right column) and tc = -ry as on +X:
  // texel (-1, j) of +X is (3, j) of +Z.
  for (int j = 0; j < 4; ++j) EXPECT_EQ(cubeTexel(tex, 0, 0, -1, j).r, code(4, 3, j)) << j;
  // +X, t = 0 edge: tc = -1 -> ry = +1 -> +Y face with sc = rx = 1 (column 3), tc = rz = -sc_X: row 3 - i.
  for (int i = 0; i < 4; ++i) EXPECT_EQ(cubeTexel(tex, 0, 0, i, -1).r, code(2, 3, 3 - i)) << i;
  // +Z, s = 1 edge (i = 4): rx = +1 -> +X face, sc = -rz = -1 (column 0), same row.
  for (int j = 0; j < 4; ++j) EXPECT_EQ(cubeTexel(tex, 0, 4, 4, j).r, code(0, 0, j)) << j;
  // -Y, t = 1 edge (j = 4): tc = -rz = 1 -> rz = -1 -> -Z face; sc_-Z = -rx = -sc_-Y, tc = -ry = 1: row 3.
  for (int i = 0; i < 4; ++i) EXPECT_EQ(cubeTexel(tex, 0, 3, i, 4).r, code(5, 3 - i, 3)) << i;
  bool corner = false;
  cubeTexel(tex, 0, 0, -1, -1, &corner);
  EXPECT_TRUE(corner);
}

TEST(SamplerCube, LinearFilterAcrossEdgeAndCorner) {
  const Texture tex = makeCube(4, 1);
  gfx::SamplerDesc d; // linear
  // +X at s = 0.25/4 (u - 0.5 = -0.25: taps -1 with weight 0.25, from +Z column 3, and 0 with 0.75) and
  // t = 1.5/4 (v - 0.5 = 1: row 1 only).
  {
    const float s = 0.25f / 4.0f, t = 1.5f / 4.0f;
    const glm::vec3 dir(1.0f, -(2.0f * t - 1.0f), -(2.0f * s - 1.0f)); // +X: sc = -rz, tc = -ry
    const float want = 0.25f * code(4, 3, 1) + 0.75f * code(0, 0, 1);
    EXPECT_NEAR(textureCubeLod(d, tex, dir, 0.0f).r, want, 1e-3f);
  }
  // Corner: s = t = 0.25/4 on +X: taps (-1,-1) corner (weight 1/16), (0,-1) from +Y (3,3) and (-1,0) from
  // +Z (3,0) (3/16 each), (0,0) of +X (9/16); the corner tap is the mean of the other three.
  {
    const float s = 0.25f / 4.0f, t = 0.25f / 4.0f;
    const glm::vec3 dir(1.0f, -(2.0f * t - 1.0f), -(2.0f * s - 1.0f));
    const float y = code(2, 3, 3), z = code(4, 3, 0), x = code(0, 0, 0);
    const float want = (1.0f / 16) * (x + y + z) / 3.0f + (3.0f / 16) * y + (3.0f / 16) * z + (9.0f / 16) * x;
    EXPECT_NEAR(textureCubeLod(d, tex, dir, 0.0f).r, want, 1e-3f);
  }
}

TEST(SamplerCube, LodFromDirectionDerivatives) {
  const Texture tex = makeCube(16, 5);
  gfx::SamplerDesc d;
  d.magFilter = d.minFilter = Filter::Nearest;
  d.mipmapMode = MipmapMode::Nearest;
  // +Z centre: sc = rx, ma = 1 -> ds/dx = drx / 2; rho = 16 * delta / 2. delta = 2^(k+1)/16 -> lambda = k.
  for (int k = 0; k <= 4; ++k) {
    const float delta = std::exp2(float(k + 1)) / 16.0f;
    const Quad3 q = {glm::vec3(0, 0, 1), glm::vec3(delta, 0, 1), glm::vec3(0, delta, 1),
                     glm::vec3(delta, delta, 1)};
    EXPECT_NEAR(cubeLodBase(tex, q[0], q[1] - q[0], q[2] - q[0], kSpec), float(k), 1e-5f);
    EXPECT_EQ(sampleCubeQuad(d, tex, q)[0].g, float(k)) << "level for lambda " << k;
  }
  // Off centre, derivative along the major axis only: at (0.5, 0, 1), dPdx = (0, 0, delta):
  // ds/dx = (0 - 0.5 * delta / 1) / 2 = -delta / 4 -> rho = 16 * delta / 4.
  const float delta = 0.5f;
  EXPECT_NEAR(cubeLodBase(tex, {0.5f, 0, 1}, {0, 0, delta}, {0, 0, 0}, kSpec),
              std::log2(16.0f * delta / 4.0f), 1e-5f);
}

} // namespace
} // namespace rtr::ref
