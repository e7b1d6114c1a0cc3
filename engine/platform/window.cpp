#include "platform/window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <algorithm>
#include <chrono>

namespace rtr::platform {

// The GLFW callbacks: they only accumulate, pollEvents() hands the frame's events to InputState. The
// ImGui GLFW backend (installed later) chains to these, so both see every event.
struct WindowCallbacks {
  static Window* self(GLFWwindow* w) { return static_cast<Window*>(glfwGetWindowUserPointer(w)); }
  static void key(GLFWwindow* w, int key, int /*scancode*/, int action, int /*mods*/) {
    if (action == GLFW_PRESS && key != GLFW_KEY_UNKNOWN) self(w)->pendingKeys_.push_back(key);
  }
  static void button(GLFWwindow* w, int button, int action, int /*mods*/) {
    if (action == GLFW_PRESS && button >= 0 && button < 3) self(w)->pendingPressed_[button] = true;
  }
  static void scroll(GLFWwindow* w, double /*dx*/, double dy) { self(w)->pendingScroll_ += dy; }
};

bool InputState::keyDown(int glfwKey) const {
  if (std::find(keysHeld.begin(), keysHeld.end(), glfwKey) != keysHeld.end()) return true;
  return window && glfwKey >= GLFW_KEY_SPACE && glfwKey <= GLFW_KEY_LAST &&
         glfwGetKey(window, glfwKey) == GLFW_PRESS;
}

Result<std::unique_ptr<Window>> Window::create(const WindowInfo& info) {
  if (info.width <= 0 || info.height <= 0)
    return makeError("window size " + std::to_string(info.width) + "x" + std::to_string(info.height) +
                     ": expected positive width and height");
  // GLFW reports "DISPLAY missing" and the like through this callback; the one line below says it all.
  glfwSetErrorCallback([](int, const char*) {});
  if (glfwInit() != GLFW_TRUE) return makeError("no display: use rtr render, or run under xvfb-run");
  if (glfwVulkanSupported() != GLFW_TRUE) {
    glfwTerminate();
    return makeError("no Vulkan loader usable for windows (glfwVulkanSupported failed)");
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  GLFWwindow* w = glfwCreateWindow(info.width, info.height, info.title.c_str(), nullptr, nullptr);
  if (!w) {
    glfwTerminate();
    return makeError("no display: use rtr render, or run under xvfb-run");
  }
  std::unique_ptr<Window> window(new Window());
  window->window_ = w;
  window->input_.window = w;
  glfwSetWindowUserPointer(w, window.get());
  glfwSetKeyCallback(w, WindowCallbacks::key);
  glfwSetMouseButtonCallback(w, WindowCallbacks::button);
  glfwSetScrollCallback(w, WindowCallbacks::scroll);
  return window;
}

Window::~Window() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<const char*> Window::requiredInstanceExtensions() {
  uint32_t n = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&n);
  return names ? std::vector<const char*>(names, names + n) : std::vector<const char*>{};
}

Result<VkSurfaceKHR> Window::createSurface(VkInstance instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  const VkResult r = glfwCreateWindowSurface(instance, window_, nullptr, &surface);
  if (r != VK_SUCCESS)
    return makeError("cannot create a Vulkan surface for the window (VkResult " + std::to_string(int(r)) +
                     ")");
  return surface;
}

bool Window::shouldClose() const {
  return glfwWindowShouldClose(window_) == GLFW_TRUE;
}

void Window::requestClose() {
  glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

void Window::pollEvents() {
  glfwPollEvents();
  // Minimised: nothing can be presented, so sleep in the event loop instead of spinning.
  while (!shouldClose()) {
    const glm::ivec2 fb = framebufferSize();
    if (fb.x > 0 && fb.y > 0) break;
    glfwWaitEvents();
  }
  InputState& in = input_;
  double x = 0, y = 0;
  glfwGetCursorPos(window_, &x, &y);
  const glm::dvec2 mouse(x, y);
  in.mouseDelta = haveMouse_ ? mouse - lastMouse_ : glm::dvec2(0);
  in.mouse = mouse;
  lastMouse_ = mouse;
  haveMouse_ = true;
  for (int b = 0; b < 3; ++b) {
    in.buttons[b] = glfwGetMouseButton(window_, b) == GLFW_PRESS;
    in.pressed[b] = pendingPressed_[b];
    pendingPressed_[b] = false;
    // A click shorter than a frame: still held for this frame, so a drag of zero length is seen.
    in.buttons[b] = in.buttons[b] || in.pressed[b];
  }
  in.scroll = pendingScroll_;
  pendingScroll_ = 0;
  in.keysPressed.swap(pendingKeys_);
  pendingKeys_.clear();
}

glm::ivec2 Window::framebufferSize() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {w, h};
}

void Window::setSize(int width, int height) {
  glfwSetWindowSize(window_, width, height);
  // X servers apply the size asynchronously; wait (at most a second) until the framebuffer follows.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  while (framebufferSize() != glm::ivec2(width, height) && std::chrono::steady_clock::now() < deadline)
    glfwWaitEventsTimeout(0.01);
}

} // namespace rtr::platform
