#include "render/renderer.h"

#include "render/cpu_renderer.h"
#include "render/vulkan_renderer.h"

#include <new>
#include <string>

namespace rtr::render {

Result<std::unique_ptr<Renderer>> Renderer::create(const RendererOptions& options) {
  if (options.backend == Backend::Cpu) return createCpuRenderer(options);
  return createVulkanRenderer(options);
}

Result<Image> Renderer::render(const scene::Scene& scene, const FrameOptions& frame) {
  // Host memory for a frame (the CPU reference's framebuffer, the readback copy) can run out at a valid
  // size: that is a failed request naming the frame, not a crash.
  try {
    auto recorded = record(scene, frame);
    if (!recorded) return recorded.error();
    auto submitted = (*recorded)->submit();
    if (!submitted) return submitted.error();
    return (*recorded)->readback();
  } catch (const std::bad_alloc&) {
    return makeFailure("out of host memory: a " + std::to_string(frame.width) + "x" +
                       std::to_string(frame.height) + " " + std::to_string(frame.samples) +
                       "x frame (std::bad_alloc)");
  }
}

} // namespace rtr::render
