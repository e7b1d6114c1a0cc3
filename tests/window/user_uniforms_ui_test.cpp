// The user-uniform widgets (app/user_uniforms_ui.h) driven headless: an ImGui context without any
// backend, the mouse set through ImGuiIO, so a click on a slider or a checkbox is a real ImGui
// interaction. Checked: the value follows the click, it is marked edited (so it survives a reload of the
// same shader) and the packed bytes carry it; reset goes back to the file's default.
#include "app/user_uniforms_ui.h"
#include "playground/shadertoy_source.h"

#include <cstring>
#include <gtest/gtest.h>
#include <imgui.h>

namespace rtr::test {
namespace {

// One ImGui context for a test: a 640x480 display, the default font atlas built (no renderer needs it).
class ImGuiFrames {
public:
  ImGuiFrames() {
    ctx_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(640, 480);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  }
  ~ImGuiFrames() { ImGui::DestroyContext(ctx_); }

  // One frame with the mouse at `pos` (button held or not); returns drawUserUniforms' result and the
  // rectangle of the last item drawn.
  bool frame(playground::UserUniforms& u, ImVec2 pos, bool down, ImVec2* min = nullptr,
             ImVec2* max = nullptr) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = pos;
    io.MouseDown[0] = down;
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(400, 200));
    ImGui::Begin("uniforms", nullptr, ImGuiWindowFlags_NoDecoration);
    const bool changed = app::drawUserUniforms(u);
    if (min) *min = ImGui::GetItemRectMin();
    if (max) *max = ImGui::GetItemRectMax();
    itemWidth = ImGui::CalcItemWidth(); // a slider's frame (the item's rect also holds its label)
    ImGui::End();
    ImGui::Render();
    return changed;
  }

  float itemWidth = 0.0f;

private:
  ImGuiContext* ctx_ = nullptr;
};

playground::UserUniforms uniformsOf(const std::string& source) {
  const auto c = playground::compileShadertoy(source, "u.glsl");
  EXPECT_TRUE(c.ok()) << (c.compilation.errors.empty() ? "" : c.compilation.errors[0].message);
  playground::UserUniforms u;
  u.update(c.compilation.spirv.reflection, c.source);
  return u;
}

float packedFloat(const playground::UserUniforms& u, uint32_t offset) {
  const auto bytes = u.pack();
  float v = 0;
  std::memcpy(&v, bytes.data() + offset, sizeof v);
  return v;
}

const char* kSlider = "uniform float gain; // 0.0, 4.0, 1.0\n"
                      "void mainImage(out vec4 c, in vec2 p) { c = vec4(gain); }\n";

TEST(UserUniformsUi, ClickingASliderSetsTheValueMarksItEditedAndItSurvivesAReload) {
  ImGuiFrames ui;
  playground::UserUniforms u = uniformsOf(kSlider);
  ASSERT_EQ(u.uniforms().size(), 1u);
  ImVec2 lo, hi;
  EXPECT_FALSE(ui.frame(u, ImVec2(-1, -1), false, &lo, &hi)); // no input: nothing changes
  EXPECT_FLOAT_EQ(u.uniforms()[0].value[0], 1.0f);
  ASSERT_GT(ui.itemWidth, 50.0f) << "the slider should be a wide item";
  // Click at three quarters of the slider's frame: about 3.0 in [0, 4] (the grab's width shifts it a
  // little).
  const ImVec2 at(lo.x + 0.75f * ui.itemWidth, 0.5f * (lo.y + hi.y));
  bool changed = ui.frame(u, at, true);
  changed |= ui.frame(u, at, false);
  EXPECT_TRUE(changed);
  const float v = u.uniforms()[0].value[0];
  EXPECT_NEAR(v, 3.0f, 0.3f);
  EXPECT_TRUE(u.uniforms()[0].edited);
  EXPECT_FLOAT_EQ(packedFloat(u, u.uniforms()[0].offset), v);
  // A reload of the same shader keeps the edited value instead of the file's default 1.0.
  const auto c = playground::compileShadertoy(kSlider, "u.glsl");
  u.update(c.compilation.spirv.reflection, c.source);
  EXPECT_FLOAT_EQ(u.uniforms()[0].value[0], v);
}

TEST(UserUniformsUi, ResetReturnsToTheDefaultAndClearsEdited) {
  ImGuiFrames ui;
  playground::UserUniforms u = uniformsOf(kSlider);
  const float three[] = {3.0f};
  ASSERT_TRUE(u.set("gain", three));
  ImVec2 lo, hi; // with an edited value the last item is the reset button
  ui.frame(u, ImVec2(-1, -1), false, &lo, &hi);
  const ImVec2 at(0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y));
  bool changed = ui.frame(u, at, true);
  changed |= ui.frame(u, at, false);
  EXPECT_TRUE(changed);
  EXPECT_FLOAT_EQ(u.uniforms()[0].value[0], 1.0f);
  EXPECT_FALSE(u.uniforms()[0].edited);
}

TEST(UserUniformsUi, ClickingACheckboxFlipsABool) {
  ImGuiFrames ui;
  playground::UserUniforms u =
      uniformsOf("uniform bool on; // 1\n"
                 "void mainImage(out vec4 c, in vec2 p) { c = vec4(on ? 1.0 : 0.0); }\n");
  ASSERT_EQ(u.uniforms().size(), 1u);
  ASSERT_FLOAT_EQ(u.uniforms()[0].value[0], 1.0f);
  ImVec2 lo, hi;
  ui.frame(u, ImVec2(-1, -1), false, &lo, &hi);
  const ImVec2 at(lo.x + 8.0f, 0.5f * (lo.y + hi.y)); // the box is at the item's left
  bool changed = ui.frame(u, at, true);
  changed |= ui.frame(u, at, false);
  EXPECT_TRUE(changed);
  EXPECT_FLOAT_EQ(u.uniforms()[0].value[0], 0.0f);
  EXPECT_TRUE(u.uniforms()[0].edited);
}

} // namespace
} // namespace rtr::test
