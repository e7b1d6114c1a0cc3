#include "app/viewer_panels.h"

#include "gfx/pipeline_desc.h"

#include <algorithm>
#include <cstdio>
#include <glm/gtc/type_ptr.hpp>
#include <imgui.h>
#include <string>

namespace rtr::app {

void FrameHistory::push(float ms) {
  values_[size_t(next_)] = ms;
  next_ = (next_ + 1) % kFrames;
  filled_ = std::min(filled_ + 1, kFrames);
}

float FrameHistory::mean() const {
  if (filled_ == 0) return 0.0f;
  float sum = 0.0f;
  for (int i = 0; i < filled_; ++i) sum += values_[size_t((next_ + kFrames - 1 - i) % kFrames)];
  return sum / float(filled_);
}

void drawStatsPanel(const ViewerSession& session, const FrameHistory& history) {
  const float mean = history.mean();
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, "%.2f ms (%.1f fps)", double(history.latest()),
                mean > 0.0f ? 1000.0 / double(mean) : 0.0);
  ImGui::PlotLines("frame", history.data(), history.count(), history.offset(), overlay, 0.0f,
                   std::max(2.0f * mean, 1.0f), ImVec2(0, 60));
  // GPU time per pass, from timestamp queries: the scene's render pass and the presenter's pass (the
  // frame's upload into the swapchain image and this overlay).
  if (auto gpu = session.frames().gpuMilliseconds())
    ImGui::Text("GPU render pass: %.3f ms", *gpu);
  else
    ImGui::TextDisabled("GPU render pass: no timestamps");
  if (auto present = session.presentMilliseconds()) ImGui::Text("GPU present pass: %.3f ms", *present);
  ImGui::Text("backend view (B): %s", backendViewName(session.backendView()));
  if (session.backendView() != BackendView::Vulkan && session.frames().cpuMilliseconds() > 0.0)
    ImGui::Text("CPU reference: %.0f ms per frame", session.frames().cpuMilliseconds());
  if (session.backendView() == BackendView::Difference && session.frames().difference())
    ImGui::TextWrapped("Vulkan vs CPU: %s", formatDiffStats(*session.frames().difference()).c_str());
  ImGui::TextDisabled("%s", session.frames().device().deviceName.c_str());
  if (!session.status().empty()) ImGui::TextWrapped("%s", session.status().c_str());
}

bool drawAnimationPanel(AnimationClock& clock) {
  if (!clock.animated()) {
    ImGui::TextDisabled("no animations (t = %.3f s)", clock.time());
    return false;
  }
  bool changed = false;
  if (ImGui::Button(clock.playing() ? "pause (Space)" : "play (Space)")) clock.togglePlaying();
  ImGui::SameLine();
  if (ImGui::Button("<")) clock.step(-1), changed = true;
  ImGui::SameLine();
  if (ImGui::Button(">")) clock.step(+1), changed = true;
  float t = float(clock.time());
  if (ImGui::SliderFloat("time (s)", &t, float(clock.start()), float(clock.end()), "%.3f")) {
    clock.set(t);
    clock.setPlaying(false); // scrubbing holds the frame
    changed = true;
  }
  return changed;
}

void drawCameraPanel(ViewerSession& session) {
  CameraController& cam = session.camera();
  const auto& cameras = session.scene().cameras;
  for (size_t i = 0; i < cameras.size(); ++i) {
    const bool current = !cam.moved() && session.cameraIndex().value_or(0) == int(i);
    const std::string label =
        std::to_string(i) + ": " + (cameras[i].name.empty() ? "camera" : cameras[i].name);
    if (ImGui::Selectable(label.c_str(), current)) session.selectCamera(int(i));
  }
  if (cameras.empty()) ImGui::TextDisabled("no cameras in the file (framing camera)");
  bool fly = cam.flyMode();
  if (ImGui::Checkbox("fly mode (F: WASD QE, right drag looks)", &fly)) cam.setFlyMode(fly);
  if (ImGui::Button("frame the scene (Z)")) session.frameScene();
  const glm::vec3 e = cam.eye(), t = cam.target();
  ImGui::Text("eye (%.2f, %.2f, %.2f)  target (%.2f, %.2f, %.2f)", e.x, e.y, e.z, t.x, t.y, t.z);
}

