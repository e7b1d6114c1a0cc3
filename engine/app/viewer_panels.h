#pragma once
// The viewer's Dear ImGui panels. Each draw* function draws into the current ImGui frame (between
// ImGui::NewFrame and ImGui::Render) and touches only what it is given, so the panels run headless in
// tests with a bare ImGui context (no backend). Functions returning bool report an edit that changes the
// picture (the session's CPU frame is then stale: ViewerSession::markEdited).
#include "app/viewer_clock.h"
#include "app/viewer_session.h"
#include "render/renderer.h"
#include "scene/scene.h"

#include <array>
#include <optional>
#include <vector>

namespace rtr::app {

// The last kFrames frame times (ms) as a ring, in the order ImGui::PlotLines reads with an offset.
class FrameHistory {
public:
  static constexpr int kFrames = 240;
  void push(float ms);
  const float* data() const { return values_.data(); }
  int offset() const { return next_; } // index of the oldest value
  int count() const { return kFrames; }
  float latest() const { return values_[size_t((next_ + kFrames - 1) % kFrames)]; }
  float mean() const; // over the frames pushed so far (at most kFrames)

private:
  std::array<float, kFrames> values_{};
  int next_ = 0, filled_ = 0;
};

// The toggles' combo index for an override: 0 = the effect's own state, k = enum value k-1.
template <class E>
int overrideIndex(const std::optional<E>& v) {
  return v ? int(*v) + 1 : 0;
}
template <class E>
void setOverride(std::optional<E>& v, int index) {
  v = index <= 0 ? std::nullopt : std::optional<E>(E(index - 1));
}

void drawStatsPanel(const ViewerSession& session, const FrameHistory& history);
bool drawAnimationPanel(AnimationClock& clock);
void drawCameraPanel(ViewerSession& session);
void drawSceneTree(const scene::Scene& scene);
bool drawMaterialEditor(scene::Material& material); // last widget: the "double sided" checkbox
// Cull, polygon mode, depth test, blend preset (render::StateOverrides) and the sample count among
// `sampleCounts` (the device's, e.g. {1, 4}).
bool drawPipelineToggles(render::FrameOptions& frame, const std::vector<int>& sampleCounts);

// Everything above, in their windows, for one frame of the session.
void drawViewerPanels(ViewerSession& session, const FrameHistory& history);

} // namespace rtr::app
