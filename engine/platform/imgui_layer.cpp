#include "platform/imgui_layer.h"

#include "platform/presenter.h"
#include "platform/window.h"
#include "vk/allocation.h"
#include "vk/check.h"

#include <algorithm>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <cstdio>
#include <cstdlib>
#include <imgui.h>

namespace rtr::platform {
namespace {

// The Vulkan backend reports results through this hook and carries on after it, so a failure cannot be
// returned: it aborts with the call named (tier (a) of vk/check.h). Limit: that includes the backend's
// own allocations (font atlas, growing vertex buffers), which the allocation seam does not count.
void checkImGuiVk(VkResult r) {
  if (r < 0) vk::fatalVkError("ImGui Vulkan backend", r, __FILE__, __LINE__);
}

} // namespace

Result<std::unique_ptr<ImGuiLayer>> ImGuiLayer::create(const vk::Context& ctx, Window& window,
                                                       Presenter& presenter) {
  if (ImGui::GetCurrentContext())
    return makeError("an ImGui layer already exists (one per process: the ImGui backends are global)");
  std::unique_ptr<ImGuiLayer> layer(new ImGuiLayer());
  layer->ctx_ = &ctx;
  layer->window_ = &window;

  // The font atlas is the only combined image sampler the backend allocates; a few spare sets for
  // callers that add textures (ImGui_ImplVulkan_AddTexture does not exist in 1.86, so few are needed).
  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16};
  VkDescriptorPoolCreateInfo pci = {VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pci.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pci.maxSets = 16;
  pci.poolSizeCount = 1;
  pci.pPoolSizes = &size;
  RTR_TRY(vk::vkAlloc("vkCreateDescriptorPool", "the overlay's descriptor pool",
                      [&] { return vkCreateDescriptorPool(ctx.device(), &pci, nullptr, &layer->pool_); }));
  ctx.name(VK_OBJECT_TYPE_DESCRIPTOR_POOL, layer->pool_, "imgui descriptors");

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr; // no imgui.ini in the user's folder; every run starts the same
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  // Installs callbacks that chain to the Window's (installed at Window::create), so both see events.
  if (!ImGui_ImplGlfw_InitForVulkan(window.handle(), true))
    return makeError("ImGui GLFW backend failed to start");
  layer->glfwBackend_ = true;

  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = ctx.instance();
  info.PhysicalDevice = ctx.physicalDevice();
  info.Device = ctx.device();
  info.QueueFamily = ctx.queueFamily();
  info.Queue = ctx.queue();
  info.DescriptorPool = layer->pool_;
  info.Subpass = 0;
  // The backend rotates ImageCount vertex/index buffer pairs, one per RenderDrawData call: it must be at
  // least the number of frames in flight, or a buffer would be rewritten while the GPU reads it.
  info.MinImageCount = std::max(2u, presenter.minImageCount());
  info.ImageCount =
      std::max({info.MinImageCount, presenter.imageCount(), uint32_t(presenter.framesInFlight())});
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = checkImGuiVk;
  if (!ImGui_ImplVulkan_Init(&info, presenter.overlayRenderPass()))
    return makeError("ImGui Vulkan backend failed to start");
  layer->vulkanBackend_ = true;
  bool fonts = false;
  auto uploaded =
      ctx.submitNow([&](VkCommandBuffer cmd) { fonts = ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
  if (!uploaded) return uploaded.error();
  if (!fonts) return makeError("ImGui font atlas upload failed");
  return layer;
}

ImGuiLayer::~ImGuiLayer() {
  if (ctx_ && ctx_->device()) vkDeviceWaitIdle(ctx_->device());
  if (vulkanBackend_) ImGui_ImplVulkan_Shutdown();
  if (glfwBackend_) ImGui_ImplGlfw_Shutdown();
  if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
  if (pool_) vkDestroyDescriptorPool(ctx_->device(), pool_, nullptr);
}

void ImGuiLayer::newFrame() {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  // WantCapture* reflect the previous frame's windows, which is what the input of this frame hit.
  const ImGuiIO& io = ImGui::GetIO();
  window_->input().uiWantsMouse = io.WantCaptureMouse;
  window_->input().uiWantsKeyboard = io.WantCaptureKeyboard;
}

ImDrawData* ImGuiLayer::render() {
  ImGui::Render();
  return ImGui::GetDrawData();
}

} // namespace rtr::platform
