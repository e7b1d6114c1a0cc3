#include "app/play_overlay.h"

#include "app/user_uniforms_ui.h"

#include <imgui.h>

namespace rtr::app {

bool drawPlayOverlay(const OverlayText& t, playground::ProgramUniforms* uniforms) {
  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.6f);
  float below = 96.0f; // where the errors box goes: under the status box
  if (ImGui::Begin("rtr play", nullptr, fixed)) {
    ImGui::Text("%.2f ms/frame (%.0f fps)  %s", t.frameMs, t.frameMs > 0 ? 1000.0 / t.frameMs : 0.0,
                t.presentMode);
    for (const auto& line : t.lines) ImGui::TextUnformatted(line.c_str());
    if (!t.help.empty()) ImGui::TextDisabled("%s", t.help.c_str());
    if (!t.status.empty()) ImGui::TextUnformatted(t.status.c_str());
    below = ImGui::GetWindowPos().y + ImGui::GetWindowSize().y + 8.0f;
  }
  ImGui::End();
  if (!t.errors.empty()) {
    ImGui::SetNextWindowPos(ImVec2(8, below), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.8f);
    if (ImGui::Begin("errors", nullptr, fixed)) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
      ImGui::TextUnformatted(t.errors.c_str());
      ImGui::PopStyleColor();
    }
    ImGui::End();
  }
  if (!uniforms || uniforms->empty()) return false;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 8.0f, 8.0f), ImGuiCond_FirstUseEver, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.7f);
  bool changed = false;
  if (ImGui::Begin("uniforms", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings))
    changed = drawProgramUniforms(*uniforms);
  ImGui::End();
  return changed;
}

} // namespace rtr::app
