#pragma once
// The CPU reference pipeline: one draw call through the note's geometry and rasterizer stages (§2.3-2.4)
// as the Vulkan specification defines them and lavapipe 22.3.6 implements them.
//
//   vertex stage (C++ twin)       -> ClipVertex: clip-space position + varyings
//   primitive assembly            -> points, line list / strip, triangle list / strip / fan, indexed or
//                                    not, instanced
//   geometry stage (optional)     -> 0..n triangles per input triangle, order preserved (§3.5)
//   clipping (clip.h)             -> against x, y in [-w, w] and z in [0, w] in float32, no guard band
//                                    (lavapipe clips; DESIGN.md; points: z only), new vertices'
//                                    attributes linear in clip space; w <= 0 never reaches the divide
//   perspective divide, viewport  -> framebuffer pixels, y down, depth range [0, 1]
//   rasterizer (raster.h)         -> 8 sub-pixel bits, top-left rule, Vulkan facing, 2x2 quads
//   interpolation                 -> at pixel centres: perspective-correct, noperspective or flat
//                                    (provoking vertex = first vertex of the primitive)
//   fragment stage (C++ twin)     -> one call per 2x2 quad (helper pixels included, so derivatives
//                                    are finite differences across the quad, as the spec defines them)
//   merger (merger.h)             -> depth/stencil, blend, write masks; MSAA per sample
//
// Threads: the framebuffer is split into tiles (bins); each worker rasterizes, shades and merges the
// triangles (lines, points) touching its tiles in primitive order, so the result is the same for any
// thread count and equals submission order, as Vulkan's primitive-order rule requires for blending.
//
// Lines and points (lines.h, lines_pipeline.cpp), as lavapipe 22.3.6 draws them: PointList, LineList,
// LineStrip, and polygon mode Line / Point for triangle topologies (also for geometry-stage output).
// Rectangular lines of any lineWidth (Vulkan's non-strict default lines), gl_PointSize squares, clipping
// (lines: all planes; points: z only), the draw module's order for polygon modes (clip, cull by the float
// determinant, then each triangle's edges or vertices), flat = provoking vertex, MSAA per sample.
//
// Not implemented: depth clamp and depth bias, user clip distances, centroid interpolation, sample
// shading, scissor and viewports other than the whole target, primitive restart, tessellation, transform
// feedback, line stipple, Bresenham and smooth lines, point sprites (gl_PointCoord).
#include "core/result.h"
#include "gfx/pipeline_desc.h"
#include "reference/framebuffer.h"
#include "reference/merger.h"

#include <array>
#include <cstdint>
#include <glm/vec4.hpp>
#include <memory>
#include <vector>

namespace rtr::ref {

inline constexpr int kMaxVaryings = 16; // floats (four vec4 locations)

// How a varying is interpolated (GLSL `smooth` (default), `noperspective`, `flat`).
enum class Interpolation : uint8_t { Perspective, NoPerspective, Flat };

struct VaryingLayout {
  uint8_t count = 0;                                 // floats used, <= kMaxVaryings
  std::array<Interpolation, kMaxVaryings> mode = {}; // per float
};

// Output of the vertex (and geometry) stage: gl_Position and the varyings.
struct ClipVertex {
  glm::vec4 position{0.0f};
  std::array<float, kMaxVaryings> varyings = {};
  float pointSize = 1.0f; // gl_PointSize: read for points (PointList, polygon mode Point) only
};

// Programmable stages: C++ twins of GLSL shaders. Implementations must be thread-safe (const, no state
// mutated during a draw): workers call them concurrently.
class VertexStage {
public:
  virtual ~VertexStage() = default;
  // gl_VertexIndex (after index fetch) and gl_InstanceIndex (firstInstance included).
  virtual void run(uint32_t vertexIndex, uint32_t instanceIndex, ClipVertex& out) const = 0;
};

class GeometryStage {
public:
  virtual ~GeometryStage() = default;
  // One input triangle in its primitive order; append 0..n output triangles to `out`.
  virtual void run(const std::array<ClipVertex, 3>& in,
                   std::vector<std::array<ClipVertex, 3>>& out) const = 0;
};

// One 2x2 quad of fragments. Pixel i is at (x + (i & 1), y + (i >> 1)). Pixels without coverage are helper
// pixels: their inputs are extrapolated from the same plane equations, their outputs are discarded.
struct FragmentQuad {
  int32_t x = 0, y = 0;
  uint8_t liveMask = 0;                                         // bit i: pixel i has covered samples
  bool frontFacing = true;                                      // gl_FrontFacing
  std::array<glm::vec4, 4> fragCoord = {};                      // gl_FragCoord: centre x, y, z, 1/w
  std::array<std::array<float, kMaxVaryings>, 4> varyings = {}; // at the pixel centres
};

struct FragmentQuadOutput {
  std::array<FragmentColors, 4> pixel = {}; // per pixel
  uint8_t discardMask = 0;                  // bit i: pixel i executed `discard`
};

class FragmentStage {
public:
  virtual ~FragmentStage() = default;
  // True when the shader may `discard` (or otherwise needs late fragment tests).
  virtual bool mayDiscard() const = 0;
  virtual void run(const FragmentQuad& quad, FragmentQuadOutput& out) const = 0;
};

// Coarse derivatives of a 2x2 quad: dFdx is the difference along the quad's top row, dFdy down its left
// column, the same for all four pixels. llvmpipe's texture LOD uses these (lp_build_rho).
inline float quadDfdx(const std::array<float, 4>& v) {
  return v[1] - v[0];
}
inline float quadDfdy(const std::array<float, 4>& v) {
  return v[2] - v[0];
}
// The shader's dFdx / dFdy at pixel i as llvmpipe computes them (lp_bld_quad.c lp_build_ddx/ddy): the
// difference along the pixel's own row, and down its own column (what GLSL calls fine derivatives).
inline float quadDfdxAt(const std::array<float, 4>& v, int i) {
  return i < 2 ? v[1] - v[0] : v[3] - v[2];
}
inline float quadDfdyAt(const std::array<float, 4>& v, int i) {
  return (i & 1) == 0 ? v[2] - v[0] : v[3] - v[1];
}

struct DrawCall {
  const gfx::PipelineDesc* desc = nullptr; // state; topology, cull/front, samples, depth/stencil, blend
  const VertexStage* vertex = nullptr;
  const GeometryStage* geometry = nullptr; // optional; triangle topologies only
  const FragmentStage* fragment = nullptr;
  VaryingLayout varyings;            // of the stage feeding the rasterizer
  const uint32_t* indices = nullptr; // null: non-indexed
  uint32_t count = 0;                // index count (indexed) or vertex count
  uint32_t firstVertex = 0;          // non-indexed: gl_VertexIndex of the first vertex
  uint32_t firstInstance = 0;
  uint32_t instanceCount = 1;
};

// Owns the worker threads. One Device renders many draws; draws run one after another.
class Device {
public:
  // threads = 0: std::thread::hardware_concurrency().
  explicit Device(unsigned threads = 0);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  unsigned threads() const;

  // Runs one draw into `fb`. Fails with one line for state the reference does not implement (see the
  // header comment) or that does not match the framebuffer (sample count, formats).
  Result<void> draw(Framebuffer& fb, const DrawCall& call);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace rtr::ref
