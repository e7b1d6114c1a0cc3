#pragma once
// The per-tile back end of the reference pipeline: one set-up triangle's quads inside one tile through
// interpolation (pixel centres: perspective-correct, noperspective, flat from vertex 0), the fragment stage
// and the merger. Early fragment tests (depth/stencil before the shader) when the shader cannot discard and
// alpha-to-coverage is off; late tests otherwise (then the order is the spec's: shader, discard, sample
// mask, alpha to coverage, alpha to one, depth/stencil, blend).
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

} // namespace rtr::ref
