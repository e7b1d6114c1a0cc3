#pragma once
// CPU reference texture sampling (note §6.2): texel fetch and filtering of 2D, 2D-array and cube textures
// as the Vulkan 1.3 specification writes them ("Texel Input Operations", "Image Operations": Wrapping
// Operation, Texel Coordinate Selection, Texel Filtering, Level-of-Detail Operation, Image Level(s)
// Selection, Cube Map Face Selection and Edge Handling, Texel Anisotropic Filtering), on gfx::SamplerDesc and
// a ref::Texture. Pure functions, thread-safe; the reference fragment stage calls them per 2x2 quad.
//
//   corresponder   u = s * width_d, v = t * height_d (normalized); u = s, v = t (unnormalizedCoordinates)
//   wrap           per address mode on integer texel coordinates (wrapTexel), then the border colour
//   nearest        i = floor(u), j = floor(v)
//   linear         i0 = floor(u - 0.5), i1 = i0 + 1, alpha = frac(u - 0.5) (texel centres at half integers)
//   LOD            rho^2 = max(dudx^2 + dvdx^2, dudy^2 + dvdy^2) in level-0 texels (the spec's rho_max,
//                  squared), lambda_base = 0.5 log2(rho^2), lambda = clamp(lambda_base + bias_sampler +
//                  bias_shader, minLod, maxLod); lambda <= 0: magnification (magFilter), else minification
//                  (minFilter)
//   levels         d' = clamp(lambda, 0, q); mipmapping nearest: d = ceil(d' + 0.5) - 1; linear: between
//                  floor(d') and floor(d') + 1 (clamped to q) by frac(d')
//   arrays         layer = clamp(roundEven(r), 0, layers - 1)
//   cube maps      face by the major axis (ties: z over y over x, as llvmpipe), (sc, tc, ma) from the spec's
//                  table, s = sc / (2|ma|) + 1/2; seamless: linear taps beyond a face edge come from the
//                  adjacent face, the tap beyond a corner is the average of the other three taps. LOD per
//                  pixel from the quad's direction derivatives, ds/dx = (dsc/dx - sc (dma/dx) / ma) / (2|ma|)
//                  (llvmpipe's lp_build_cube_lookup), rho and lambda as above with the face size.
//   compare        per texel before filtering: 1 if (Dref op texel.r) else 0 (compareOp), then filtered
//
// SamplerModel picks between the spec's exact arithmetic and what lavapipe 22.3.6 (llvmpipe's gallivm
// sampler at its default GALLIVM_PERF, i.e. rho_approx and brilinear both off, quad LOD and AoS on) does:
//   fastLog2     lambda_base = 0.5 * fastlog2(rho^2), fastlog2(m 2^e) = e + (m - 1) for m in [1, 2): exact at
//                powers of two, up to 0.086 low between them (lambda up to 0.043 low). llvmpipe uses it
//                whenever a bias, a LOD clamp (minLod > 0 or maxLod < 14) or linear mipmapping is active;
//                its other path (nearest mipmapping, no bias, no clamp) rounds log2 exactly, which equals
//                round(fastlog2 / 2) except at exact ties. So the model applies it always.
//   unorm8Fixed  lavapipe filters RGBA8_UNORM textures in 8.8 fixed point (lp_bld_sample_aos.c) when no
//                compare, no anisotropy, address modes repeat/clamp-to-edge on u and v and not a cube with
//                linear filtering: coordinates u * 256 rounded to an integer, weights = its low 8 bits (of
//                256), every lerp v0 + floor((w (v1 - v0) + 128) / 256) on bytes (pmulhrsw), the mip lerp
//                weight trunc(frac(lambda) * 256); result byte / 255. Off (kSpec): float math, which differs
//                by up to about 1/255 (bilinear) to 2/255 (trilinear) per channel.
//   aniso        Ewa (lavapipe): anisotropyEnable with maxAnisotropy > 1 replaces min/mag/mipmap filtering by
//                Heckbert's elliptical weighted average: one level, trunc(lambda) from
//                lambda = 0.5 log2(min(|Px|^2, |Py|^2)); the ellipse A U^2 + B U V + C V^2 = F with
//                A = vx^2 + vy^2 + 1, B = -2 (ux vx + uy vy), C = ux^2 + uy^2 + 1 in that level's texels,
//                every texel centre of its bounding box inside weighted exp(-2 q / F) (llvmpipe's
//                1024-entry table, index trunc(1023 q / F)), nearest fetches. In 22.3 the maxAnisotropy
//                value itself has no effect (its clamp compares pmin^2 > pmin^2 * maxAniso^2, never true);
//                the model follows that. Limit: the bounding box is capped at 256 texels each side of the
//                centre (lavapipe has no cap). Probes (kSpec): the spec's suggested approximation,
//                rho_max, rho_min from |Px|, |Py|, N = min(ceil(rho_max / rho_min), maxAnisotropy),
//                lambda = log2(rho_max / N), N probes at (i / (N + 1) - 1/2) along the major axis,
//                each filtered with the sampler's min filter and mipmap mode.
//
//   lavapipeWrap the nearest filter's texel index per address mode as llvmpipe computes it in float32
//                (lp_build_sample_wrap_nearest), which differs from the spec's floor-then-wrap only where
//                the scaled coordinate is exactly a texel edge: repeat s * size floored, masked (power-of-two
//                sizes) or frac(s) * size truncated (others); clamp-to-edge s * size truncated, clamped;
//                clamp-to-border floored; mirrored-repeat mirrored in normalized space first,
//                |2 (s/2 - roundEven(s/2))| * size truncated, clamped to size - 1 (so an edge in a mirrored
//                copy goes to the texel the spec's floor would not pick); mirror-clamp-to-edge |s * size|
//                truncated, clamped. Off (kSpec): floor(u), then wrapTexel.
//
// Limits (not implemented): 1D/3D images and cube arrays, the 8-bit path for cube maps (lavapipe takes it
// for RGBA8_UNORM cubes with nearest filters; only their mip lerp would round differently), texel offsets,
// gather, LOD queries, min/max reduction modes, anisotropic filtering for cube maps and for textureLod
// (isotropic there), depth compare on cube maps, the device's maxSamplerLodBias clamp, image-view base level
// / minLod, non-seamless cube maps, and lavapipe's reduced sub-texel precision in its float path (it has
// 32-bit float coordinates like this code). Border colours: the integer variants read as their float
// counterparts (no integer formats here). Unnormalized coordinates sample level 0 with magFilter; the spec's
// restrictions (clamp address modes, min == mag filter, no mips, no arrays/cubes, no anisotropy, no compare)
// are the caller's: unnormalizedAllowed() checks them.
#include "gfx/sampler_desc.h"
#include "reference/texture.h"

