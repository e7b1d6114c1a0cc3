#include "app/viewer_session.h"

#include "app/camera_input.h"
#include "core/image_convert.h"
#include "render/camera_setup.h"
#include "scene/animation.h"
#include "scene/load.h"

#include <chrono>
#include <glm/geometric.hpp>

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

Result<std::unique_ptr<ViewerSession>> ViewerSession::create(const ViewerOptions& options, vk::Context& ctx) {
  auto scene = scene::loadScene(options.scene);
  if (!scene) return scene.error();
  return create(std::move(*scene), options, ctx);
}

Result<std::unique_ptr<ViewerSession>> ViewerSession::create(scene::Scene scene, const ViewerOptions& options,
                                                             vk::Context& ctx) {
  std::unique_ptr<ViewerSession> s(new ViewerSession());
  s->scene_ = std::move(scene);
  s->frame_ = options.frame;
  s->cameraIndex_ = options.frame.camera;
  // The same check (and message) as rtr render's, before any window content depends on it.
  if (auto cam = render::setupCamera(s->scene_, s->cameraIndex_, 1.0f); !cam) return cam.error();
  render::RendererOptions ro;
  ro.context = &ctx;
  auto renderer = render::Renderer::create(ro);
  if (!renderer) return renderer.error();
  s->vulkan_ = std::move(*renderer);
  s->clock_ = AnimationClock(scene::animationRange(s->scene_), options.time);
  s->clock_.setPlaying(options.play && s->clock_.animated());
  return s;
}

SceneSphere ViewerSession::sphere() const {
  return sceneSphere(scene_);
}

// Until the user moves it, the controller follows the camera rtr render would use at this pose (a
// framing camera depends on the pose and the aspect), so the first drag starts from what is on screen.
void ViewerSession::syncUntouchedCamera(float aspect) {
  if (controller_.moved()) return;
  const bool fly = controller_.flyMode();
  const int index = cameraIndex_.value_or(0);
  const scene::Camera cam = index < int(scene_.cameras.size()) ? scene_.cameras[size_t(index)]
                                                               : render::framingCamera(scene_, aspect);
  controller_.reset(cam, sphere());
  controller_.setFlyMode(fly);
}

void ViewerSession::cycleCamera() {
  if (scene_.cameras.empty()) {
    status_ = "the scene has no cameras to cycle (Z frames it)";
    return;
  }
  selectCamera((cameraIndex_.value_or(0) + 1) % int(scene_.cameras.size())); // [0] is the default
}

void ViewerSession::selectCamera(int index) {
  if (index < 0 || index >= int(scene_.cameras.size())) return;
  cameraIndex_ = index;
  controller_.reset(scene_.cameras[size_t(index)], sphere()); // untouched again: renders exactly that camera
  status_ = "camera " + std::to_string(index) + ": " + scene_.cameras[size_t(index)].name;
}

void ViewerSession::cycleBackendView() {
  view_ = BackendView((int(view_) + 1) % int(BackendView::Count));
  status_ = std::string("showing ") + backendViewName(view_);
}

void ViewerSession::frameScene() {
  controller_.frame(render::framingCamera(scene_, aspect_), sphere());
  status_ = "framed the scene";
}

ViewerSession::FrameKey ViewerSession::currentKey(int width, int height) const {
  const scene::Camera& c = controller_.camera();
  return {c.cameraToWorld,
          {c.yfov, c.znear, c.zfar, c.left, c.right, c.bottom, c.top},
          controller_.moved() ? std::nullopt : cameraIndex_,
          clock_.time(),
          width,
          height,
          frame_.samples,
          generation_};
}

Result<Image> ViewerSession::renderVulkan(int width, int height) {
  const FrameKey key = currentKey(width, height);
  if (key == vulkanKey_ && !vulkanFrame_.empty()) return vulkanFrame_;
  render::FrameOptions f = frame_;
  f.width = width, f.height = height;
  const bool moved = controller_.moved();
  if (moved) {
    scene_.cameras.push_back(controller_.camera());
    f.camera = int(scene_.cameras.size()) - 1;
  } else {
    f.camera = cameraIndex_;
  }
  auto recorded = vulkan_->record(scene_, f);
  if (moved) scene_.cameras.pop_back();
  if (!recorded) return recorded.error();
  RTR_TRY((*recorded)->submit());
  gpuMs_ = (*recorded)->gpuMilliseconds();
  auto image = (*recorded)->readback();
  if (!image) return image.error();
  vulkanFrame_ = std::move(*image);
  vulkanKey_ = key;
  return vulkanFrame_;
}

Result<Image> ViewerSession::renderCpu(int width, int height) {
  const FrameKey key = currentKey(width, height);
  if (key == cpuKey_ && !cpuFrame_.empty()) return cpuFrame_;
  if (!cpu_) {
    render::RendererOptions ro;
    ro.backend = render::Backend::Cpu;
    auto renderer = render::Renderer::create(ro);
    if (!renderer) return renderer.error();
    cpu_ = std::move(*renderer);
  }
  render::FrameOptions f = frame_;
  f.width = width, f.height = height;
  const bool moved = controller_.moved();
  if (moved) scene_.cameras.push_back(controller_.camera());
  f.camera = moved ? std::optional<int>(int(scene_.cameras.size()) - 1) : cameraIndex_;
  const auto t0 = std::chrono::steady_clock::now();
  auto image = cpu_->render(scene_, f);
  if (moved) scene_.cameras.pop_back();
  if (!image) return image.error();
  cpuMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  cpuFrame_ = std::move(*image);
  cpuKey_ = key;
  return cpuFrame_;
}

Result<Image> ViewerSession::renderFrame(int width, int height) {
  if (width <= 0 || height <= 0) return makeError("viewer frame size must be positive");
  aspect_ = float(width) / float(height);
  RTR_TRY(scene::poseAt(scene_, float(clock_.time())));
  syncUntouchedCamera(aspect_);
  Image shown;
  if (view_ == BackendView::Cpu) {
    auto cpu = renderCpu(width, height);
    if (!cpu) return cpu.error();
    shown = std::move(*cpu);
  } else {
    auto vulkan = renderVulkan(width, height);
    if (!vulkan) return vulkan.error();
    shown = std::move(*vulkan);
    if (view_ == BackendView::Difference) {
      auto cpu = renderCpu(width, height);
      if (!cpu) return cpu.error();
      auto stats = compareImages(shown, *cpu, 2.0 / 255);
      if (!stats) return stats.error();
      diff_ = *stats;
      shown = diffHeatmap(shown, *cpu, 2.0 / 255);
    }
  }
  // What a PNG of this frame stores (rtr render's file): a float target is sRGB-encoded to 8 bits.
  return shown.type == PixelType::F32 ? toU8(shown) : shown;
}

} // namespace rtr::app
