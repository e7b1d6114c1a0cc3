#pragma once
// Clipping of the CPU reference pipeline (note §2.3.4) in homogeneous clip space, following Mesa's draw
// module (src/gallium/auxiliary/draw/draw_pipe_clip.c) as lavapipe 22.3.6 runs it, so that new vertices
// land where lavapipe puts them before both are snapped to 1/256 px:
//
// - Six planes, no guard band, in Mesa's order: 0: x <= w, 1: x >= -w, 2: y <= w, 3: y >= -w,
//   4: z >= 0, 5: z <= w (Vulkan's half-z volume). Signed distances in float32: w - x, x + w, w - y,
//   y + w, z, w - z; >= 0 is inside.
// - A triangle with every vertex outside one plane is rejected; one with no vertex outside any plane is
//   passed unchanged; otherwise Sutherland-Hodgman runs over exactly the planes some vertex is outside
//   (ascending plane order), starting each pass at the polygon's vertex 0, and a non-finite distance
//   rejects the triangle.
// - An intersection is interpolated from the endpoint nearer the plane (Mesa: t = d * (1 / (d - d_prev))
//   and the other endpoint when t >= 0.5), as v = base + t * (other - base) per component in float32.
//   Perspective varyings use that t (linear in clip space); noperspective varyings use the t re-measured
//   in screen space on x/w (or y/w when x is equal at both ends), as Mesa does; flat varyings are not
//   interpolated: the provoking (first) input vertex's values are copied to the polygon's vertex 0, which
//   is vertex 0 of every triangle of the fan (0, i-1, i) the polygon is drawn as.
// - w <= 0: a vertex behind the eye is outside plane 4 or 5 or both side planes, so clipping removes it;
//   the pipeline still rejects any output vertex with w <= 0 (e.g. w = 0 at the origin) before dividing.
//
// Lines are clipped against all six planes as triangles are (22.3.6 has no guard band for lines: a wide
// line with both ends outside one plane is not drawn, measured); points only against z (and dropped for
// w <= 0 or a non-finite x, y), so a point whose centre is off-screen still draws its on-screen part;
// polygon mode Point clips its triangles against z only, polygon mode Line against all planes.
//
// Not implemented: user clip distances, cull distances, depth clamp (which disables the z planes).
#include "reference/pipeline.h"
#include "reference/raster.h"

#include <array>
#include <cstdint>
#include <glm/vec4.hpp>

namespace rtr::ref {

inline constexpr int kClipPlanes = 6;
inline constexpr int kMaxClipVertices = 3 + kClipPlanes; // each plane adds at most one vertex

struct ClipPolygonVertex {
  ClipVertex v;
  bool original = true; // an input vertex (not made by the clipper): see toWindow()
  bool edgeflag = true; // Mesa's per-vertex edge flag: false for a vertex where an edge leaves a plane
};

struct ClipPolygon {
  std::array<ClipPolygonVertex, kMaxClipVertices> v;
  std::array<bool, kMaxClipVertices> edge{}; // edge i (v[i] -> v[i+1]) is part of an input edge
  int count = 0;                             // 0: rejected; else >= 3, drawn as the fan (0, i-1, i)
};

inline constexpr uint32_t kAllClipPlanes = 0x3f;
inline constexpr uint32_t kDepthClipPlanes = 0x30; // planes 4, 5

// Bit p set: the position is outside plane p (lavapipe's clip mask).
uint32_t clipCodes(const glm::vec4& p);

// Clips one triangle (vertices in primitive order) against the planes in `planes` (a mask of plane bits).
// Returns the number of polygon vertices (0 = nothing left). Call only when the OR of the clip codes
// (masked) is non-zero (otherwise there is nothing to clip). Edge flags follow Mesa's do_clip_tri, for
// polygon mode Line/Point: a vertex where the polygon leaves a frustum plane gets edgeflag false (the edge
// along the plane is not drawn); one where it comes back in copies the previous vertex's flag; out.edge
// carries the input edges' flags along.
int clipTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, const VaryingLayout& layout,
                 ClipPolygon& out, uint32_t planes = kAllClipPlanes);

// Clips one line (Mesa's do_clip_line): for every plane some end is outside, t0 / t1 = the largest
// d / (d - d_other) of the ends outside it; gone when t0 + t1 >= 1 or a distance is not finite. An end
// outside some plane is replaced by base + t * (other - base) (flat varyings: the first vertex's).
// Returns false when nothing is left. a, b in primitive order; a replaced end has original = false.
bool clipLine(const ClipVertex& a, const ClipVertex& b, const VaryingLayout& layout, ClipPolygonVertex& outA,
              ClipPolygonVertex& outB);

// Perspective divide and Vulkan viewport transform of the full target (x, y offset 0, depth [0, 1]) as
// lavapipe does it: x_fb = (x * (1/w)) * (W/2) + W/2 in float32, y alike, z_fb = z * (1/w). lavapipe's
// vertex shader JIT forms the multiply-add with llvm.fmuladd (fused where the CPU has FMA) for input
// vertices, while the clipper's C code rounds the product and the sum separately for the vertices it
// makes; `fused` selects which.
struct WindowVertex {
  RasterVertex p;
  float invW = 0.0f;
};
WindowVertex toWindow(const glm::vec4& clip, bool fused, float halfWidth, float halfHeight);

// True when lavapipe on this CPU fuses the input vertices' viewport multiply-add (the CPU has FMA).
bool viewportUsesFma();

} // namespace rtr::ref
