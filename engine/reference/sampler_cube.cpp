// Cube-map sampling for the CPU reference: the spec's face selection table, seamless edge and corner
// handling, and llvmpipe's per-pixel cube LOD (see sampler.h).
#include "reference/sampler.h"
#include "reference/sampler_detail.h"

#include <algorithm>
#include <cmath>

namespace rtr::ref {
namespace {

// Which direction component becomes sc, tc and ma on each face, and the signs (the spec's table):
//   +X: sc = -rz, tc = -ry, ma = rx     -X: sc = +rz, tc = -ry, ma = rx
//   +Y: sc = +rx, tc = +rz, ma = ry     -Y: sc = +rx, tc = -rz, ma = ry
//   +Z: sc = +rx, tc = -ry, ma = rz     -Z: sc = -rx, tc = -ry, ma = rz
struct FaceAxes {
  int s, t, m;
  float ss, st;
};
constexpr FaceAxes kFaces[6] = {{2, 1, 0, -1, -1}, {2, 1, 0, 1, -1}, {0, 2, 1, 1, 1},
                                {0, 2, 1, 1, -1},  {0, 1, 2, 1, -1}, {0, 1, 2, -1, -1}};

// The unit-major-axis direction through face coordinates (s, t) of `face` (the table inverted).
glm::vec3 faceDirection(int face, float s, float t) {
  const FaceAxes& a = kFaces[face];
  glm::vec3 d(0.0f);
  d[a.m] = (face & 1) ? -1.0f : 1.0f;
  d[a.s] = (2.0f * s - 1.0f) / a.ss;
  d[a.t] = (2.0f * t - 1.0f) / a.st;
  return d;
}

} // namespace

CubeCoord cubeFace(glm::vec3 dir) {
  const float as = std::fabs(dir.x), at = std::fabs(dir.y), ar = std::fabs(dir.z);
  // llvmpipe's tie rule: x only when |x| > |y|; z when |z| >= max(|x|, |y|).
  const int axis = ar >= std::max(as, at) ? 2 : (as > at ? 0 : 1);
  const bool negative = std::signbit(dir[axis]);
  CubeCoord c;
  c.face = axis * 2 + (negative ? 1 : 0);
  const FaceAxes& a = kFaces[c.face];
  c.ma = dir[a.m];
  c.sc = a.ss * dir[a.s];
  c.tc = a.st * dir[a.t];
  const float half = std::fabs(c.ma) > 0.0f ? 0.5f / std::fabs(c.ma) : 0.0f;
  c.s = c.sc * half + 0.5f;
  c.t = c.tc * half + 0.5f;
  return c;
}

glm::vec4 cubeTexel(const Texture& tex, int level, int face, int32_t i, int32_t j, bool* corner) {
  const int32_t n = tex.width(level);
  const bool outI = i < 0 || i >= n, outJ = j < 0 || j >= n;
  if (corner) *corner = outI && outJ;
  if (!outI && !outJ) return tex.texel(level, face, i, j);
  if (outI && outJ) return glm::vec4(0.0f);
  // One texel beyond an edge: its centre's direction lies in the adjacent face (its axis magnitude is
  // 1 + 1/n > 1); that face's texel under the projected centre is the edge texel the spec names.
  const float s = (float(std::clamp(i, -1, n)) + 0.5f) / float(n);
  const float t = (float(std::clamp(j, -1, n)) + 0.5f) / float(n);
  const CubeCoord c = cubeFace(faceDirection(face, s, t));
  const int32_t x = std::clamp(detail::floorToInt(c.s * float(n)), 0, n - 1);
  const int32_t y = std::clamp(detail::floorToInt(c.t * float(n)), 0, n - 1);
  return tex.texel(level, c.face, x, y);
}

glm::vec4 filterCubeLevel(const gfx::SamplerDesc&, const Texture& tex, int level, gfx::Filter filter,
                          const CubeCoord& c) {
  const int32_t n = tex.width(level);
  const float u = std::max(c.s, 0.0f) * float(n), v = std::max(c.t, 0.0f) * float(n);
  if (filter == gfx::Filter::Nearest)
    return tex.texel(level, c.face, std::clamp(detail::floorToInt(u), 0, n - 1),
                     std::clamp(detail::floorToInt(v), 0, n - 1));
  const int32_t i0 = detail::floorToInt(u - 0.5f), j0 = detail::floorToInt(v - 0.5f);
  const float a = detail::fracSafe(u - 0.5f), b = detail::fracSafe(v - 0.5f);
  glm::vec4 t[4];
  bool corner[4];
  for (int k = 0; k < 4; ++k) t[k] = cubeTexel(tex, level, c.face, i0 + (k & 1), j0 + (k >> 1), &corner[k]);
  for (int k = 0; k < 4; ++k)
    if (corner[k]) t[k] = (t[(k + 1) % 4] + t[(k + 2) % 4] + t[(k + 3) % 4]) / 3.0f; // at most one corner tap
  return (1 - a) * (1 - b) * t[0] + a * (1 - b) * t[1] + (1 - a) * b * t[2] + a * b * t[3];
}

float cubeLodBase(const Texture& tex, glm::vec3 dir, glm::vec3 dPdx, glm::vec3 dPdy,
                  const SamplerModel& model) {
  if (tex.levels() == 0) return -INFINITY;
  const CubeCoord c = cubeFace(dir);
  if (!(std::fabs(c.ma) > 0.0f)) return -INFINITY;
  const FaceAxes& a = kFaces[c.face];
  const float n = float(tex.width(0));
  // d(sc / |ma|) / 2 = (dsc - sc dma / ma) / (2 |ma|): the derivative of the face coordinate.
  auto faceDeriv = [&](const glm::vec3& d, glm::vec2& out) {
    const float dma = d[a.m], dsc = a.ss * d[a.s], dtc = a.st * d[a.t];
    const float k = 0.5f / std::fabs(c.ma);
    out = glm::vec2((dsc - c.sc * dma / c.ma) * k, (dtc - c.tc * dma / c.ma) * k) * n;
  };
  glm::vec2 px, py;
  faceDeriv(dPdx, px);
  faceDeriv(dPdy, py);
  const float rho2 = std::max(px.x * px.x + px.y * px.y, py.x * py.x + py.y * py.y);
  if (!std::isfinite(rho2)) return -INFINITY;
  return detail::lodFromRho2(rho2, model);
}

glm::vec4 sampleCubeAtLod(const gfx::SamplerDesc& desc, const Texture& tex, glm::vec3 dir, float lambda) {
  if (tex.levels() == 0 || !tex.cube()) return glm::vec4(0.0f);
  const CubeCoord c = cubeFace(dir);
  const detail::LevelPick p = detail::pickLevels(desc, tex.levels(), lambda);
  const glm::vec4 hi = filterCubeLevel(desc, tex, p.hi, p.filter, c);
  if (p.lo == p.hi || p.delta == 0.0f) return hi;
  return detail::mix(hi, filterCubeLevel(desc, tex, p.lo, p.filter, c), p.delta);
}

QuadColor sampleCubeQuad(const gfx::SamplerDesc& desc, const Texture& tex, const Quad3& dir, float shaderBias,
                         const SamplerModel& model) {
  // Coarse derivatives of the direction, but face, sc, tc, ma per pixel: each pixel gets its own lambda
  // (llvmpipe uses per-pixel LOD for cube maps with mipmapping).
  const glm::vec3 dx = dir[1] - dir[0], dy = dir[2] - dir[0];
  QuadColor out{};
  for (size_t i = 0; i < 4; ++i)
    out[i] = sampleCubeAtLod(desc, tex, dir[i],
                             lodClamped(desc, cubeLodBase(tex, dir[i], dx, dy, model), shaderBias));
  return out;
}

glm::vec4 textureCubeLod(const gfx::SamplerDesc& desc, const Texture& tex, glm::vec3 dir, float lod) {
  return sampleCubeAtLod(desc, tex, dir, lodClamped(desc, lod));
}

glm::vec4 textureCubeGrad(const gfx::SamplerDesc& desc, const Texture& tex, glm::vec3 dir, glm::vec3 dPdx,
                          glm::vec3 dPdy, const SamplerModel& model) {
  return sampleCubeAtLod(desc, tex, dir, lodClamped(desc, cubeLodBase(tex, dir, dPdx, dPdy, model)));
}

} // namespace rtr::ref
