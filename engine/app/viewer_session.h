#pragma once
// One `rtr view` session: the loaded scene with its frame options, the animation clock, the camera choice
// (view_camera.h) and the backend pictures (backend_frames.h: Vulkan on the window's device, the CPU
// reference, their difference). renderFrame() poses the scene and renders the current view at the
// framebuffer's size; the window, presenter, overlay and frame loop are the caller's (viewer_window.h).
//
// Exactness: while the camera is untouched, the frame is rendered with the same camera choice as
// `rtr render` (FrameOptions::camera as given, framing at the current pose), so a fixed-time frame equals
// `rtr render --time T` of the same size. Once moved, the controller's camera is appended to the scene's
// camera list for the duration of the render only.
// Limits: see backend_frames.h (a still view reuses its frame; the CPU frame blocks the window).
#include "app/backend_frames.h"
#include "app/view_camera.h"
#include "app/viewer_clock.h"
#include "core/result.h"
#include "render/renderer.h"
#include "scene/scene.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace rtr::vk {
class Context;
}

namespace rtr::app {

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

  // Keys (viewer_input.cpp maps GLFW keys to these); each leaves its status line for the overlay.
  void cycleCamera() { note(camera_.cycle(scene_)); }                   // C (none: nothing to cycle)
  void selectCamera(int index) { note(camera_.select(scene_, index)); } // out of range: ignored
  void cycleBackendView();                                              // B: Vulkan -> CPU -> difference
  void frameScene() { note(camera_.frame(scene_, aspect_)); }           // Z / Home
  void markEdited() { ++generation_; } // materials or toggles changed in place (the CPU frame is stale)

  scene::Scene& scene() { return scene_; }
  const scene::Scene& scene() const { return scene_; }
  CameraController& camera() { return camera_.controller(); }
  std::optional<int> cameraIndex() const { return camera_.index(); } // the file camera in use, if any
  AnimationClock& clock() { return clock_; }
  render::FrameOptions& frameOptions() { return frame_; } // overrides and samples are edited in place
  BackendView backendView() const { return view_; }
  void setBackendView(BackendView view) { view_ = view; }
  const BackendFrames& frames() const { return frames_; } // timings, difference figures, device
  // The presenter's pass (upload + overlay), told by the window for the overlay's GPU lines.
  void setPresentMilliseconds(std::optional<double> ms) { presentMs_ = ms; }
  std::optional<double> presentMilliseconds() const { return presentMs_; }
  const std::string& status() const { return status_; } // last notice for the overlay ("" = none)

private:
  explicit ViewerSession(BackendFrames frames) : frames_(std::move(frames)) {}
  void note(std::string status) {
    if (!status.empty()) status_ = std::move(status);
  }
  FrameKey currentKey(int width, int height) const;

  scene::Scene scene_;
  render::FrameOptions frame_;
  AnimationClock clock_;
  ViewCamera camera_;
  BackendFrames frames_;
  BackendView view_ = BackendView::Vulkan;
  float aspect_ = 16.0f / 9.0f;
  unsigned generation_ = 0;
  std::string status_;
  std::optional<double> presentMs_;
};

} // namespace rtr::app
