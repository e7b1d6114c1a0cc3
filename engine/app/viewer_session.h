#pragma once
// One `rtr view` session: the loaded scene, the Vulkan renderer on the window's device (shared context),
// an optional CPU reference renderer for the backend toggle, the interactive camera, the animation clock
// and the viewer's state toggles. renderFrame() poses the scene and renders the current view at the
// framebuffer's size; the window, the presenter and the overlay are the caller's (tools/rtr/cmd_view.cpp).
//
// Exactness: while the camera is untouched, the frame is rendered with the same camera choice as
// `rtr render` (FrameOptions::camera as given, framing at the current pose), so a fixed-time frame equals
// `rtr render --time T` of the same size. Once moved, the controller's camera is appended to the scene's
// camera list for the duration of the render only.
// Limits: a changed view is recorded afresh (the renderer uploads the scene per record); an unchanged one
// (camera, time, size, edits) reuses the last frame. The CPU frame blocks the window while it renders.
#include "app/camera_controller.h"
#include "app/viewer_clock.h"
#include "core/image.h"
#include "core/image_compare.h"
#include "core/result.h"
#include "render/renderer.h"
#include "scene/scene.h"

#include <array>
#include <filesystem>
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

struct ViewerOptions {
  std::filesystem::path scene;
  render::FrameOptions frame; // samples, format, clear and camera; the size is renderFrame's
  double time = 0.0;          // animation time at the start (--time)
  bool play = true;           // start playing (animated scenes only); the fixed-time path passes false
};

class ViewerSession {
public:
  // Loads the scene (scene::loadScene) and creates the Vulkan renderer on `ctx`, which must outlive the
  // session. Bad scene or camera index: the loader's / setupCamera's one-line Error.
  static Result<std::unique_ptr<ViewerSession>> create(const ViewerOptions& options, vk::Context& ctx);
  // The same with the scene already loaded (rtr view loads it before opening the window, so a bad file
  // is reported as such also without a display); options.scene only names it.
  static Result<std::unique_ptr<ViewerSession>> create(scene::Scene scene, const ViewerOptions& options,
                                                       vk::Context& ctx);

  // Poses the scene at the clock's time and renders the current backend view at width x height. The
  // result is 8-bit, as `rtr render` would store it in a PNG (a float target is sRGB-encoded).
  Result<Image> renderFrame(int width, int height);

  // Keys (viewer_input.cpp maps GLFW keys to these).
  void cycleCamera();                  // C: the file's cameras in turn (none: nothing to cycle)
  void selectCamera(int index);        // the file's camera `index` exactly, untouched (out of range: ignored)
  void cycleBackendView();             // B: Vulkan -> CPU reference -> difference -> Vulkan
  void frameScene();                   // Z / Home: a camera framing the scene at the current pose
  void markEdited() { ++generation_; } // materials or toggles changed in place (the CPU frame is stale)

  scene::Scene& scene() { return scene_; }
  const scene::Scene& scene() const { return scene_; }
  CameraController& camera() { return controller_; }
  AnimationClock& clock() { return clock_; }
  render::FrameOptions& frameOptions() { return frame_; } // overrides and samples are edited in place
  BackendView backendView() const { return view_; }
  void setBackendView(BackendView view) { view_ = view; }
  std::optional<int> cameraIndex() const { return cameraIndex_; }  // the file camera in use, if any
  std::optional<double> gpuMilliseconds() const { return gpuMs_; } // last Vulkan frame
  // The presenter's pass (upload + overlay), told by the window loop for the overlay's GPU lines.
  void setPresentMilliseconds(std::optional<double> ms) { presentMs_ = ms; }
  std::optional<double> presentMilliseconds() const { return presentMs_; }
  const std::optional<DiffStats>& difference() const { return diff_; } // last difference view
  double cpuMilliseconds() const { return cpuMs_; } // the CPU reference's last render (0: none yet)
  const render::DeviceInfo& device() const { return vulkan_->device(); }
  std::vector<std::string> validationMessages() const { return vulkan_->validationMessages(); }
  const std::string& status() const { return status_; } // last notice for the overlay ("" = none)

private:
  std::optional<double> presentMs_;
  ViewerSession() = default;
  Result<Image> renderVulkan(int width, int height);
  Result<Image> renderCpu(int width, int height);
  void syncUntouchedCamera(float aspect);
  SceneSphere sphere() const;

  // What a frame was rendered for; the same key reuses the frame (a still view costs no render).
  struct FrameKey {
    glm::mat4 camera{0.0f};
    std::array<float, 7> projection{}; // yfov, znear, zfar, left, right, bottom, top
    std::optional<int> index;
    double time = -1.0;
    int width = 0, height = 0, samples = 0;
    unsigned generation = 0;
    bool operator==(const FrameKey&) const = default;
  };
  FrameKey currentKey(int width, int height) const;

  scene::Scene scene_;
  std::unique_ptr<render::Renderer> vulkan_, cpu_;
  render::FrameOptions frame_;
  std::optional<int> cameraIndex_; // --camera or the C key's choice; none = the rtr render default
  CameraController controller_;
  AnimationClock clock_;
  BackendView view_ = BackendView::Vulkan;
  float aspect_ = 16.0f / 9.0f;
  std::optional<double> gpuMs_;
  std::optional<DiffStats> diff_;
  double cpuMs_ = 0.0;
  Image cpuFrame_, vulkanFrame_;
  FrameKey cpuKey_, vulkanKey_;
  unsigned generation_ = 0;
  std::string status_;
};

} // namespace rtr::app
