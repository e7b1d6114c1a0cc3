#pragma once
#include "render/renderer.h"

namespace rtr::render {

// The CPU reference backend of Renderer (render/cpu_renderer.cpp).
Result<std::unique_ptr<Renderer>> createCpuRenderer(const RendererOptions& options);

} // namespace rtr::render