void drawSceneTree(const scene::Scene& scene) {
  auto named = [](const std::string& name, size_t i) {
    return std::to_string(i) + ": " + (name.empty() ? "(unnamed)" : name);
  };
  if (ImGui::TreeNode("objects", "objects (%zu)", scene.objects.size())) {
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      const auto& o = scene.objects[i];
      ImGui::BulletText("%s  mesh %d, material %d, %zu instance(s)%s", named(o.name, i).c_str(), o.mesh,
                        o.material, o.transforms.size(), o.skin >= 0 ? ", skinned" : "");
    }
    ImGui::TreePop();
  }
  if (ImGui::TreeNode("meshes", "meshes (%zu)", scene.meshes.size())) {
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
      const auto& m = scene.meshes[i];
      ImGui::BulletText("%s  %zu vertices, %zu indices, %zu morph target(s)", named(m.name, i).c_str(),
                        m.vertices.size(), m.indices.size(), m.morphTargets.size());
    }
    ImGui::TreePop();
  }
  if (ImGui::TreeNode("materials", "materials (%zu)", scene.materials.size())) {
    for (size_t i = 0; i < scene.materials.size(); ++i)
      ImGui::BulletText("%s  effect %s", named(scene.materials[i].name, i).c_str(),
                        scene.materials[i].effect.c_str());
    ImGui::TreePop();
  }
  if (ImGui::TreeNode("cameras", "cameras (%zu)", scene.cameras.size())) {
    for (size_t i = 0; i < scene.cameras.size(); ++i)
      ImGui::BulletText("%s  %s", named(scene.cameras[i].name, i).c_str(),
                        scene.cameras[i].projection == scene::ProjectionType::Orthographic ? "orthographic"
                                                                                           : "perspective");
    ImGui::TreePop();
  }
  if (ImGui::TreeNode("lights", "lights (%zu)", scene.lights.size())) {
    for (size_t i = 0; i < scene.lights.size(); ++i) {
      const auto& l = scene.lights[i];
      ImGui::BulletText("%s  toward (%.2f, %.2f, %.2f), E (%.2f, %.2f, %.2f)", named(l.name, i).c_str(),
                        l.toLight.x, l.toLight.y, l.toLight.z, l.irradiance.x, l.irradiance.y,
                        l.irradiance.z);
    }
    ImGui::TreePop();
  }
  if (ImGui::TreeNode("animations", "animations (%zu)", scene.animations.size())) {
    for (size_t i = 0; i < scene.animations.size(); ++i)
      ImGui::BulletText("%s  %.3f .. %.3f s", named(scene.animations[i].name, i).c_str(),
                        scene.animations[i].start, scene.animations[i].end);
    ImGui::TreePop();
  }
}

bool drawMaterialEditor(scene::Material& m) {
  bool changed = false;
  changed |= ImGui::ColorEdit4("base colour", glm::value_ptr(m.baseColor), ImGuiColorEditFlags_Float);
  changed |= ImGui::ColorEdit3("specular", glm::value_ptr(m.specular), ImGuiColorEditFlags_Float);
  changed |=
      ImGui::SliderFloat("shininess m", &m.shininess, 1.0f, 512.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
  changed |= ImGui::ColorEdit3("emissive", glm::value_ptr(m.emissive), ImGuiColorEditFlags_Float);
  int shading = int(m.shading);
  if (ImGui::Combo("shading", &shading, "flat\0Gouraud\0Phong\0")) {
    m.shading = scene::ShadingFrequency(shading);
    changed = true;
  }
  if (m.alphaMode == scene::AlphaMode::Mask)
    changed |= ImGui::SliderFloat("alpha cutoff", &m.alphaCutoff, 0.0f, 1.0f);
  changed |= ImGui::Checkbox("unlit", &m.unlit);
  changed |= ImGui::Checkbox("double sided", &m.doubleSided); // keep last (tests click it)
  return changed;
}

bool drawPipelineToggles(render::FrameOptions& frame, const std::vector<int>& sampleCounts) {
  render::StateOverrides& o = frame.overrides;
  bool changed = false;
  int cull = overrideIndex(o.cull), polygon = overrideIndex(o.polygon), blend = overrideIndex(o.blend);
  int depth = o.depthTest ? (*o.depthTest ? 1 : 2) : 0;
  if (ImGui::Combo("cull mode", &cull, "effect's\0none\0front\0back\0front and back\0"))
    setOverride(o.cull, cull), changed = true;
  if (ImGui::Combo("polygon mode", &polygon, "effect's\0fill\0line\0point\0"))
    setOverride(o.polygon, polygon), changed = true;
  if (ImGui::Combo("depth test", &depth, "effect's\0on\0off\0")) {
    o.depthTest = depth == 0 ? std::nullopt : std::optional<bool>(depth == 1);
    changed = true;
  }
  if (ImGui::Combo("blend preset", &blend, "effect's\0off\0over\0premultiplied over\0additive\0"))
    setOverride(o.blend, blend), changed = true;
  for (int n : sampleCounts) {
    if (n != 1 && n != 4) continue; // the counts rtr's targets are built for
    ImGui::SameLine();
    const std::string label = std::to_string(n) + "x";
    if (ImGui::RadioButton(label.c_str(), frame.samples == n) && frame.samples != n) {
      frame.samples = n;
      changed = true;
    }
  }
  ImGui::SameLine();
  ImGui::TextUnformatted("samples");
  return changed;
}

void drawViewerPanels(ViewerSession& session, const FrameHistory& history) {
  bool edited = false;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(360, 0), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("rtr view")) {
    drawStatsPanel(session, history);
    if (ImGui::CollapsingHeader("animation", ImGuiTreeNodeFlags_DefaultOpen))
      edited |= drawAnimationPanel(session.clock());
    if (ImGui::CollapsingHeader("camera", ImGuiTreeNodeFlags_DefaultOpen)) drawCameraPanel(session);
    if (ImGui::CollapsingHeader("pipeline state"))
      edited |= drawPipelineToggles(session.frameOptions(), session.frames().device().sampleCounts);
    if (ImGui::CollapsingHeader("scene")) drawSceneTree(session.scene());
    if (ImGui::CollapsingHeader("materials")) {
      auto& materials = session.scene().materials;
      for (size_t i = 0; i < materials.size(); ++i) {
        ImGui::PushID(int(i));
        const std::string name =
            materials[i].name.empty() ? "material " + std::to_string(i) : materials[i].name;
        if (ImGui::TreeNode(name.c_str())) {
          edited |= drawMaterialEditor(materials[i]);
          ImGui::TreePop();
        }
        ImGui::PopID();
      }
    }
  }
  ImGui::End();
  if (edited) session.markEdited();
}

} // namespace rtr::app
