#include "app/view_camera.h"

#include "app/camera_input.h"
#include "render/camera_setup.h"

namespace rtr::app {

// Until the user moves it, the controller follows the camera rtr render would use at this pose (a
// framing camera depends on the pose and the aspect), so the first drag starts from what is on screen.
void ViewCamera::follow(const scene::Scene& scene, float aspect) {
  if (controller_.moved()) return;
  const bool fly = controller_.flyMode();
  const int index = index_.value_or(0);
  const scene::Camera cam =
      index < int(scene.cameras.size()) ? scene.cameras[size_t(index)] : render::framingCamera(scene, aspect);
  controller_.reset(cam, sceneSphere(scene));
  controller_.setFlyMode(fly);
}

std::string ViewCamera::cycle(const scene::Scene& scene) {
  if (scene.cameras.empty()) return "the scene has no cameras to cycle (Z frames it)";
  return select(scene, (index_.value_or(0) + 1) % int(scene.cameras.size()));
}

std::string ViewCamera::select(const scene::Scene& scene, int index) {
  if (index < 0 || index >= int(scene.cameras.size())) return "";
  index_ = index;
  controller_.reset(scene.cameras[size_t(index)], sceneSphere(scene)); // untouched: renders that camera
  return "camera " + std::to_string(index) + ": " + scene.cameras[size_t(index)].name;
}

std::string ViewCamera::frame(const scene::Scene& scene, float aspect) {
  controller_.frame(render::framingCamera(scene, aspect), sceneSphere(scene));
  return "framed the scene";
}

} // namespace rtr::app
