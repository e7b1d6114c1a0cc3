#include "platform/presenter.h"

#include "core/image_convert.h"
#include "platform/present_record.h"
#include "platform/window.h"
#include "vk/allocation.h"
#include "vk/check.h"
#include "vk/resources.h"
#include "vk/swapchain.h"

#include <algorithm>
#include <backends/imgui_impl_vulkan.h>
#include <cstring>
#include <imgui.h>

namespace rtr::platform {
namespace {

VkPresentModeKHR toVk(PresentMode m) {
  switch (m) {
  case PresentMode::Mailbox:
    return VK_PRESENT_MODE_MAILBOX_KHR;
  case PresentMode::Immediate:
    return VK_PRESENT_MODE_IMMEDIATE_KHR;
  case PresentMode::Fifo:
    break;
  }
  return VK_PRESENT_MODE_FIFO_KHR;
}

// Load the uploaded frame, draw the overlay, leave the image ready to present. The frame was written by
// transfers recorded before the pass with an explicit barrier into COLOR_ATTACHMENT_OPTIMAL, so the pass
// starts in that layout and needs no transition of its own at the start.
Result<VkRenderPass> createOverlayPass(const vk::Context& ctx, VkFormat format) {
  VkAttachmentDescription att{};
  att.format = format;
  att.samples = VK_SAMPLE_COUNT_1_BIT;
  att.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  att.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  att.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  att.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  att.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = 1;
  sub.pColorAttachments = &ref;
  VkSubpassDependency deps[2]{};
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[1].srcSubpass = 0;
  deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[1].dstStageMask = VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT;
  VkRenderPassCreateInfo ci = {VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  ci.attachmentCount = 1;
  ci.pAttachments = &att;
  ci.subpassCount = 1;
  ci.pSubpasses = &sub;
  ci.dependencyCount = 2;
  ci.pDependencies = deps;
  VkRenderPass pass = VK_NULL_HANDLE;
  RTR_TRY(vk::vkAlloc("vkCreateRenderPass", "the overlay render pass",
                      [&] { return vkCreateRenderPass(ctx.device(), &ci, nullptr, &pass); }));
  ctx.name(VK_OBJECT_TYPE_RENDER_PASS, pass, "overlay pass");
  return pass;
}

} // namespace

Result<PresentMode> parsePresentMode(const std::string& name) {
  if (name == "fifo") return PresentMode::Fifo;
  if (name == "mailbox") return PresentMode::Mailbox;
  if (name == "immediate") return PresentMode::Immediate;
  return makeError("--present " + name + ": expected fifo, mailbox or immediate");
}

const char* presentModeName(PresentMode mode) {
  return vk::presentModeName(toVk(mode));
}

struct Presenter::Impl {
  struct Frame {
    VkFence fence = VK_NULL_HANDLE;        // signalled when the frame's submission is done
    VkSemaphore acquired = VK_NULL_HANDLE; // the swapchain image is ours
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    vk::UniqueBuffer staging;       // the frame's bytes in the swapchain's channel order
    vk::UniqueBuffer readback;      // the swapchain image before the overlay (capture only)
    vk::UniqueQueryPool timestamps; // around the upload + overlay pass (absent without timestamps)
    bool stamped = false;           // the last submission wrote them
  };

  Impl(const vk::Context& c, Window& w, const PresenterInfo& i) : ctx(c), window(w), info(i) {}
  const vk::Context& ctx;
  Window& window;
  PresenterInfo info;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  std::unique_ptr<vk::Swapchain> swapchain;
  VkRenderPass pass = VK_NULL_HANDLE;
  std::vector<VkFramebuffer> framebuffers;
  VkCommandPool pool = VK_NULL_HANDLE;
  std::vector<Frame> frames;
  uint32_t frameIndex = 0;
  // Render-finished semaphores, one per swapchain image: the present of image i waits on semaphores[i],
  // and image i is only acquired again after that present, so reuse is safe. They are never destroyed
  // before the end (a present may still wait on one when the swapchain is recreated), only added to.
  std::vector<VkSemaphore> renderFinished;
  bool outOfDate = false;
  uint32_t timestampBits = 0;
  glm::ivec2 builtFor{0}; // the window framebuffer size the swapchain was made for

