#pragma once
// Fixed-point triangle rasterizer of the CPU reference pipeline (note §2.3.5 screen mapping, §2.4.1-2
// triangle setup and traversal), following the Vulkan rules as lavapipe 22.3.6 (llvmpipe) applies them.
//
// Implements:
// - Snapping of framebuffer-space vertices (after the viewport transform, y down) to 8 sub-pixel bits
//   (1/256 px, round to nearest, ties to even as llvmpipe's lrintf does).
// - Facing by the Vulkan formula a = -1/2 * sum(x_i*y_{i+1} - x_{i+1}*y_i) evaluated exactly on the
//   SNAPPED coordinates (llvmpipe decides facing from its fixed-point area too); a > 0 is
//   counter-clockwise. gfx::CullMode / gfx::FrontFace are applied to that.
// - Exact 64-bit integer edge functions and the top-left fill rule in the y-down framebuffer: a sample
//   exactly on a left edge or a horizontal top edge is covered, on a right or bottom edge it is not, so
//   an edge shared by two triangles covers each sample exactly once.
// - Sample positions: pixel centre (0.5, 0.5) at 1 sample; Vulkan's standard 4x locations (0.375,0.125),
//   (0.875,0.375), (0.125,0.625), (0.625,0.875) at 4 samples (bit s of a mask is sample s).
// - Output in 2x2 quads aligned to even pixel coordinates. A quad is emitted when any of its samples is
//   covered; its uncovered pixels (mask 0) are helper pixels for derivatives. Pixels outside the target
//   (odd widths/heights) are helpers too.
// - Per-sample depth: screen-space linear z of the plane through the snapped vertices, computed in double
//   from the exact edge functions and rounded to float. (llvmpipe builds its plane in float32, so the last
//   bit may differ; the fragment stage therefore tests triangles with llvmpipe's plane instead,
//   interpolation.h, and this exact depth serves lines, points and the barycentric fallback.)
// - Screen-space barycentrics at each pixel centre (also for helper pixels and uncovered centres);
//   perspective-correct interpolation is the caller's step (weight by 1/w_i and renormalise).
//
// - Setup once, traversal per rectangle: setupTriangle() snaps, culls and builds the edge functions;
//   traverseTriangle() emits the quads inside one pixel rectangle (a bin/tile of the pipeline), so a
//   triangle touching several tiles is set up once. Edge functions are stepped incrementally per pixel
//   (exact: integer additions of the same values the direct evaluation gives).
//
// Does not implement (yet / here): clipping (the caller clips; vertices must lie inside the guard range
// below, triangles outside it are rejected), depth clamp and bias, attribute interpolation (flat,
// noperspective, perspective), centroid, lines and points, scissor, and SIMD stepping.
//
// Guard range: |x|, |y| <= kGuardPixels (2^20 px), i.e. |fixed| <= 2^28. Then coordinate differences are
// below 2^29, each edge-function product below 2^58 and their difference below 2^59 < 2^63, so every edge
// function and the doubled area are exact in int64.
#include "gfx/pipeline_desc.h"

#include <array>
#include <cstdint>
#include <vector>

