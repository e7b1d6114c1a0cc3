#pragma once
#include "render/renderer.h"

namespace rtr::render {

// The Vulkan backend of Renderer (render/vulkan_renderer.cpp).
Result<std::unique_ptr<Renderer>> createVulkanRenderer(const RendererOptions& options);

} // namespace rtr::render