#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace rtr::ref {

enum class AnisoMethod : uint8_t { Ewa, Probes };

struct SamplerModel {
  bool fastLog2 = true;
  bool unorm8Fixed = true;
  AnisoMethod aniso = AnisoMethod::Ewa;
  bool lavapipeWrap = true;
};
inline constexpr SamplerModel kLavapipe{};
inline constexpr SamplerModel kSpec{false, false, AnisoMethod::Probes, false};

using Quad2 = std::array<glm::vec2, 4>; // per pixel of a 2x2 quad: (x + (i & 1), y + (i >> 1))
using Quad3 = std::array<glm::vec3, 4>;
using QuadColor = std::array<glm::vec4, 4>;

// The spec's wrapping of one integer texel coordinate for a level of `size` texels. In [0, size) except for
// ClampToBorder, which may return -1 or size (meaning: border colour).
int32_t wrapTexel(gfx::AddressMode mode, int32_t i, int32_t size);

// The sampler's border colour as float RGBA (integer variants as their float twins, FloatCustom from
// customBorderColor).
glm::vec4 borderColor(const gfx::SamplerDesc& desc);

// llvmpipe's lp_build_fast_log2: e + (m - 1) for x = m 2^e, m in [1, 2); x <= 0 gives -inf.
float fastLog2(float x);

// True when `desc` meets the spec's restrictions for unnormalizedCoordinates on a 2D, one-layer texture.
bool unnormalizedAllowed(const gfx::SamplerDesc& desc, const Texture& tex);

// One texel of (level, layer) after wrapping (i, j); the border colour where ClampToBorder leaves it.
glm::vec4 fetchTexel(const gfx::SamplerDesc& desc, const Texture& tex, int level, int layer, int32_t i,
                     int32_t j);

// Filter one level at (s, t) with `filter` (Texel Filtering; no LOD involved).
glm::vec4 filterLevel(const gfx::SamplerDesc& desc, const Texture& tex, int level, int layer,
                      gfx::Filter filter, glm::vec2 st, const SamplerModel& model = kLavapipe);

// lambda_base from the normalized-coordinate derivatives scaled to level-0 texels; -inf when all are 0.
float lodBase(const Texture& tex, glm::vec2 dSdx, glm::vec2 dSdy, const SamplerModel& model = kLavapipe);

// lambda = clamp(lambda_base + sampler bias + shader bias, minLod, maxLod); NaN becomes minLod.
float lodClamped(const gfx::SamplerDesc& desc, float lambdaBase, float shaderBias = 0.0f);

// Sample (s, t) of `layer` at an already clamped lambda: magnification / minification choice, level
// selection by the mipmap mode, filtering of one or two levels (isotropic).
glm::vec4 sampleAtLod(const gfx::SamplerDesc& desc, const Texture& tex, int layer, glm::vec2 st, float lambda,
                      const SamplerModel& model = kLavapipe);

// The array layer for coordinate r: clamp(roundEven(r), 0, layers - 1).
int arrayLayer(const Texture& tex, float r);

// GLSL texture(sampler2D, st[, bias]) for one 2x2 quad: derivatives are the quad's coarse differences
// (quadDfdx / quadDfdy in reference/pipeline.h), so all four pixels share one lambda.
QuadColor sampleQuad(const gfx::SamplerDesc& desc, const Texture& tex, const Quad2& st,
                     float shaderBias = 0.0f, const SamplerModel& model = kLavapipe);
