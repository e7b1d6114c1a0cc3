#pragma once
// The merger of the CPU reference pipeline (note §2.4.4, §3.7, §5.7, §5.8): the per-sample operations
// that follow the pixel shader, in the order of the Vulkan specification (chapter "Fragment Operations"):
// sample mask -> alpha to coverage -> stencil test -> depth test -> stencil ops + depth write ->
// blending -> colour write mask. Depth bounds are not offered by lavapipe and are not implemented.
//
// The pipeline driver (pipeline.cpp) calls depthStencil() before the fragment shader when the shader
// cannot discard (early fragment tests: same results, less shading) and after it otherwise.
#include "gfx/pipeline_desc.h"
#include "reference/framebuffer.h"

#include <array>
#include <cstdint>
#include <glm/vec4.hpp>

namespace rtr::ref {

// The coverage mask alpha-to-coverage derives from alpha (bit s = sample s), as lavapipe computes it:
// at 4 samples bit s is set iff alpha > s / 4; at 1 sample the fragment stays iff alpha > 0.5. No dither.
// (Alpha-to-one, replacing alpha by 1 afterwards, is the caller's step.)
uint8_t alphaToCoverageMask(float alpha, uint32_t samples);

// Stencil test, depth test, stencil operations and depth write for the covered samples `mask` of pixel
// (x, y) (depth[s] is sample s's interpolated depth). Returns the samples that passed both tests. The
// stencil face is chosen by `frontFacing`. Without a depth attachment both tests pass and nothing is written.
uint8_t depthStencil(Framebuffer& fb, const gfx::DepthStencilState& ds, uint32_t x, uint32_t y, uint8_t mask,
                     const std::array<float, 4>& depth, bool frontFacing);

// What the fragment shader wrote for one pixel: colour per target, and the second colour output of
// target 0 for dual-source blending (Src1* factors).
struct FragmentColors {
  std::array<glm::vec4, gfx::kMaxColorTargets> color{};
  glm::vec4 src1{0.0f};
};

// Blending and colour write for samples `mask` of pixel (x, y), every target of `targets`.
// Blending follows the Vulkan equations with the desc's factors, ops and constants, in lavapipe's
// arithmetic (see merger.cpp): UNORM targets blend in 8-bit fixed point after quantising the source and
// the constants; SRGB targets blend in float, the destination decoded to linear before blending and the
// result encoded on store (note §5.8); half targets blend in float. Formats come from `fb`; only the first
// min(targets.colorCount, fb's colorCount) targets are written.
void blendAndWrite(Framebuffer& fb, const gfx::BlendState& blend, const gfx::TargetFormats& targets,
                   uint32_t x, uint32_t y, uint8_t mask, const FragmentColors& colors);

} // namespace rtr::ref
