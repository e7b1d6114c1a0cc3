#include "app/user_uniforms_ui.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <imgui.h>
#include <string>

namespace rtr::app {
namespace {

using playground::UserUniform;

// One uniform's widget on a copy of its components; true when the user changed them.
bool editValue(const UserUniform& u, float* v) {
  const char* label = u.name.c_str();
  const int n = int(u.type.components);
  if (u.type.columns > 1) { // a matrix: one drag field per column (no range: matrices are not hinted)
    bool changed = false;
    for (int c = 0; c < int(u.type.columns); ++c) {
      const std::string col = u.name + "[" + std::to_string(c) + "]";
      changed |= ImGui::DragScalarN(col.c_str(), ImGuiDataType_Float, v + c * n, n, 0.01f);
    }
    return changed;
  }
  if (u.isBool()) {
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      bool on = v[i] != 0.0f;
      if (i > 0) ImGui::SameLine();
      ImGui::PushID(i);
      const bool last = i == n - 1;
      if (ImGui::Checkbox(last ? label : "##c", &on)) {
        v[i] = on ? 1.0f : 0.0f;
        changed = true;
      }
      ImGui::PopID();
    }
    return changed;
  }
  if (u.color && (n == 3 || n == 4))
    return n == 3 ? ImGui::ColorEdit3(label, v, ImGuiColorEditFlags_Float)
                  : ImGui::ColorEdit4(label, v, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_AlphaBar);
  if (u.isInteger()) {
    int iv[4], lo = int(std::lround(u.min)), hi = int(std::lround(u.max));
    if (u.type.scalar == shader::ScalarType::UInt) lo = std::max(lo, 0), hi = std::max(hi, lo);
    for (int i = 0; i < n; ++i) iv[i] = int(std::lround(v[i]));
    if (!ImGui::SliderScalarN(label, ImGuiDataType_S32, iv, n, &lo, &hi)) return false;
    for (int i = 0; i < n; ++i) v[i] = float(iv[i]);
    return true;
  }
  return ImGui::SliderScalarN(label, ImGuiDataType_Float, v, n, &u.min, &u.max, "%.3f");
}

} // namespace

bool drawUserUniforms(playground::UserUniforms& uniforms) {
  bool changed = false;
  for (UserUniform& u : uniforms.uniforms()) {
    ImGui::PushID(u.name.c_str());
    std::array<float, 16> v = u.value;
    if (editValue(u, v.data())) {
      uniforms.set(u.name, std::span<const float>(v.data(), size_t(u.count())));
      changed = true;
    }
    if (u.edited) {
      ImGui::SameLine();
      if (ImGui::SmallButton("reset")) { // back to the file's default, followed on reloads again
        u.value = u.defaultValue;
        u.edited = false;
        changed = true;
      }
    }
    ImGui::PopID();
  }
  for (const std::string& s : uniforms.skipped()) ImGui::TextDisabled("%s", s.c_str());
  return changed;
}

bool drawProgramUniforms(playground::ProgramUniforms& uniforms) {
  int withUniforms = 0;
  for (const auto& u : uniforms.passes()) withUniforms += !u.uniforms().empty() || !u.skipped().empty();
  bool changed = false;
  for (int p = 0; p < playground::kPassCount; ++p) {
    playground::UserUniforms& u = uniforms.passes()[size_t(p)];
    if (u.uniforms().empty() && u.skipped().empty()) continue;
    ImGui::PushID(p);
    if (withUniforms > 1) {
      ImGui::Separator();
      ImGui::TextUnformatted(playground::passName(p));
    }
    changed |= drawUserUniforms(u);
    ImGui::PopID();
  }
  if (changed) uniforms.pack();
  return changed;
}

} // namespace rtr::app