namespace rtr::ref {

inline constexpr int kSubPixelBits = 8; // VkPhysicalDeviceLimits::subPixelPrecisionBits on lavapipe
inline constexpr int64_t kSubPixelOne = int64_t{1} << kSubPixelBits;
inline constexpr float kGuardPixels = 1048576.0f; // 2^20, see the header comment
inline constexpr uint32_t kMaxTargetSize = 16384; // lavapipe's maxFramebufferWidth/Height

// Sample offsets inside a pixel in 1/256 px (exact in 8 sub-pixel bits).
struct SampleOffset {
  int64_t x, y;
};
inline constexpr SampleOffset kSample1x = {128, 128};
inline constexpr std::array<SampleOffset, 4> kSamples4x = {SampleOffset{96, 32}, SampleOffset{224, 96},
                                                           SampleOffset{32, 160}, SampleOffset{160, 224}};

// One vertex in framebuffer coordinates: pixels, y down, z in [0, 1] (after the viewport transform).
struct RasterVertex {
  float x = 0.0f, y = 0.0f, z = 0.0f;
};

struct RasterTarget {
  uint32_t width = 0, height = 0; // 1..kMaxTargetSize
  uint32_t samples = 1;           // 1 or 4
};

struct RasterFaceState {
  gfx::CullMode cull = gfx::CullMode::None;
  gfx::FrontFace front = gfx::FrontFace::CounterClockwise;
};

// A 2x2 quad; pixel i is at (x + (i & 1), y + (i >> 1)).
struct RasterQuad {
  int32_t x = 0, y = 0;                           // top-left pixel, both even
  std::array<uint8_t, 4> mask = {};               // covered samples per pixel (0 = helper pixel)
  std::array<std::array<float, 4>, 4> depth = {}; // [pixel][sample]; meaningful where mask has the bit
  std::array<std::array<float, 3>, 4> bary = {};  // [pixel] weights of v0, v1, v2 at the pixel centre
};

enum class RasterStatus : uint8_t {
  Rasterized,   // quads appended (possibly none, if no sample is covered)
  Culled,       // removed by the cull mode
  Degenerate,   // zero area after snapping
  OutsideGuard, // a coordinate is non-finite or outside +-kGuardPixels: clip first
  BadTarget,    // size 0 or over kMaxTargetSize, or a sample count other than 1 or 4
};

struct RasterResult {
  RasterStatus status = RasterStatus::Rasterized;
  bool frontFacing = false; // valid when status is Rasterized
};

// The result of triangle setup: everything traversal needs, no heap memory (bins copy it freely).
struct TriangleSetup {
  struct Edge {
    int64_t ax, ay, dx, dy;
    int64_t bias; // 0 for a top or left edge (ties covered), -1 otherwise
  };
  std::array<Edge, 3> edge{}; // edge[k] is opposite vertex order[k]
  std::array<int, 3> order{}; // original vertex index of each oriented vertex
  std::array<double, 3> z{};  // z of order[k]
  double area2 = 0.0;         // doubled area of the snapped triangle, > 0
  double invArea2 = 0.0;      // 1 / area2 (barycentrics)
  int32_t x0 = 0, y0 = 0;     // pixel bounding box (inclusive), clamped to the target
  int32_t x1 = -1, y1 = -1;
  uint32_t width = 0, height = 0, samples = 1;
  bool frontFacing = false;
};

// Pixel rectangle [x0, x1) x [y0, y1) of the target.
struct PixelRect {
  int32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// Receives quads; `user` is the caller's context. A plain function pointer: no allocation per triangle.
using QuadSink = void (*)(void* user, const RasterQuad& quad);

// Setup of one triangle (snapping, facing, culling, edges, bounding box). status Rasterized means `out`
// is ready for traverseTriangle().
RasterResult setupTriangle(const std::array<RasterVertex, 3>& v, const RasterTarget& target,
                           const RasterFaceState& face, TriangleSetup& out);

// Emits, in row-major quad order, the quads with covered samples whose top-left pixel lies in `rect`
// (rect.x0 and rect.y0 even, so tiles partition the quads). Returns the number of quads emitted.
uint32_t traverseTriangle(const TriangleSetup& s, const PixelRect& rect, QuadSink sink, void* user);

// Snap one framebuffer coordinate to 1/256 px (round to nearest, ties to even). |v| <= kGuardPixels.
int64_t snapToSubPixel(float v);

// Rasterizes one triangle over the whole target and appends its quads to `out` in row-major quad order
// (setupTriangle + traverseTriangle). Pure: no state.
RasterResult rasterizeTriangle(const std::array<RasterVertex, 3>& v, const RasterTarget& target,
                               const RasterFaceState& face, std::vector<RasterQuad>& out);

} // namespace rtr::ref
