#pragma once
// A VkSwapchainKHR on a surface with its images and views, plus the choices made for it: the format (an
// 8-bit UNORM one, B8G8R8A8 or R8G8B8A8, so the bytes of a frame reach the screen unchanged), the present
// mode (what the caller asks for, or an Error naming the modes offered) and the image count (one more than
// the surface minimum, within its maximum). Images carry COLOR_ATTACHMENT, TRANSFER_DST (uploads) and
// TRANSFER_SRC (screenshots) usage.
// Limits: the surface must support the queue family of the Context; no HDR or wide-gamut colour spaces;
// recreation (resize) is a new Swapchain created with the old one as `oldSwapchain`.
#include "core/result.h"
#include "vk/context.h"

#include <memory>
#include <string>
#include <vector>

namespace rtr::vk {

struct SwapchainInfo {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VkExtent2D framebuffer{0, 0}; // window framebuffer size, used when the surface leaves the extent open
  VkPresentModeKHR presentMode = VK_PRESENT_MODE_FIFO_KHR;
  uint32_t minImages = 2;                        // at least this many images (frames in flight)
  VkFormat requiredFormat = VK_FORMAT_UNDEFINED; // on recreation: the format must not change
  VkSwapchainKHR oldSwapchain = VK_NULL_HANDLE;
};

// "fifo", "mailbox", "immediate", "fifo_relaxed" or the enum value as a number.
const char* presentModeName(VkPresentModeKHR mode);
// The present modes the surface offers, in the order the driver lists them.
Result<std::vector<VkPresentModeKHR>> surfacePresentModes(const Context& ctx, VkSurfaceKHR surface);

class Swapchain {
public:
  // Extent 0x0 (minimised) is not an error here: check zeroExtent() first and create nothing.
  static Result<std::unique_ptr<Swapchain>> create(const Context& ctx, const SwapchainInfo& info);
  // True when the surface's current extent is 0x0 (a minimised window).
  static Result<bool> zeroExtent(const Context& ctx, VkSurfaceKHR surface);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  VkSwapchainKHR handle() const { return swapchain_; }
  VkFormat format() const { return format_; }
  VkExtent2D extent() const { return extent_; }
  uint32_t imageCount() const { return uint32_t(images_.size()); }
  uint32_t minImageCount() const { return minImageCount_; }
  VkImage image(uint32_t i) const { return images_[i]; }
  VkImageView view(uint32_t i) const { return views_[i]; }

private:
  explicit Swapchain(const Context& ctx) : ctx_(ctx) {}
  const Context& ctx_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{0, 0};
  uint32_t minImageCount_ = 0;
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
};

} // namespace rtr::vk
