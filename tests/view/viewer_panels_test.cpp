// The viewer's ImGui panels, headless: a bare ImGui context (no backend, io.DisplaySize set, the font
// atlas built by hand) runs real frames, and the mouse is driven through io as a backend would.
#include "app/viewer_panels.h"

#include <gtest/gtest.h>
#include <imgui.h>

namespace rtr::app {
namespace {

class Panels : public ::testing::Test {
protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(800, 600);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h); // builds the atlas NewFrame requires
  }
  void TearDown() override { ImGui::DestroyContext(); }
};

// Frame 1 lays the editor out; frame 2 presses the mouse on the last widget (the "double sided"
// checkbox), frame 3 releases it: a real click through ImGui's input handling.
TEST_F(Panels, ClickingDoubleSidedFlipsTheMaterialAndReportsAnEdit) {
  scene::Material m;
  ASSERT_FALSE(m.doubleSided);
  ImVec2 lo, hi;
  bool edited[3] = {};
  for (int frame = 0; frame < 3; ++frame) {
    ImGuiIO& io = ImGui::GetIO();
    if (frame > 0) io.MousePos = ImVec2(0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y));
    io.MouseDown[0] = frame == 1;
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(500, 400));
    ImGui::Begin("material");
    edited[frame] = drawMaterialEditor(m);
    lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    ImGui::End();
    ImGui::Render();
  }
  EXPECT_GT(hi.x - lo.x, 5.0f) << "the checkbox should have a size";
  EXPECT_FALSE(edited[0]);
  EXPECT_TRUE(edited[1] || edited[2]);
  EXPECT_TRUE(m.doubleSided);
  EXPECT_EQ(m.shininess, scene::Material{}.shininess) << "only the clicked widget changes";
}

TEST_F(Panels, OverrideComboIndexRoundTrips) {
  std::optional<gfx::CullMode> cull;
  EXPECT_EQ(overrideIndex(cull), 0);
  setOverride(cull, 3); // "back"
  ASSERT_TRUE(cull.has_value());
  EXPECT_EQ(*cull, gfx::CullMode::Back);
  EXPECT_EQ(overrideIndex(cull), 3);
  setOverride(cull, 0);
  EXPECT_FALSE(cull.has_value());
}

TEST_F(Panels, SceneTreeAndTogglesDrawWithoutEditing) {
  scene::Scene s;
  s.objects.resize(2);
  s.materials.resize(1);
  s.cameras.resize(1);
  s.lights.resize(3);
  render::FrameOptions f;
  bool edited = false;
  AnimationClock clock({0.0f, 2.0f}, 0.5);
  for (int frame = 0; frame < 2; ++frame) { // a new auto-sized window is hidden on its first frame
    ImGui::NewFrame();
    ImGui::Begin("tree");
    drawSceneTree(s);
    edited |= drawPipelineToggles(f, {1, 4});
    edited |= drawAnimationPanel(clock);
    ImGui::End();
    ImGui::Render();
  }
  const ImDrawData* dd = ImGui::GetDrawData();
  ASSERT_NE(dd, nullptr);
  EXPECT_GT(dd->TotalVtxCount, 100) << "the panel should have drawn text and widgets";
  EXPECT_FALSE(edited) << "no input, no edit";
  EXPECT_FALSE(f.overrides.any());
  EXPECT_EQ(f.samples, 1);
}

TEST(FrameHistory, RingKeepsTheLast240FramesInOrder) {
  FrameHistory h;
  for (int i = 1; i <= 300; ++i) h.push(float(i));
  EXPECT_EQ(h.latest(), 300.0f);
  EXPECT_EQ(h.data()[h.offset()], 61.0f); // the oldest kept: 300 - 240 + 1
  EXPECT_FLOAT_EQ(h.mean(), (61.0f + 300.0f) / 2.0f);
}

} // namespace
} // namespace rtr::app
