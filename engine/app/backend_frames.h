#pragma once
// The viewer's pictures per backend view: the Vulkan renderer on the window's device, the CPU reference
// renderer (created on first use), and their difference. Each backend keeps its last frame with the key it
// was rendered for, so a still view costs no render; the timings and the last difference's figures are
// kept for the stats panel.
// Limits: the CPU frame blocks the window while it renders; a changed key renders afresh (the renderer
// uploads the scene per record).
#include "core/image.h"
#include "core/image_compare.h"
#include "core/result.h"
#include "render/renderer.h"
#include "scene/scene.h"

#include <array>
#include <glm/mat4x4.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rtr::vk {
class Context;
}

namespace rtr::app {

enum class BackendView : uint8_t { Vulkan, Cpu, Difference, Count }; // B cycles them
const char* backendViewName(BackendView view);

// What a frame was rendered for; the same key reuses the frame.
struct FrameKey {
  glm::mat4 camera{0.0f};
  std::array<float, 7> projection{}; // yfov, znear, zfar, left, right, bottom, top
  std::optional<int> index;
  double time = -1.0;
  int width = 0, height = 0, samples = 0;
  unsigned generation = 0;
  bool operator==(const FrameKey&) const = default;
};

class BackendFrames {
public:
  // The Vulkan renderer on `ctx` (which must outlive this). Error: the renderer's.
  static Result<BackendFrames> create(vk::Context& ctx);

  // `view`'s picture of `scene` with `frame` (its size and camera set by the caller), for `key`. The
  // difference view is the Vulkan frame's heatmap against the CPU frame (threshold 2/255).
  Result<Image> render(BackendView view, const scene::Scene& scene, const render::FrameOptions& frame,
                       const FrameKey& key);

  std::optional<double> gpuMilliseconds() const { return gpuMs_; } // last Vulkan frame
  double cpuMilliseconds() const { return cpuMs_; } // the CPU reference's last render (0: none yet)
  const std::optional<DiffStats>& difference() const { return diff_; } // last difference view
  const render::DeviceInfo& device() const { return vulkan_->device(); }
  std::vector<std::string> validationMessages() const { return vulkan_->validationMessages(); }

private:
  struct Cached {
    Image image;
    FrameKey key;
  };
  Result<Image> renderVulkan(const scene::Scene& scene, const render::FrameOptions& frame,
                             const FrameKey& key);
  Result<Image> renderCpu(const scene::Scene& scene, const render::FrameOptions& frame, const FrameKey& key);

  std::unique_ptr<render::Renderer> vulkan_, cpu_;
  Cached vulkanFrame_, cpuFrame_;
  std::optional<double> gpuMs_;
  double cpuMs_ = 0.0;
  std::optional<DiffStats> diff_;
};

} // namespace rtr::app
