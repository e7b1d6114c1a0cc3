#include "app/viewer_session.h"

#include "core/image_convert.h"
#include "render/camera_setup.h"
#include "scene/animation.h"
#include "scene/load.h"

namespace rtr::app {

Result<std::unique_ptr<ViewerSession>> ViewerSession::create(const ViewerOptions& options, vk::Context& ctx) {
  auto scene = scene::loadScene(options.scene);
  if (!scene) return scene.error();
  return create(std::move(*scene), options, ctx);
}

Result<std::unique_ptr<ViewerSession>> ViewerSession::create(scene::Scene scene, const ViewerOptions& options,
                                                             vk::Context& ctx) {
  // The same check (and message) as rtr render's, before any window content depends on it.
  if (auto cam = render::setupCamera(scene, options.frame.camera, 1.0f); !cam) return cam.error();
  auto frames = BackendFrames::create(ctx);
  if (!frames) return frames.error();
  std::unique_ptr<ViewerSession> s(new ViewerSession(std::move(*frames)));
  s->scene_ = std::move(scene);
  s->frame_ = options.frame;
  s->camera_ = ViewCamera(options.frame.camera);
  s->clock_ = AnimationClock(scene::animationRange(s->scene_), options.time);
  s->clock_.setPlaying(options.play && s->clock_.animated());
  return s;
}

void ViewerSession::cycleBackendView() {
  view_ = BackendView((int(view_) + 1) % int(BackendView::Count));
  status_ = std::string("showing ") + backendViewName(view_);
}

FrameKey ViewerSession::currentKey(int width, int height) const {
  const scene::Camera& c = camera_.controller().camera();
  return {c.cameraToWorld,
          {c.yfov, c.znear, c.zfar, c.left, c.right, c.bottom, c.top},
          camera_.renderIndex(),
          clock_.time(),
          width,
          height,
          frame_.samples,
          generation_};
}

Result<Image> ViewerSession::renderFrame(int width, int height) {
  if (width <= 0 || height <= 0) return makeError("viewer frame size must be positive");
  aspect_ = float(width) / float(height);
  RTR_TRY(scene::poseAt(scene_, float(clock_.time())));
  camera_.follow(scene_, aspect_);
  render::FrameOptions f = frame_;
  f.width = width, f.height = height;
  f.camera = camera_.renderIndex();
  const bool moved = camera_.controller().moved();
  if (moved) { // the controller's camera, for this render only
    scene_.cameras.push_back(camera_.controller().camera());
    f.camera = int(scene_.cameras.size()) - 1;
  }
  auto shown = frames_.render(view_, scene_, f, currentKey(width, height));
  if (moved) scene_.cameras.pop_back();
  if (!shown) return shown.error();
  // What a PNG of this frame stores (rtr render's file): a float target is sRGB-encoded to 8 bits.
  return shown->type == PixelType::F32 ? toU8(*shown) : std::move(*shown);
}

} // namespace rtr::app
