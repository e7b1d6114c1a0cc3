#pragma once
// A GLFW window for Vulkan (GLFW_NO_API) and one frame of its input. RAII: the window is destroyed (and
// GLFW terminated) with the object. Limits: one window per process (GLFW is initialised per Window and
// terminated when it goes); mouse buttons left/right/middle only; no gamepad, no text input here (the
// ImGui GLFW backend installs its own callbacks and chains to ours).
#include "core/result.h"

#include <glm/vec2.hpp>
#include <memory>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace rtr::platform {

struct InputState {                                   // one frame of input, filled by Window::pollEvents()
  glm::dvec2 mouse{0};                                // cursor, window pixels, top-left origin
  glm::dvec2 mouseDelta{0};                           // since the last poll
  bool buttons[3] = {};                               // left, right, middle held
  bool pressed[3] = {};                               // went down this frame
  double scroll = 0;                                  // wheel steps this frame
  std::vector<int> keysPressed;                       // GLFW_KEY_* that went down this frame
  std::vector<int> keysHeld;                          // held besides the window's (scripted input, tests)
  bool keyDown(int glfwKey) const;                    // held now (the window's keys or keysHeld)
  bool uiWantsMouse = false, uiWantsKeyboard = false; // ImGui captured them (set by ImGuiLayer)

  // Set by Window (not part of the contract): the window the held-key query asks.
  GLFWwindow* window = nullptr;
};

struct WindowInfo {
  std::string title = "rtr";
  int width = 1280, height = 720;
};

class Window {
public:
  // No display (glfwInit fails / no DISPLAY): Error "no display: use rtr render, or run under xvfb-run".
  static Result<std::unique_ptr<Window>> create(const WindowInfo& info);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // Instance extensions GLFW needs for surfaces (VK_KHR_surface + the platform's); valid after create.
  static std::vector<const char*> requiredInstanceExtensions();
  // The caller destroys the surface (Presenter does).
  Result<VkSurfaceKHR> createSurface(VkInstance instance) const;

  GLFWwindow* handle() const { return window_; }
  bool shouldClose() const;
  void requestClose();
  // Fills input(); waits (glfwWaitEvents) while minimised (framebuffer 0x0) until restored or closed.
  void pollEvents();
  glm::ivec2 framebufferSize() const;
  // Resizes the window (glfwSetWindowSize) and waits briefly for the framebuffer to follow (tests).
  void setSize(int width, int height);

  const InputState& input() const { return input_; }
  InputState& input() { return input_; }

private:
  Window() = default;
  friend struct WindowCallbacks;
  GLFWwindow* window_ = nullptr;
  InputState input_;
  // Accumulated by the GLFW callbacks between polls, moved into input_ by pollEvents().
  double pendingScroll_ = 0;
  bool pendingPressed_[3] = {};
  std::vector<int> pendingKeys_;
  glm::dvec2 lastMouse_{0};
  bool haveMouse_ = false;
};

} // namespace rtr::platform
