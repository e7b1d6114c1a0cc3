#pragma once
// Attribute interpolation of triangles as lavapipe 22.3.6 (llvmpipe) computes it, so that a varying that
// lands exactly on a texel edge (a nearest-filter tie) or a threshold rounds the same way on both backends
// at any image size.
//
// llvmpipe does not interpolate with barycentrics. Its setup (lp_state_setup.c) builds, in float32 from
// the float (unsnapped) window positions of the three vertices in setup order, one plane per attribute
// relative to the framebuffer origin:
//   dxy01 = p0 - p1, dxy20 = p2 - p0, ooa = 1 / (dx01 dy20 - dy01 dx20), d..o = d.. * ooa
//   dadx = (a0 - a1) dy20o - (a2 - a0) dy01o,  dady = (a2 - a0) dx01o - (a0 - a1) dx20o
//   a0'  = a0 - (dadx (x0 - c) + dady (y0 - c))     c = 0.5 at one sample, 0 when multisampled
// each operation rounded on its own (plain fmul/fsub, never contracted). Perspective-correct attributes
// are premultiplied by the vertex's 1/w first. The fragment shader (lp_bld_interp.c) evaluates
//   a = fmuladd(dady, y, fmuladd(dadx, x, a0'))       x, y the pixel's integer coordinates (+ 0.5 when
//                                                     multisampled, where c was 0)
// which LLVM fuses into FMAs on a CPU that has them (ref::viewportUsesFma()), and for perspective
// attributes multiplies by 1 / w, w being the same plane evaluation of the vertices' 1/w.
// Setup order: the primitive's vertices (v0, v1, v2) for a positive (counter-clockwise) snapped area,
// (v0, v2, v1) otherwise (lp_setup_tri.c with the first vertex provoking, as Vulkan's default). The order
// matters: the plane is anchored at the first setup vertex.
//
// Depth follows the same plane (position z), evaluated per sample at 4 samples (x + sample offset), so a
// depth tie between two surfaces (a cube standing on the ground) resolves as on lavapipe.
// Limits: triangles only (lines and points keep the reference's exact barycentrics, see fragments.cpp);
// centre interpolation only (no centroid or sample qualifiers, which the reference does not implement);
// a triangle whose float determinant is 0 or not finite though its snapped area is not (a sliver far
// from the origin) has no planes and falls back to barycentrics (llvmpipe would produce inf/NaN there).
#include "reference/pipeline.h"
#include "reference/raster.h"

#include <array>

namespace rtr::ref {

struct AttributePlanes {
  bool valid = false;
  bool fused = false;  // evaluate with FMA (as LLVM does on an FMA CPU)
  float centre = 0.0f; // added to the pixel's integer coordinates: 0 at one sample, 0.5 multisampled
  float w0 = 0, dwdx = 0, dwdy = 0; // the plane of the vertices' 1/w
  float z0 = 0, dzdx = 0, dzdy = 0; // the plane of the vertices' framebuffer z (depth)
  std::array<float, kMaxVaryings> a0{}, dadx{}, dady{};
};

// Builds the planes of `layout`'s varyings. `pos`, `invW` and `varyings` are per primitive vertex
// (primitive order); `order` is TriangleSetup::order (setup order). Flat varyings get a0 = the provoking
// vertex's value and zero gradients.
// `pos` carries x, y and the framebuffer z of each vertex.
void setupPlanes(const std::array<RasterVertex, 3>& pos, const std::array<float, 3>& invW,
                 const std::array<std::array<float, kMaxVaryings>, 3>& varyings, const VaryingLayout& layout,
                 const std::array<int, 3>& order, bool multisampled, bool fused, AttributePlanes& out);

// The varyings at pixel (x, y) (its integer coordinates; the centre offset is in the planes).
// Depth at sample offset (sx, sy) of pixel (x, y) (pixels; the sample's position inside the pixel, used
// when multisampled; at one sample the centre is in the plane): llvmpipe's per-sample z for the depth test.
float evaluateDepth(const AttributePlanes& p, int32_t x, int32_t y, float sx, float sy);

void evaluatePlanes(const AttributePlanes& p, const VaryingLayout& layout, int32_t x, int32_t y,
                    std::array<float, kMaxVaryings>& out);

} // namespace rtr::ref
