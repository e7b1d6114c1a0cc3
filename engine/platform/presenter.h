#pragma once
// Presentation of host images in a window: the swapchain (vk/swapchain.h), per-frame synchronisation, the
// upload of a host image into the swapchain image, the ImGui overlay pass, and screenshot readback.
// Frames in flight: each has a fence, an acquire semaphore, a command buffer and a staging buffer; the
// render-finished semaphore is one PER SWAPCHAIN IMAGE (a present may still wait on it when the same frame
// slot comes round again, so it cannot belong to the frame). Limits: the frame is shown 1:1 at the
// top-left, no scaling; the swapchain format is a UNORM 8-bit one (the frame's bytes are shown as they
// are, already encoded as rtr render writes them), so the overlay is blended in encoded space too.
#include "core/image.h"
#include "core/result.h"
#include "vk/context.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vulkan/vulkan.h>

struct ImDrawData;

namespace rtr::vk {
class Swapchain;
}

namespace rtr::platform {

class Window;

enum class PresentMode { Fifo, Mailbox, Immediate }; // --present; Fifo always offered

// "fifo" / "mailbox" / "immediate"; anything else is an Error naming the three.
Result<PresentMode> parsePresentMode(const std::string& name);
const char* presentModeName(PresentMode mode);

struct PresenterInfo {
  PresentMode mode = PresentMode::Fifo;
  int framesInFlight = 2;
};

class Presenter {
public:
  // ctx must have been created with Window::requiredInstanceExtensions() and VK_KHR_swapchain.
  // An unavailable present mode is an Error naming the modes offered.
  static Result<std::unique_ptr<Presenter>> create(const vk::Context& ctx, Window& window,
                                                   const PresenterInfo& info);
  ~Presenter();
  Presenter(const Presenter&) = delete;
  Presenter& operator=(const Presenter&) = delete;

  // The overlay render pass (load the uploaded frame, store; final layout PRESENT_SRC). Stays valid
  // across swapchain recreation (the format does not change).
  VkRenderPass overlayRenderPass() const;
  uint32_t imageCount() const;
  uint32_t minImageCount() const;
  VkExtent2D extent() const;
  int framesInFlight() const;

  // Shows `frame` (RGBA8 bytes as they are, e.g. already sRGB-encoded, or RGBA32F clamped) 1:1 at the
  // top-left (a frame smaller/larger than the swapchain is clipped / letterboxed black), then the ImGui
  // draw data on top (nullptr: none). With `capture`, returns the swapchain image's pixels read back
  // BEFORE the overlay (RGBA8, as presented), else an empty Image. Recreates the swapchain on
  // resize/out-of-date; skips (returns empty, no error) while minimised.
  Result<rtr::Image> present(const rtr::Image& frame, ImDrawData* overlay, bool capture);
  Result<void> waitIdle();
  // Captures include the overlay (what the window shows) instead: for documentation pictures
  // (--screenshot-ui); tests compare frames without it.
  void setCaptureOverlay(bool on) { captureOverlay_ = on; }
  // GPU time of the presenter's own pass (frame upload into the swapchain image + overlay) for the most
  // recent frame known to be done (frames in flight earlier), from timestamp queries; none before that.
  std::optional<double> lastPassMilliseconds() const { return lastPassMs_; }

  // Swapchain recreations so far (tests check that a resize really recreated it).
  int recreations() const { return recreations_; }

private:
  struct Impl;
  explicit Presenter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  int recreations_ = 0;
  bool captureOverlay_ = false;
  std::optional<double> lastPassMs_;
};

} // namespace rtr::platform
