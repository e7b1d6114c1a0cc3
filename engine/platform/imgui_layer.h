#pragma once
// Dear ImGui (libimgui-dev 1.86) on a Window and a Presenter: the ImGui context plus its GLFW and Vulkan
// backends. The Vulkan backend draws into Presenter::overlayRenderPass(). Limits: one layer per process
// (ImGui backends keep global state); no .ini file is written (io.IniFilename = nullptr), so runs are
// reproducible.
#include "core/result.h"
#include "vk/context.h"

#include <memory>
#include <vulkan/vulkan.h>

struct ImDrawData;

namespace rtr::platform {

class Window;
class Presenter;

class ImGuiLayer {
public:
  static Result<std::unique_ptr<ImGuiLayer>> create(const vk::Context& ctx, Window& window,
                                                    Presenter& presenter);
  ~ImGuiLayer(); // waits for the device to be idle before the backends go
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  void newFrame();      // ImGui::NewFrame; also sets window.input().uiWants*
  ImDrawData* render(); // ImGui::Render + draw data

private:
  ImGuiLayer() = default;
  const vk::Context* ctx_ = nullptr;
  Window* window_ = nullptr;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  bool glfwBackend_ = false, vulkanBackend_ = false;
};

} // namespace rtr::platform
