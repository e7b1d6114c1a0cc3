#pragma once
// Line and point rasterization of the CPU reference pipeline (note §2.4), as lavapipe 22.3.6 (llvmpipe's
// lp_setup_line.c / lp_setup_point.c) does it with lavapipe's state (lvp_execute.c: half_pixel_center,
// point_quad_rasterization, point size per vertex; lvp_pipeline.c: rectangular lines when the pipeline
// names no line rasterization mode).
//
// Both primitives become a convex quadrilateral in 8-bit sub-pixel fixed point, sampled like a triangle:
// - Snapping: llvmpipe's util_iround, round half AWAY from zero ((int)(f +- 0.5f) in float32), not the
//   ties-to-even of triangles. At 1 sample llvmpipe first subtracts the half-pixel offset (v - 0.5f in
//   float32) and samples at pixel corners; at 4 samples it snaps v and samples at the standard locations
//   from the pixel corner. Both are "the shape at the sample positions", up to where a tie is rounded.
// - Lines (rectangular, Vulkan's non-strict default): endpoints S1, S2 snapped; the half-width offset
//   T = round(256 * (-dy, dx) * (width / 2) / |d|) with d = v1 - v2 in float32 framebuffer pixels; corners
//   S1 - T, S2 - T, S2 + T, S1 + T. No extension at the ends, so a line from centre to centre covers the
//   start pixel's centre only when the tie rule says so.
// - Points: fixed width w = max(256, round(256 * size)); square [x0, x0 + w) x [y0, y0 + w) with
//   x0 = round(256 * x) - w / 2 (integer division), y alike: the pixel (sample) whose position is in the
//   size x size square around the point, left/top boundary included, right/bottom excluded. Sizes under 1
//   draw as 1.
// - Coverage: exact int64 edge functions; a sample exactly on an edge follows the top-left rule of the
//   polygon in its positive (Vulkan counter-clockwise) orientation, which is llvmpipe's plane bias rule.
//   A quadrilateral that snaps to zero or negative area covers nothing.
// - Depth per sample and the interpolation weight: the projection t of the sample (weights: the pixel
//   centre) onto the unsnapped line, t = ((p - v1) . (v2 - v1)) / |v2 - v1|^2 (llvmpipe's line planes);
//   z = z1 + t (z2 - z1) in double, rounded to float (llvmpipe evaluates float planes: last bits may
//   differ). Quads carry weights (1 - t, t, 0). A point has constant depth and weights (1, 0, 0).
//
// Limits: endpoints must be finite with |x|, |y| <= kGuardPixels (lines are clipped before; points that
// far outside cannot reach the target); no line stipple, smooth or Bresenham lines, no point sprites
// (gl_PointCoord).
#include "reference/raster.h"

#include <array>
#include <cstdint>

namespace rtr::ref {

inline constexpr float kMaxPointSize = 255.0f; // llvmpipe's LP_MAX_POINT_WIDTH (sizes are clamped to it)

// A set-up line or point: everything traversal needs, no heap memory.
struct LinePointSetup {
  std::array<TriangleSetup::Edge, 4> edge{};  // positive orientation; bias 0 on top/left edges, else -1
  std::array<SampleOffset, 4> sample{};       // sample positions from the pixel origin, llvmpipe space
  double x1 = 0, y1 = 0, dx = 0, dy = 0;      // unsnapped v1 and v2 - v1 (framebuffer pixels)
  double invLen2 = 0;                         // 1 / |v2 - v1|^2; 0 for a point
  double z1 = 0, dz = 0;                      // z at v1 and z2 - z1
  double sampleShift = 0;                     // llvmpipe space -> framebuffer: + this (0.5 at 1 sample)
  int32_t x0 = 0, y0 = 0, x1p = -1, y1p = -1; // pixel bounding box (inclusive), clamped to the target
  uint32_t width = 0, height = 0, samples = 1;
};

// Sets up the line from a to b (framebuffer coordinates, a = the primitive's first vertex) of the given
// width. False when it covers nothing (zero length, zero area after snapping, outside the target) or the
// input is outside the guard range / not finite / the target is unusable.
bool setupLine(const RasterVertex& a, const RasterVertex& b, float width, const RasterTarget& target,
               LinePointSetup& out);

// Sets up a point of the given size (gl_PointSize, clamped to [1, kMaxPointSize]; NaN draws as 1).
bool setupPoint(const RasterVertex& p, float size, const RasterTarget& target, LinePointSetup& out);

// Emits, in row-major quad order, the quads with covered samples whose top-left pixel lies in `rect`
// (rect.x0, rect.y0 even). Returns the number of quads emitted.
uint32_t traverseLinePoint(const LinePointSetup& s, const PixelRect& rect, QuadSink sink, void* user);

// llvmpipe's util_iround on x86-64: (int)(f + 0.5f) for f >= 0, else (int)(f - 0.5f), in float32.
int64_t roundHalfAway(float f);

} // namespace rtr::ref
