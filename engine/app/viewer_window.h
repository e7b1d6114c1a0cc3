#pragma once
// `rtr view` as a client of the frame loop (frame_loop.h): the session's clock (the wall clock, or in the
// fixed run T + i/60 whatever keys say), the viewer's bindings (viewer_input.h), its picture
// (ViewerSession::renderFrame) and its panels (viewer_panels.h; H hides them).
#include "app/frame_loop.h"
#include "app/viewer_panels.h"
#include "app/viewer_session.h"

namespace rtr::app {

class ViewerWindow final : public FrameClient {
public:
  // `fixedStart`: the fixed run's T. Both references must outlive the client.
  ViewerWindow(ViewerSession& session, const platform::Presenter& presenter, double fixedStart)
      : session_(session), presenter_(presenter), fixedStart_(fixedStart) {}

  Result<bool> update(const FrameContext& frame) override;
  Result<const rtr::Image*> render(const FrameContext& frame) override;
  void drawOverlay(const FrameContext& frame) override;

private:
  ViewerSession& session_;
  const platform::Presenter& presenter_;
  double fixedStart_;
  FrameHistory history_;
  rtr::Image image_;
  bool showPanels_ = true;
};

} // namespace rtr::app
