#include "app/window_shell.h"

namespace rtr::app {

Result<Shell> openShell(const ShellOptions& o) {
  Shell s;
  s.mode = o.mode;
  auto window = platform::Window::create({o.title, o.width, o.height});
  if (!window) return window.error();
  s.window = std::move(*window);
  auto ctx = vk::Context::create({o.device,
                                  o.validate,
                                  platform::Window::requiredInstanceExtensions(),
                                  {VK_KHR_SWAPCHAIN_EXTENSION_NAME}});
  if (!ctx) return ctx.error();
  s.ctx = std::move(*ctx);
  auto presenter = platform::Presenter::create(*s.ctx, *s.window, {o.mode, 2});
  if (!presenter) return presenter.error();
  s.presenter = std::move(*presenter);
  s.presenter->setCaptureOverlay(o.captureOverlay);
  if (o.overlay) {
    auto ui = platform::ImGuiLayer::create(*s.ctx, *s.window, *s.presenter);
    if (!ui) return ui.error();
    s.ui = std::move(*ui);
  }
  return s;
}

} // namespace rtr::app
