#pragma once
// The backend harness of the rasterization-rules suite: one draw of triangles given directly as clip-space
// positions (gl_Position) with a per-vertex colour, under a gfx::PipelineDesc, into a fresh W x H target
// cleared to a colour and a depth, read back as an rtr::Image (the resolved image at 4 samples).
//
// The target is what desc.targets and desc.multisample.samples say: colour target 0 (RGBA8_UNORM in this
// suite, so stored bytes are the written values with no sRGB step) and an optional depth attachment.
// The shaders are passthrough: position, colour and point size unchanged, colour interpolated `smooth`
// (the suite gives the vertices of a primitive the same colour, so the provoking-vertex convention and
// the interpolation weights cannot change what is written). desc.inputAssembly.topology and
// desc.raster.polygon/lineWidth select points, lines or triangles.
//
// Two implementations: Vulkan (lavapipe, with the validation layer on; every draw reports the validation
// messages it produced) and the CPU reference pipeline (engine/reference).
#include "core/image.h"
#include "core/result.h"
#include "gfx/pipeline_desc.h"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <string>
#include <vector>

namespace rtr::rules {

struct ClipVertex {
  glm::vec4 position{0.0f}; // clip space: x right, y down, z in [0, w]
  glm::vec4 color{1.0f};    // linear = stored (UNORM target)
  float pointSize = 1.0f;   // gl_PointSize (written for every topology; used by points)
};

struct DrawRequest {
  gfx::PipelineDesc desc; // topology, raster, samples, depth, blend, target formats
  uint32_t width = 32, height = 32;
  glm::vec4 clearColor{0.0f, 0.0f, 0.0f, 1.0f};
  float clearDepth = 1.0f;
  std::vector<ClipVertex> vertices; // non-indexed, in topology order
};

struct DrawResult {
  Image image;                       // single-sample (resolved) colour target 0
  std::vector<std::string> messages; // validation messages this draw produced (Vulkan); must be empty
};

class Backend {
public:
  virtual ~Backend() = default;
  virtual Result<DrawResult> draw(const DrawRequest& request) = 0;
};

// The process-wide instance of each backend, created on first use (nullptr plus `error` when it cannot
// be created, e.g. no Vulkan device).
Backend* vulkanBackend(std::string& error);
Backend* referenceBackend(std::string& error);

} // namespace rtr::rules
