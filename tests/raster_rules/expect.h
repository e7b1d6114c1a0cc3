#pragma once
// Independent expectations for the rasterization-rules suite, written from the Vulkan specification
// (chapter "Rasterization") and not from engine/reference/raster.h:
// - viewport transform of clip-space vertices inside the view volume, snapped to 8 sub-pixel bits
//   (1/256 px, round half to even);
// - exact integer edge functions; a sample on an edge is covered only for a top or left edge of the
//   y-down framebuffer (top: horizontal with the interior below; left: the interior to its right);
// - facing from the signed area a = -1/2 sum(x_i y_(i+1) - x_(i+1) y_i) (a > 0: counter-clockwise);
// - sample positions: the pixel centre at 1 sample, Vulkan's standard locations at 4 samples;
// - primitive assembly of lists, strips and fans with Vulkan's vertex order.
// Limits: triangles must lie inside the view volume with w > 0 and framebuffer coordinates that float32
// and double compute alike (the suite's vertices are chosen so; snapVertex fails otherwise). Clipped
// triangles are checked against geometricCoverage() instead, away from their edges.
#include "core/result.h"
#include "gfx/pipeline_desc.h"
#include "harness.h"

#include <array>
#include <cstdint>
#include <vector>

namespace rtr::rules {

inline constexpr int64_t kSub = 256; // sub-pixel steps per pixel

struct Fixed {
  int64_t x = 0, y = 0; // framebuffer position in 1/256 px, y down
};

// Sample positions inside a pixel in 1/256 px: {128,128} at 1 sample; at 4 samples
// (0.375,0.125) (0.875,0.375) (0.125,0.625) (0.625,0.875).
std::vector<Fixed> samplePositions(uint32_t samples);

// Viewport transform (whole target, depth range [0,1]) and snapping. Fails for a vertex outside the
// view volume or one whose framebuffer position float32 would compute differently.
Result<Fixed> snapVertex(const glm::vec4& clip, uint32_t width, uint32_t height);

using FixedTriangle = std::array<Fixed, 3>;

int64_t doubleArea(const FixedTriangle& t); // sum(x_i y_(i+1) - x_(i+1) y_i), exact
// Top-left rule coverage of the point p (1/256 px); false for a degenerate triangle.
bool covers(const FixedTriangle& t, Fixed p);
// Whether the cull state removes the triangle (facing from doubleArea; degenerate ones are never drawn).
bool culled(const FixedTriangle& t, gfx::CullMode cull, gfx::FrontFace front);

// The triangles a draw assembles (vertex indices, Vulkan order: strip triangle i is (i, i+1, i+2) for
// even i and (i+1, i, i+2) for odd i; fan triangle i is (i+1, i+2, 0)).
std::vector<std::array<uint32_t, 3>> assemble(gfx::PrimitiveTopology topology, uint32_t vertexCount);

// Per pixel and sample: how many of the draw's (non-culled) triangles cover it.
struct CoverageCounts {
  uint32_t width = 0, height = 0, samples = 1;
  std::vector<uint16_t> count; // ((y * width + x) * samples + s)
  uint16_t at(uint32_t x, uint32_t y, uint32_t s) const {
    return count[(size_t(y) * width + x) * samples + s];
  }
};
Result<CoverageCounts> expectedCoverage(const DrawRequest& request);

// The true (unsnapped, unclipped-by-implementation) coverage of a point by a clip-space triangle: is there
// a point of the triangle inside the view volume (-w <= x, y <= w, 0 <= z <= w, so w >= 0) that projects
// onto framebuffer position (fx, fy)?
// Computed in double by solving for barycentrics. Returns -1 when the answer changes within `margin` px
// (the point is near the region's boundary), else 0 or 1.
int geometricCoverage(const std::array<glm::vec4, 3>& clip, uint32_t width, uint32_t height, double fx,
                      double fy, double margin);

} // namespace rtr::rules
