#include "vk/swapchain.h"

#include "vk/allocation.h"
#include "vk/check.h"

#include <algorithm>

namespace rtr::vk {
namespace {

Result<VkSurfaceFormatKHR> chooseFormat(const Context& ctx, VkSurfaceKHR surface, VkFormat required) {
  uint32_t n = 0;
  RTR_TRY(vkTry(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice(), surface, &n, nullptr),
                "vkGetPhysicalDeviceSurfaceFormatsKHR"));
  std::vector<VkSurfaceFormatKHR> formats(n);
  RTR_TRY(vkTry(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice(), surface, &n, formats.data()),
                "vkGetPhysicalDeviceSurfaceFormatsKHR"));
  // UNORM, not SRGB: frames arrive encoded (as rtr render writes files), so the swapchain must store them
  // as they are; an SRGB swapchain would encode a second time.
  const VkFormat wanted[] = {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM};
  for (VkFormat w : wanted) {
    if (required != VK_FORMAT_UNDEFINED && w != required) continue;
    for (const auto& f : formats)
      if (f.format == w && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return f;
  }
  std::string offered;
  for (const auto& f : formats) offered += (offered.empty() ? "" : ", ") + std::to_string(int(f.format));
  return makeError("the window surface offers no B8G8R8A8_UNORM or R8G8B8A8_UNORM format (VkFormat values "
                   "offered: " +
                   offered + ")");
}

} // namespace

const char* presentModeName(VkPresentModeKHR mode) {
  switch (mode) {
  case VK_PRESENT_MODE_FIFO_KHR:
    return "fifo";
  case VK_PRESENT_MODE_MAILBOX_KHR:
    return "mailbox";
  case VK_PRESENT_MODE_IMMEDIATE_KHR:
    return "immediate";
  case VK_PRESENT_MODE_FIFO_RELAXED_KHR:
    return "fifo_relaxed";
  default:
    return "other";
  }
}

Result<std::vector<VkPresentModeKHR>> surfacePresentModes(const Context& ctx, VkSurfaceKHR surface) {
  uint32_t n = 0;
  RTR_TRY(vkTry(vkGetPhysicalDeviceSurfacePresentModesKHR(ctx.physicalDevice(), surface, &n, nullptr),
                "vkGetPhysicalDeviceSurfacePresentModesKHR"));
  std::vector<VkPresentModeKHR> modes(n);
  RTR_TRY(vkTry(vkGetPhysicalDeviceSurfacePresentModesKHR(ctx.physicalDevice(), surface, &n, modes.data()),
                "vkGetPhysicalDeviceSurfacePresentModesKHR"));
  return modes;
}

Result<bool> Swapchain::zeroExtent(const Context& ctx, VkSurfaceKHR surface) {
  VkSurfaceCapabilitiesKHR caps{};
  RTR_TRY(vkTry(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx.physicalDevice(), surface, &caps),
                "vkGetPhysicalDeviceSurfaceCapabilitiesKHR"));
  return caps.currentExtent.width == 0 || caps.currentExtent.height == 0;
}

Result<std::unique_ptr<Swapchain>> Swapchain::create(const Context& ctx, const SwapchainInfo& info) {
  VkBool32 supported = VK_FALSE;
  RTR_TRY(vkTry(
      vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physicalDevice(), ctx.queueFamily(), info.surface, &supported),
      "vkGetPhysicalDeviceSurfaceSupportKHR"));
  if (!supported)
    return makeError("device " + std::string(ctx.properties().deviceName) +
                     " cannot present to this window from its graphics queue");
  VkSurfaceCapabilitiesKHR caps{};
  RTR_TRY(vkTry(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx.physicalDevice(), info.surface, &caps),
                "vkGetPhysicalDeviceSurfaceCapabilitiesKHR"));
  const VkImageUsageFlags usage =
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  if ((caps.supportedUsageFlags & usage) != usage)
    return makeError("the window surface does not allow transfer usage of its images (needed to upload "
                     "frames and read screenshots)");
  auto format = chooseFormat(ctx, info.surface, info.requiredFormat);
  if (!format) return format.error();
  auto modes = surfacePresentModes(ctx, info.surface);
  if (!modes) return modes.error();
  if (std::find(modes->begin(), modes->end(), info.presentMode) == modes->end()) {
    std::string offered;
    for (auto m : *modes) offered += (offered.empty() ? "" : ", ") + std::string(presentModeName(m));
    return makeError(std::string("present mode ") + presentModeName(info.presentMode) +
                     " is not offered by this window surface (offered: " + offered + ")");
  }

  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) { // the surface takes the swapchain's size: use the framebuffer's
    extent.width = std::clamp(info.framebuffer.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height =
        std::clamp(info.framebuffer.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  uint32_t count = std::max(caps.minImageCount + 1, info.minImages);
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);

  std::unique_ptr<Swapchain> sc(new Swapchain(ctx));
  VkSwapchainCreateInfoKHR ci = {VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  ci.surface = info.surface;
  ci.minImageCount = count;
  ci.imageFormat = format->format;
  ci.imageColorSpace = format->colorSpace;
  ci.imageExtent = extent;
  ci.imageArrayLayers = 1;
  ci.imageUsage = usage;
  ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.preTransform = (caps.supportedTransforms & VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR)
                        ? VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR
                        : caps.currentTransform;
  ci.compositeAlpha =
      (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
          ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
          : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & ~(caps.supportedCompositeAlpha - 1));
  ci.presentMode = info.presentMode;
  ci.clipped = VK_TRUE;
  ci.oldSwapchain = info.oldSwapchain;
  RTR_TRY(vkAlloc("vkCreateSwapchainKHR",
                  "the swapchain " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                      " with " + std::to_string(count) + " images",
                  [&] { return vkCreateSwapchainKHR(ctx.device(), &ci, nullptr, &sc->swapchain_); }));
  ctx.name(VK_OBJECT_TYPE_SWAPCHAIN_KHR, sc->swapchain_, "swapchain");
  sc->format_ = format->format;
  sc->extent_ = extent;
  sc->minImageCount_ = count;

  uint32_t n = 0;
  RTR_TRY(
      vkTry(vkGetSwapchainImagesKHR(ctx.device(), sc->swapchain_, &n, nullptr), "vkGetSwapchainImagesKHR"));
  sc->images_.resize(n);
  RTR_TRY(vkTry(vkGetSwapchainImagesKHR(ctx.device(), sc->swapchain_, &n, sc->images_.data()),
                "vkGetSwapchainImagesKHR"));
  for (uint32_t i = 0; i < n; ++i) {
    VkImageViewCreateInfo vi = {VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = sc->images_[i];
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = sc->format_;
    vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    RTR_TRY(vkAlloc("vkCreateImageView", "swapchain view " + std::to_string(i),
                    [&] { return vkCreateImageView(ctx.device(), &vi, nullptr, &view); }));
    sc->views_.push_back(view);
    ctx.name(VK_OBJECT_TYPE_IMAGE, sc->images_[i], "swapchain image " + std::to_string(i));
    ctx.name(VK_OBJECT_TYPE_IMAGE_VIEW, view, "swapchain view " + std::to_string(i));
  }
  return sc;
}

Swapchain::~Swapchain() {
  for (VkImageView v : views_) vkDestroyImageView(ctx_.device(), v, nullptr);
  if (swapchain_) vkDestroySwapchainKHR(ctx_.device(), swapchain_, nullptr);
}

} // namespace rtr::vk
