#pragma once
// The per-tile back end of the reference pipeline: one set-up triangle's (line's, point's) quads inside one
// tile through interpolation (pixel centres: perspective-correct, noperspective, flat from vertex 0;
// triangles with llvmpipe's plane equations, interpolation.h), the
// fragment stage and the merger. Early fragment tests (depth/stencil before the shader) when the shader
// cannot discard and alpha-to-coverage is off; late tests otherwise (then the order is the spec's: shader,
// discard, sample mask, alpha to coverage, alpha to one, depth/stencil, blend).
#include "reference/interpolation.h"
#include "reference/lines.h"
#include "reference/pipeline.h"
#include "reference/raster.h"

#include <array>

namespace rtr::ref {

// A triangle after setup, as the bins hold it. Vertex k is the primitive's k-th vertex (vertex 0 provokes).
struct BinnedTriangle {
  TriangleSetup setup;
  std::array<float, 3> invW{}; // 1 / w_clip
  std::array<float, 3> z{};    // framebuffer z
  std::array<std::array<float, kMaxVaryings>, 3> varyings{};
  AttributePlanes planes; // llvmpipe's interpolation (interpolation.h); barycentrics when not valid
};

// A line or point after setup. Vertex 0 is the first vertex (the provoking one; for polygon modes its
// flat values are the triangle's provoking vertex's). A point uses vertex 0 only; entry 2 is unused
// (weights (1 - t, t, 0)).
struct BinnedLine {
  LinePointSetup setup;
  bool frontFacing = true; // lines and points: true; polygon modes: the triangle's facing
  std::array<float, 3> invW{};
  std::array<float, 3> z{};
  std::array<std::array<float, kMaxVaryings>, 3> varyings{};
};

struct FragmentContext {
  Framebuffer* fb = nullptr;
  const gfx::PipelineDesc* desc = nullptr;
  const FragmentStage* fragment = nullptr;
  VaryingLayout layout;
  uint8_t sampleMask = 1; // desc sample mask limited to the sample count
  bool lateTests = false;
};

void shadeTriangle(const FragmentContext& ctx, const BinnedTriangle& tri, const PixelRect& tile);
void shadeLinePoint(const FragmentContext& ctx, const BinnedLine& line, const PixelRect& tile);

} // namespace rtr::ref
