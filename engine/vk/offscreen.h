#pragma once
// An offscreen framebuffer: colour (multisampled when samples > 1, resolved by averaging at the end of
// rendering into a single-sample image), optional depth/stencil, and a host-visible readback buffer.
// Recording is split so a frame can be recorded once and submitted many times (the bench), with the
// readback copy in its own command buffer. Limits: one colour target.
#include "core/image.h"
#include "core/result.h"
#include "gfx/pipeline_desc.h"
#include "vk/resources.h"

#include <glm/vec4.hpp>

namespace rtr::vk {

struct OffscreenInfo {
  uint32_t width = 0, height = 0;
  gfx::ColorFormat color = gfx::ColorFormat::RGBA8_SRGB;
  gfx::DepthFormat depth = gfx::DepthFormat::D32_SFLOAT;
  int samples = 1;
};

class OffscreenTarget {
public:
  // Checks the size against maxImageDimension2D and the format/sample count against the device.
  static Result<OffscreenTarget> create(const Context& ctx, const OffscreenInfo& info);

  const OffscreenInfo& info() const { return info_; }
  // Layout transitions (previous contents discarded) and vkCmdBeginRendering with clears.
  void begin(VkCommandBuffer cmd, const glm::vec4& clearColor, float clearDepth = 1.0f) const;
  void end(VkCommandBuffer cmd) const;
  // Copy of the (resolved) colour image into the readback buffer, made visible to the host.
  void recordReadback(VkCommandBuffer cmd) const;
  // The readback buffer's contents as an Image (after recordReadback's submission has completed).
  rtr::Image readback() const;

private:
  const Context* ctx_ = nullptr;
  OffscreenInfo info_;
  UniqueImage color_;   // rendered into; multisampled when samples > 1
  UniqueImage resolve_; // single-sample resolve target (samples > 1 only)
  UniqueImage depth_;
  UniqueBuffer readback_;
};

} // namespace rtr::vk
