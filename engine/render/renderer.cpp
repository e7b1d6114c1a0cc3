#include "render/renderer.h"

#include "render/cpu_renderer.h"
#include "render/vulkan_renderer.h"

namespace rtr::render {

Result<std::unique_ptr<Renderer>> Renderer::create(const RendererOptions& options) {
  if (options.backend == Backend::Cpu) return createCpuRenderer(options);
  return createVulkanRenderer(options);
}

Result<Image> Renderer::render(const scene::Scene& scene, const FrameOptions& frame) {
  auto recorded = record(scene, frame);
  if (!recorded) return recorded.error();
  auto submitted = (*recorded)->submit();
  if (!submitted) return submitted.error();
  return (*recorded)->readback();
}

} // namespace rtr::render
