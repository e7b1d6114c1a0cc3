#pragma once
// The camera of a frame: which one (the scene's N-th, or one framing the scene when it has none), and its
// view and projection matrices in Vulkan's clip convention. Backend-neutral: both backends use it.
#include "core/result.h"
#include "scene/scene.h"

#include <glm/mat4x4.hpp>
#include <optional>

namespace rtr::render {

struct CameraSetup {
  glm::mat4 view{1.0f};
  glm::mat4 proj{1.0f};
  glm::vec4 eye{0.0f}; // as GpuFrame::eye
  bool orthographic = false;
};

// World-space bounds of everything drawn (every instance's transformed mesh box). Empty scene: unit box.
void sceneBounds(const scene::Scene& scene, glm::vec3& lo, glm::vec3& hi);

// A perspective camera (45° vertical fov) looking at the bounds' centre from the front, a little above and
// to the right, at a distance where the bounding sphere fits the view.
scene::Camera framingCamera(const scene::Scene& scene, float aspect);

// `index` picks scene.cameras[index] (out of range: Error naming the count); none: the scene's first camera,
// else framingCamera(). The aspect of the target is used (a camera's own aspect ratio, and the width of an
// orthographic volume, are ignored: the vertical extent is kept, so pictures are never stretched).
Result<CameraSetup> setupCamera(const scene::Scene& scene, std::optional<int> index, float aspect);

} // namespace rtr::render