  Result<void> recreate();
  void destroyFramebuffers();
  ~Impl();
};

Presenter::Impl::~Impl() {
  if (ctx.device()) vkDeviceWaitIdle(ctx.device());
  destroyFramebuffers();
  swapchain.reset();
  for (auto& f : frames) {
    vkDestroyFence(ctx.device(), f.fence, nullptr);
    vkDestroySemaphore(ctx.device(), f.acquired, nullptr);
  }
  frames.clear();
  for (VkSemaphore s : renderFinished) vkDestroySemaphore(ctx.device(), s, nullptr);
  if (pool) vkDestroyCommandPool(ctx.device(), pool, nullptr);
  if (pass) vkDestroyRenderPass(ctx.device(), pass, nullptr);
  if (surface) vkDestroySurfaceKHR(ctx.instance(), surface, nullptr);
}

void Presenter::Impl::destroyFramebuffers() {
  for (VkFramebuffer fb : framebuffers) vkDestroyFramebuffer(ctx.device(), fb, nullptr);
  framebuffers.clear();
}

// A new swapchain at the window's current size (the old one is handed over as oldSwapchain and destroyed
// once the queue is idle). Nothing is created while the window is minimised.
Result<void> Presenter::Impl::recreate() {
  RTR_TRY(vk::allocTry(vkQueueWaitIdle(ctx.queue()), "vkQueueWaitIdle", "the swapchain's recreation"));
  auto zero = vk::Swapchain::zeroExtent(ctx, surface);
  if (!zero) return zero.error();
  if (*zero) return {};
  const glm::ivec2 fb = window.framebufferSize();
  builtFor = fb;
  vk::SwapchainInfo si;
  si.surface = surface;
  si.framebuffer = {uint32_t(std::max(fb.x, 1)), uint32_t(std::max(fb.y, 1))};
  si.presentMode = toVk(info.mode);
  si.minImages = uint32_t(info.framesInFlight);
  si.requiredFormat = swapchain ? swapchain->format() : VK_FORMAT_UNDEFINED;
  si.oldSwapchain = swapchain ? swapchain->handle() : VK_NULL_HANDLE;
  auto next = vk::Swapchain::create(ctx, si);
  if (!next) return next.error();
  destroyFramebuffers();
  swapchain = std::move(*next);
  if (!pass) {
    auto made = createOverlayPass(ctx, swapchain->format());
    if (!made) return made.error();
    pass = *made;
  }
  for (uint32_t i = 0; i < swapchain->imageCount(); ++i) {
    VkImageView view = swapchain->view(i);
    VkFramebufferCreateInfo ci = {VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    ci.renderPass = pass;
    ci.attachmentCount = 1;
    ci.pAttachments = &view;
    ci.width = swapchain->extent().width;
    ci.height = swapchain->extent().height;
    ci.layers = 1;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    RTR_TRY(vk::vkAlloc("vkCreateFramebuffer", "swapchain framebuffer " + std::to_string(i),
                        [&] { return vkCreateFramebuffer(ctx.device(), &ci, nullptr, &framebuffer); }));
    framebuffers.push_back(framebuffer);
  }
  while (renderFinished.size() < swapchain->imageCount()) {
    VkSemaphoreCreateInfo ci = {VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore s = VK_NULL_HANDLE;
    RTR_TRY(vk::vkAlloc("vkCreateSemaphore", "a render-finished semaphore",
                        [&] { return vkCreateSemaphore(ctx.device(), &ci, nullptr, &s); }));
    ctx.name(VK_OBJECT_TYPE_SEMAPHORE, s, "render finished " + std::to_string(renderFinished.size()));
    renderFinished.push_back(s);
  }
  outOfDate = false;
  return {};
}

Presenter::Presenter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Presenter::~Presenter() = default;

Result<std::unique_ptr<Presenter>> Presenter::create(const vk::Context& ctx, Window& window,
                                                     const PresenterInfo& info) {
  if (info.framesInFlight < 1 || info.framesInFlight > 4)
    return makeError("frames in flight " + std::to_string(info.framesInFlight) + ": expected 1 to 4");
  auto impl = std::make_unique<Impl>(ctx, window, info);
  auto surface = window.createSurface(ctx.instance());
  if (!surface) return surface.error();
  impl->surface = *surface;
  // Present mode first, so an unavailable one is reported even while the window is minimised.
  auto modes = vk::surfacePresentModes(ctx, impl->surface);
  if (!modes) return modes.error();
  if (std::find(modes->begin(), modes->end(), toVk(info.mode)) == modes->end()) {
    std::string offered;
    for (auto m : *modes) offered += (offered.empty() ? "" : ", ") + std::string(vk::presentModeName(m));
    return makeError(std::string("--present ") + presentModeName(info.mode) +
                     ": not offered by this window surface (offered: " + offered + ")");
  }
  RTR_TRY(impl->recreate());
  if (!impl->swapchain) return makeError("the window is minimised: nothing to present to");

  VkCommandPoolCreateInfo pci = {VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = ctx.queueFamily();
  RTR_TRY(vk::vkAlloc("vkCreateCommandPool", "the present command pool",
                      [&] { return vkCreateCommandPool(ctx.device(), &pci, nullptr, &impl->pool); }));
  impl->frames.resize(size_t(info.framesInFlight));
  for (size_t i = 0; i < impl->frames.size(); ++i) {
    auto& f = impl->frames[i];
    VkFenceCreateInfo fci = {VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fci.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    RTR_TRY(vk::vkAlloc("vkCreateFence", "present fence " + std::to_string(i),
                        [&] { return vkCreateFence(ctx.device(), &fci, nullptr, &f.fence); }));
    VkSemaphoreCreateInfo sci = {VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    RTR_TRY(vk::vkAlloc("vkCreateSemaphore", "image-acquired semaphore " + std::to_string(i),
                        [&] { return vkCreateSemaphore(ctx.device(), &sci, nullptr, &f.acquired); }));
    VkCommandBufferAllocateInfo ai = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = impl->pool;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    RTR_TRY(vk::vkAlloc("vkAllocateCommandBuffers", "present commands " + std::to_string(i),
                        [&] { return vkAllocateCommandBuffers(ctx.device(), &ai, &f.cmd); }));
    const std::string n = std::to_string(i);
    ctx.name(VK_OBJECT_TYPE_FENCE, f.fence, "present fence " + n);
    ctx.name(VK_OBJECT_TYPE_SEMAPHORE, f.acquired, "image acquired " + n);
    ctx.name(VK_OBJECT_TYPE_COMMAND_BUFFER, f.cmd, "present commands " + n);
    auto timestamps = vk::makeTimestampPool(ctx, 2, "present timestamps " + n, impl->timestampBits);
    if (!timestamps) return timestamps.error();
    f.timestamps = std::move(*timestamps);
  }
  return std::unique_ptr<Presenter>(new Presenter(std::move(impl)));
}

VkRenderPass Presenter::overlayRenderPass() const {
  return impl_->pass;
}
uint32_t Presenter::imageCount() const {
  return impl_->swapchain ? impl_->swapchain->imageCount() : 0;
}
uint32_t Presenter::minImageCount() const {
  return impl_->swapchain ? impl_->swapchain->minImageCount() : 0;
}
VkExtent2D Presenter::extent() const {
  return impl_->swapchain ? impl_->swapchain->extent() : VkExtent2D{0, 0};
}
int Presenter::framesInFlight() const {
  return impl_->info.framesInFlight;
}

Result<void> Presenter::waitIdle() {
  return vk::vkTry(vkDeviceWaitIdle(impl_->ctx.device()), "vkDeviceWaitIdle");
}

Result<rtr::Image> Presenter::present(const rtr::Image& frame, ImDrawData* overlay, bool capture) {
  Impl& m = *impl_;
  const glm::ivec2 fb = m.window.framebufferSize();
  if (fb.x <= 0 || fb.y <= 0) return rtr::Image{}; // minimised: skip
  // A new framebuffer size means a new swapchain even before the driver says out-of-date (X11 drivers may
  // keep presenting a stretched image, or only report SUBOPTIMAL).
  if (m.outOfDate || !m.swapchain || fb != m.builtFor) {
    RTR_TRY(m.recreate());
    ++recreations_;
  }
  if (!m.swapchain) return rtr::Image{};

  Impl::Frame& f = m.frames[m.frameIndex];
  RTR_TRY(vk::allocTry(vkWaitForFences(m.ctx.device(), 1, &f.fence, VK_TRUE, UINT64_MAX), "vkWaitForFences",
                       "the previous present"));
  // The slot's buffers are free now; fill (and grow) them before an image is acquired, so a failure here
  // leaves no acquired image behind. The format survives recreation; a new extent is handled below.
  RTR_TRY(fillStaging(m.ctx, frame, m.swapchain->format(), f.staging));
  if (capture) RTR_TRY(ensureReadback(m.ctx, m.swapchain->extent(), f.readback));
  if (f.stamped) { // this frame slot's previous submission is done: its pass time is known
    uint64_t ticks[2] = {};
    if (vkGetQueryPoolResults(m.ctx.device(), f.timestamps.get(), 0, 2, sizeof ticks, ticks, sizeof ticks[0],
                              VK_QUERY_RESULT_64_BIT) == VK_SUCCESS) {
      const uint64_t mask = m.timestampBits >= 64 ? ~0ull : (1ull << m.timestampBits) - 1;
      lastPassMs_ =
          double((ticks[1] - ticks[0]) & mask) * double(m.ctx.properties().limits.timestampPeriod) * 1e-6;
    }
  }
  uint32_t imageIndex = 0;
  VkResult acquired = VK_ERROR_OUT_OF_DATE_KHR;
  for (int attempt = 0; attempt < 3 && acquired == VK_ERROR_OUT_OF_DATE_KHR; ++attempt) {
    if (attempt > 0) {
      RTR_TRY(m.recreate());
      ++recreations_;
      if (!m.swapchain) return rtr::Image{};
    }
    acquired = vkAcquireNextImageKHR(m.ctx.device(), m.swapchain->handle(), UINT64_MAX, f.acquired,
                                     VK_NULL_HANDLE, &imageIndex);
  }
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) return rtr::Image{}; // the window keeps changing: next frame
  RTR_TRY(vk::vkTry(acquired, "vkAcquireNextImageKHR"));
  if (acquired == VK_SUBOPTIMAL_KHR) m.outOfDate = true;

  const VkExtent2D extent = m.swapchain->extent();
  PresentTarget target{m.swapchain->image(imageIndex), m.framebuffers[imageIndex], m.pass, extent,
                       m.swapchain->format()};
  if (capture) RTR_TRY(ensureReadback(m.ctx, extent, f.readback)); // grown when recreated bigger
  RTR_TRY(vk::allocTry(vkResetCommandBuffer(f.cmd, 0), "vkResetCommandBuffer", "the present commands"));
  RTR_TRY(recordPresent(f.cmd, target, frame, f.staging, capture ? &f.readback : nullptr, overlay,
                        captureOverlay_, f.timestamps ? f.timestamps.get() : VK_NULL_HANDLE));
  // Reset only once nothing can fail before the submit that signals it again (the next wait needs that).
  RTR_TRY(vk::allocTry(vkResetFences(m.ctx.device(), 1, &f.fence), "vkResetFences", "the present fence"));
  f.stamped = bool(f.timestamps);

  VkSemaphoreSubmitInfo wait = {VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = f.acquired;
  wait.stageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT; // the first use of the image is a transfer
  VkSemaphoreSubmitInfo signal = {VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = m.renderFinished[imageIndex];
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkCommandBufferSubmitInfo cmdInfo = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmdInfo.commandBuffer = f.cmd;
  VkSubmitInfo2 submit = {VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.waitSemaphoreInfoCount = 1;
  submit.pWaitSemaphoreInfos = &wait;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmdInfo;
  submit.signalSemaphoreInfoCount = 1;
  submit.pSignalSemaphoreInfos = &signal;
  RTR_TRY(vk::vkAlloc("vkQueueSubmit2", "the present submission",
                      [&] { return vkQueueSubmit2(m.ctx.queue(), 1, &submit, f.fence); }));

  VkSwapchainKHR sc = m.swapchain->handle();
  VkPresentInfoKHR pi = {VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = &m.renderFinished[imageIndex];
  pi.swapchainCount = 1;
  pi.pSwapchains = &sc;
  pi.pImageIndices = &imageIndex;
  const VkResult presented = vkQueuePresentKHR(m.ctx.queue(), &pi);
  if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR)
    m.outOfDate = true;
  else
    RTR_TRY(vk::vkTry(presented, "vkQueuePresentKHR"));
  m.frameIndex = (m.frameIndex + 1) % uint32_t(m.frames.size());

  if (!capture) return rtr::Image{};
  RTR_TRY(vk::allocTry(vkWaitForFences(m.ctx.device(), 1, &f.fence, VK_TRUE, UINT64_MAX), "vkWaitForFences",
                       "the screenshot copy"));
  const bool srgb = frame.type == PixelType::U8 && frame.srgb;
  return readCapture(f.readback, extent, target.format, srgb);
}

} // namespace rtr::platform
