#pragma once
// The objects every rtr window opens, in order: the GLFW window, a Vulkan device with the window's
// extensions, the presenter, and (unless switched off) the ImGui overlay. Declared so that they go in
// reverse: the overlay before the presenter, the presenter (and its surface) before the device, the window
// last. A caller's device users (a Renderer, a Multipass) are declared after the shell, so they go first.
#include "core/result.h"
#include "platform/imgui_layer.h"
#include "platform/presenter.h"
#include "platform/window.h"
#include "vk/context.h"

#include <memory>
#include <string>

namespace rtr::app {

struct ShellOptions {
  std::string title = "rtr";
  int width = 1280, height = 720;
  std::string device;    // --device: index or name substring ("" = the default choice)
  bool validate = false; // --validate: VK_LAYER_KHRONOS_validation with synchronization validation
  platform::PresentMode mode = platform::PresentMode::Fifo;
  bool captureOverlay = false; // --screenshot-ui: captures include the overlay
  bool overlay = true;         // false with --no-ui
};

struct Shell {
  std::unique_ptr<platform::Window> window;
  std::unique_ptr<vk::Context> ctx;
  std::unique_ptr<platform::Presenter> presenter;
  std::unique_ptr<platform::ImGuiLayer> ui; // none with --no-ui
  platform::PresentMode mode = platform::PresentMode::Fifo;
};

// No display: Error "no display: use rtr render, or run under xvfb-run"; else the window's, device's,
// presenter's or overlay's Error.
Result<Shell> openShell(const ShellOptions& options);

} // namespace rtr::app
