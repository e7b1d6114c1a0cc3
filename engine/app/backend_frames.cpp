#include "app/backend_frames.h"

#include <chrono>

namespace rtr::app {

const char* backendViewName(BackendView view) {
  switch (view) {
  case BackendView::Vulkan:
    return "Vulkan";
  case BackendView::Cpu:
    return "CPU reference";
  case BackendView::Difference:
    return "difference";
  default:
    return "?";
  }
}

Result<BackendFrames> BackendFrames::create(vk::Context& ctx) {
  render::RendererOptions ro;
  ro.context = &ctx;
  auto renderer = render::Renderer::create(ro);
  if (!renderer) return renderer.error();
  BackendFrames frames;
  frames.vulkan_ = std::move(*renderer);
  return frames;
}

Result<Image> BackendFrames::renderVulkan(const scene::Scene& scene, const render::FrameOptions& frame,
                                          const FrameKey& key) {
  if (key == vulkanFrame_.key && !vulkanFrame_.image.empty()) return vulkanFrame_.image;
  auto recorded = vulkan_->record(scene, frame);
  if (!recorded) return recorded.error();
  RTR_TRY((*recorded)->submit());
  gpuMs_ = (*recorded)->gpuMilliseconds();
  auto image = (*recorded)->readback();
  if (!image) return image.error();
  vulkanFrame_ = {std::move(*image), key};
  return vulkanFrame_.image;
}

Result<Image> BackendFrames::renderCpu(const scene::Scene& scene, const render::FrameOptions& frame,
                                       const FrameKey& key) {
  if (key == cpuFrame_.key && !cpuFrame_.image.empty()) return cpuFrame_.image;
  if (!cpu_) {
    render::RendererOptions ro;
    ro.backend = render::Backend::Cpu;
    auto renderer = render::Renderer::create(ro);
    if (!renderer) return renderer.error();
    cpu_ = std::move(*renderer);
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto image = cpu_->render(scene, frame);
  if (!image) return image.error();
  cpuMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  cpuFrame_ = {std::move(*image), key};
  return cpuFrame_.image;
}

Result<Image> BackendFrames::render(BackendView view, const scene::Scene& scene,
                                    const render::FrameOptions& frame, const FrameKey& key) {
  if (view == BackendView::Cpu) return renderCpu(scene, frame, key);
  auto vulkan = renderVulkan(scene, frame, key);
  if (!vulkan || view != BackendView::Difference) return vulkan;
  auto cpu = renderCpu(scene, frame, key);
  if (!cpu) return cpu.error();
  auto stats = compareImages(*vulkan, *cpu, 2.0 / 255);
  if (!stats) return stats.error();
  diff_ = *stats;
  return diffHeatmap(*vulkan, *cpu, 2.0 / 255);
}

} // namespace rtr::app