// texture(sampler2DArray, (s, t, r)[, bias]): the layer per pixel from r, the LOD from (s, t).
QuadColor sampleQuadArray(const gfx::SamplerDesc& desc, const Texture& tex, const Quad3& str,
                          float shaderBias = 0.0f, const SamplerModel& model = kLavapipe);
// textureLod: lambda_base is `lod` (sampler bias and clamps still apply); isotropic.
glm::vec4 textureLod(const gfx::SamplerDesc& desc, const Texture& tex, glm::vec2 st, float lod, int layer = 0,
                     const SamplerModel& model = kLavapipe);
// The same as textureLod on layer 0 (the name the reference's lit shaders use).
inline glm::vec4 sampleLod(const gfx::SamplerDesc& desc, const Texture& tex, glm::vec2 st, float lod,
                           const SamplerModel& model = kLavapipe) {
  return textureLod(desc, tex, st, lod, 0, model);
}
// textureGrad: explicit derivatives of (s, t) along x and y.
glm::vec4 textureGrad(const gfx::SamplerDesc& desc, const Texture& tex, glm::vec2 st, glm::vec2 dPdx,
                      glm::vec2 dPdy, int layer = 0, const SamplerModel& model = kLavapipe);
// texelFetch: no sampler; (0, 0, 0, 0) outside the level or layer (robust image access).
glm::vec4 texelFetch(const Texture& tex, int level, glm::ivec2 p, int layer = 0);
// textureSize: the level's width and height; (0, 0) for a level that does not exist.
glm::ivec2 textureSize(const Texture& tex, int level);

// Depth compare (sampler2DShadow): per pixel 0..1, compareOp applied to (dref, texel.r) before filtering.
// Without desc.compare the texels' red channel is filtered as is.
std::array<float, 4> sampleQuadShadow(const gfx::SamplerDesc& desc, const Texture& tex, const Quad2& st,
                                      const std::array<float, 4>& dref, float shaderBias = 0.0f,
                                      const SamplerModel& model = kLavapipe);
bool compareDepth(gfx::CompareOp op, float dref, float texel);

// Cube maps (tex.cube()). Face order +X, -X, +Y, -Y, +Z, -Z.
struct CubeCoord {
  int face = 0;
  float s = 0.5f, t = 0.5f; // face coordinates in [0, 1]
  float sc = 0, tc = 0, ma = 1;
};
CubeCoord cubeFace(glm::vec3 dir);
// Texel (i, j) of `face` at `level` with seamless edge handling: (i, j) may be one texel outside the face
// on one axis (the adjacent face's texel); outside on both (a corner) sets *corner and returns 0, the
// filter then substitutes the mean of its other three taps.
glm::vec4 cubeTexel(const Texture& tex, int level, int face, int32_t i, int32_t j, bool* corner = nullptr);
glm::vec4 filterCubeLevel(const gfx::SamplerDesc& desc, const Texture& tex, int level, gfx::Filter filter,
                          const CubeCoord& c);
// lambda_base of a cube lookup from the direction's derivatives (llvmpipe's per-pixel rule above).
float cubeLodBase(const Texture& tex, glm::vec3 dir, glm::vec3 dPdx, glm::vec3 dPdy,
                  const SamplerModel& model = kLavapipe);
glm::vec4 sampleCubeAtLod(const gfx::SamplerDesc& desc, const Texture& tex, glm::vec3 dir, float lambda);
QuadColor sampleCubeQuad(const gfx::SamplerDesc& desc, const Texture& tex, const Quad3& dir,
                         float shaderBias = 0.0f, const SamplerModel& model = kLavapipe);
glm::vec4 textureCubeLod(const gfx::SamplerDesc& desc, const Texture& tex, glm::vec3 dir, float lod);
glm::vec4 textureCubeGrad(const gfx::SamplerDesc& desc, const Texture& tex, glm::vec3 dir, glm::vec3 dPdx,
                          glm::vec3 dPdy, const SamplerModel& model = kLavapipe);

// Anisotropic filtering (see the file comment). True when the sampler filters anisotropically.
bool anisotropic(const gfx::SamplerDesc& desc);
struct AnisoProbes {
  int count = 1;        // N
  float lambdaBase = 0; // log2(rho_max / N), before bias and clamps
  glm::vec2 step{0.0f}; // the major-axis derivative (dPdx or dPdy) in normalized coordinates
};
AnisoProbes anisoProbes(const gfx::SamplerDesc& desc, const Texture& tex, glm::vec2 dPdx, glm::vec2 dPdy);
struct EwaFootprint {
  int level = 0;
  int u0 = 0, u1 = 0, v0 = 0, v1 = 0; // the bounding box, inclusive texel indices of `level`
};
EwaFootprint ewaFootprint(const gfx::SamplerDesc& desc, const Texture& tex, glm::vec2 st, glm::vec2 dPdx,
                          glm::vec2 dPdy, float shaderBias = 0.0f);
glm::vec4 sampleAniso(const gfx::SamplerDesc& desc, const Texture& tex, int layer, glm::vec2 st,
                      glm::vec2 dPdx, glm::vec2 dPdy, float shaderBias, const SamplerModel& model);

} // namespace rtr::ref
