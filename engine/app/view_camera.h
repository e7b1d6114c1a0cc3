#pragma once
// The viewer's camera choice: the file camera in use (--camera, the C key, the camera panel) and the
// interactive controller (camera_controller.h). Until the user moves it the controller follows the camera
// `rtr render` would use at the current pose and aspect, and the frame is rendered with that choice
// exactly; once moved, the controller's camera is what is rendered.
#include "app/camera_controller.h"
#include "scene/scene.h"

#include <optional>
#include <string>

namespace rtr::app {

class ViewCamera {
public:
  explicit ViewCamera(std::optional<int> index = std::nullopt) : index_(index) {}

  // Before a frame: an untouched controller follows the file camera (or the framing one) at `aspect`.
  void follow(const scene::Scene& scene, float aspect);
  // C: the file's cameras in turn ([0] is the default). Returns the status line.
  std::string cycle(const scene::Scene& scene);
  // The file's camera `index` exactly, untouched again; "" and nothing done when out of range.
  std::string select(const scene::Scene& scene, int index);
  // Z / Home: a camera framing the scene at `aspect`, target its centre.
  std::string frame(const scene::Scene& scene, float aspect);

  CameraController& controller() { return controller_; }
  const CameraController& controller() const { return controller_; }
  std::optional<int> index() const { return index_; } // the file camera in use, if any
  // The camera choice for rtr render's rules: the file camera in use while untouched, none once moved
  // (the caller renders controller().camera() then).
  std::optional<int> renderIndex() const { return controller_.moved() ? std::nullopt : index_; }

private:
  CameraController controller_;
  std::optional<int> index_; // none = the rtr render default
};

} // namespace rtr::app
