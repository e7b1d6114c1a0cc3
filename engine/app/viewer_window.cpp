#include "app/viewer_window.h"

#include "app/viewer_input.h"

namespace rtr::app {

Result<bool> ViewerWindow::update(const FrameContext& f) {
  AnimationClock& clock = session_.clock();
  if (f.fixed)
    clock.set(fixedStart_ + f.frame / 60.0);
  else
    clock.advance(f.seconds);
  const ViewerRequests req = applyViewerInput(session_, *f.input, f.seconds, glm::vec2(f.size));
  if (req.toggleUi) showPanels_ = !showPanels_;
  if (f.fixed) clock.set(fixedStart_ + f.frame / 60.0); // a step key must not move the fixed time
  return false;                                         // the viewer does not reload its scene
}

Result<const rtr::Image*> ViewerWindow::render(const FrameContext& f) {
  session_.setPresentMilliseconds(presenter_.lastPassMilliseconds());
  auto image = session_.renderFrame(f.size.x, f.size.y);
  if (!image) return image.error();
  image_ = std::move(*image);
  history_.push(float(f.seconds * 1000.0));
  return &image_;
}

void ViewerWindow::drawOverlay(const FrameContext&) {
  if (showPanels_) drawViewerPanels(session_, history_);
}

} // namespace rtr::app
