#include "raw_spheres.h"

#include "raw_context.h"
#include "raw_pipeline.h"
#include "raw_resources.h"
#include "spheres_scene.h"
#include "vk_check.h"

namespace rtr::rawbench {

struct RawSpheres::State {
  Config config;
  MessageSink sink; // the messenger's user data: lives as long as the context
  Context ctx;
  std::string deviceName;
  VkExtent2D extent{};
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkCommandPool pool = VK_NULL_HANDLE;
  Buffer vertices, indices, offsets, readback;
  Image color;   // single-sample target: drawn into at 1x, the resolve attachment at 4x; read back
  Image msColor; // 4x only: transient multisampled colour
  Image depth;
  VkRenderPass pass = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkCommandBuffer frameCmd = VK_NULL_HANDLE;    // recorded once: the whole render pass
  VkCommandBuffer readbackCmd = VK_NULL_HANDLE; // recorded once: colour target -> readback buffer
  VkFence frameFence = VK_NULL_HANDLE;
  VkFence readbackFence = VK_NULL_HANDLE;
  uint64_t framesRendered = 0;

  ~State();
};

namespace {

const char* checkConfig(const Config& c) {
  if (c.n < 1 || c.n > 256) return "n must be in 1..256";
  if (c.samples != 1 && c.samples != 4) return "samples must be 1 or 4";
  if (c.width < 1 || c.height < 1 || c.width > 8192 || c.height > 8192)
    return "width and height must be in 1..8192";
  return nullptr;
}

bool checkSupport(const RawSpheres::State& s, std::string* error) {
  VkFormatProperties color, depth;
  vkGetPhysicalDeviceFormatProperties(s.ctx.physical, kColorFormat, &color);
  vkGetPhysicalDeviceFormatProperties(s.ctx.physical, kDepthFormat, &depth);
  const VkPhysicalDeviceLimits& limits = s.ctx.properties.limits;
  std::string device = "device '" + s.deviceName + "'";
  if (!(color.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT) ||
      !(color.optimalTilingFeatures & VK_FORMAT_FEATURE_TRANSFER_SRC_BIT))
    *error = device + " cannot render to and copy from VK_FORMAT_R8G8B8A8_SRGB";
  else if (!(depth.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT))
    *error = device + " has no VK_FORMAT_D32_SFLOAT depth attachment";
  else if (!(limits.framebufferColorSampleCounts & s.samples) ||
           !(limits.framebufferDepthSampleCounts & s.samples))
    *error = device + " does not support " + std::to_string(s.config.samples) + "x MSAA";
  else if (s.extent.width > limits.maxFramebufferWidth || s.extent.height > limits.maxFramebufferHeight)
    *error =
        device + " cannot render " + std::to_string(s.extent.width) + "x" + std::to_string(s.extent.height);
  else
    return true;
  return false;
}

void createBuffers(RawSpheres::State& s) {
  SphereMesh mesh = buildSphereMesh();
  std::vector<glm::vec3> offsets = gridOffsets(s.config.n);
  s.vertices =
      createDeviceLocalBuffer(s.ctx, s.pool, mesh.vertices.data(),
                              mesh.vertices.size() * sizeof(SphereVertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  s.indices =
      createDeviceLocalBuffer(s.ctx, s.pool, mesh.indices.data(), mesh.indices.size() * sizeof(uint16_t),
                              VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  if (s.config.variant == Variant::Instanced)
    s.offsets = createDeviceLocalBuffer(s.ctx, s.pool, offsets.data(), offsets.size() * sizeof(glm::vec3),
                                        VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  // Host reads of the readback are cached where the device offers it (lavapipe: all memory is host memory).
  s.readback = createBuffer(s.ctx, VkDeviceSize(s.extent.width) * s.extent.height * 4,
                            VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                            VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
}

void createTargets(RawSpheres::State& s) {
  bool msaa = s.samples != VK_SAMPLE_COUNT_1_BIT;
  constexpr VkImageUsageFlags kTransient =
      VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT; // never stored: contents die with the render pass
  s.color = createImage(s.ctx, kColorFormat, s.extent, VK_SAMPLE_COUNT_1_BIT,
                        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                        VK_IMAGE_ASPECT_COLOR_BIT);
  if (msaa)
    s.msColor = createImage(s.ctx, kColorFormat, s.extent, s.samples,
                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | kTransient, VK_IMAGE_ASPECT_COLOR_BIT);
  s.depth = createImage(s.ctx, kDepthFormat, s.extent, s.samples,
                        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | kTransient, VK_IMAGE_ASPECT_DEPTH_BIT);

  s.pass = createRenderPass(s.ctx.device, s.samples);
  VkImageView views[3] = {msaa ? s.msColor.view : s.color.view, s.depth.view, s.color.view};
  VkFramebufferCreateInfo info = {VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  info.renderPass = s.pass;
  info.attachmentCount = msaa ? 3 : 2;
  info.pAttachments = views;
  info.width = s.extent.width;
  info.height = s.extent.height;
  info.layers = 1;
  RAW_VK_CHECK(vkCreateFramebuffer(s.ctx.device, &info, nullptr, &s.framebuffer));
}

// Allocates a primary command buffer, records it with `record` and ends it (re-submittable, not one-time).
template <class Record>
VkCommandBuffer recordCommandBuffer(const RawSpheres::State& s, Record record) {
  VkCommandBufferAllocateInfo alloc = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = s.pool;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  RAW_VK_CHECK(vkAllocateCommandBuffers(s.ctx.device, &alloc, &cmd));
  VkCommandBufferBeginInfo begin = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO}; // re-submittable
  RAW_VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  record(s, cmd);
  RAW_VK_CHECK(vkEndCommandBuffer(cmd));
  return cmd;
}

// The timed work: one render pass, recorded once.
void recordRenderPass(const RawSpheres::State& s, VkCommandBuffer cmd) {
  VkClearValue clears[2] = {};
  clears[0].color = {{0.05f, 0.05f, 0.05f, 1.0f}}; // linear; stored sRGB-encoded (~63/255)
  clears[1].depthStencil = {1.0f, 0};
  VkRenderPassBeginInfo begin = {VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = s.pass;
  begin.framebuffer = s.framebuffer;
  begin.renderArea = {{0, 0}, s.extent};
  begin.clearValueCount = 2; // the resolve attachment (4x) is not cleared
  begin.pClearValues = clears;
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, s.pipeline);

  SpheresCamera camera = spheresCamera(s.config.n, s.config.width, s.config.height);
  struct VertexPush {
    glm::mat4 viewProj;
    glm::vec4 offset;
  } vertexPush = {camera.viewProj, glm::vec4(0.0f)};
  static_assert(sizeof(VertexPush) == kPushEyeOffset);
  vkCmdPushConstants(cmd, s.layout, VK_SHADER_STAGE_VERTEX_BIT, kPushViewProjOffset, sizeof(vertexPush),
                     &vertexPush);
  vkCmdPushConstants(cmd, s.layout, VK_SHADER_STAGE_FRAGMENT_BIT, kPushEyeOffset, sizeof(glm::vec4),
                     &camera.eye);

  VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &s.vertices.buffer, &zero);
  vkCmdBindIndexBuffer(cmd, s.indices.buffer, 0, VK_INDEX_TYPE_UINT16);
  uint32_t count = uint32_t(s.config.n) * uint32_t(s.config.n);
  if (s.config.variant == Variant::Instanced) {
    vkCmdBindVertexBuffers(cmd, 1, 1, &s.offsets.buffer, &zero);
    vkCmdDrawIndexed(cmd, kSphereIndexCount, count, 0, 0, 0);
  } else {
    for (const glm::vec3& o : gridOffsets(s.config.n)) {
      glm::vec4 offset(o, 0.0f);
      vkCmdPushConstants(cmd, s.layout, VK_SHADER_STAGE_VERTEX_BIT, kPushOffsetOffset, sizeof(offset),
                         &offset);
      vkCmdDrawIndexed(cmd, kSphereIndexCount, 1, 0, 0, 0);
    }
  }
  vkCmdEndRenderPass(cmd);
}

VkImageMemoryBarrier colorBarrier(VkImage image, VkAccessFlags src, VkAccessFlags dst, VkImageLayout from,
                                  VkImageLayout to) {
  VkImageMemoryBarrier b = {VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = src;
  b.dstAccessMask = dst;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  return b;
}

// Not timed. The frame leaves the single-sample target in COLOR_ATTACHMENT_OPTIMAL (written by the store or
// the resolve, both COLOR_ATTACHMENT_OUTPUT); this makes it readable by the copy, copies, makes the copy
// visible to the host, and puts the image back so that frames and readbacks may alternate freely.
void recordReadback(const RawSpheres::State& s, VkCommandBuffer cmd) {
  constexpr VkImageLayout kAttachment = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  constexpr VkImageLayout kTransferSrc = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  VkImageMemoryBarrier toCopy = colorBarrier(s.color.image, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                                             VK_ACCESS_TRANSFER_READ_BIT, kAttachment, kTransferSrc);
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0,
                       0, nullptr, 0, nullptr, 1, &toCopy);
  VkBufferImageCopy region = {};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {s.extent.width, s.extent.height, 1};
  vkCmdCopyImageToBuffer(cmd, s.color.image, kTransferSrc, s.readback.buffer, 1, &region);

  VkBufferMemoryBarrier toHost = {VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
  toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  toHost.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  toHost.buffer = s.readback.buffer;
  toHost.size = VK_WHOLE_SIZE;
  // Back to the attachment layout after the copy's read (write-after-read: an execution dependency suffices).
  VkImageMemoryBarrier back =
      colorBarrier(s.color.image, 0, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, kTransferSrc, kAttachment);
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_HOST_BIT | VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, 0, 0,
                       nullptr, 1, &toHost, 1, &back);
}

VkFence createFence(VkDevice device) {
  VkFenceCreateInfo info = {VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  RAW_VK_CHECK(vkCreateFence(device, &info, nullptr, &fence));
  return fence;
}

// Submits `cmd` and waits for `fence`; false with one line on failure (never waits forever).
bool submitAndWait(const RawSpheres::State& s, VkCommandBuffer cmd, VkFence fence, std::string* error) {
  constexpr uint64_t kTimeoutNs = 60ull * 1000 * 1000 * 1000;
  VkSubmitInfo submit = {VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  VkResult r = vkResetFences(s.ctx.device, 1, &fence);
  if (r == VK_SUCCESS) r = vkQueueSubmit(s.ctx.queue, 1, &submit, fence);
  if (r == VK_SUCCESS) r = vkWaitForFences(s.ctx.device, 1, &fence, VK_TRUE, kTimeoutNs);
  if (r == VK_SUCCESS) return true;
  if (error)
    *error = std::string("rawbench submit failed: ") + vkResultName(r) + (r == VK_TIMEOUT ? " (60 s)" : "");
  return false;
}

} // namespace

const char* variantName(Variant v) {
  return v == Variant::Instanced ? "instanced" : "draws";
}

std::unique_ptr<RawSpheres> RawSpheres::create(const Config& config, std::string* error) {
  std::string ignored;
  if (!error) error = &ignored;
  if (const char* bad = checkConfig(config)) {
    *error = std::string("rawbench: ") + bad;
    return nullptr;
  }
  auto s = std::make_unique<State>();
  s->config = config;
  s->extent = {uint32_t(config.width), uint32_t(config.height)};
  s->samples = config.samples == 4 ? VK_SAMPLE_COUNT_4_BIT : VK_SAMPLE_COUNT_1_BIT;
  if (!createContext(config, &s->sink, &s->ctx, error)) return nullptr;
  s->deviceName = s->ctx.properties.deviceName;
  if (!checkSupport(*s, error)) return nullptr;

  VkCommandPoolCreateInfo poolInfo = {VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.queueFamilyIndex = s->ctx.queueFamily;
  RAW_VK_CHECK(vkCreateCommandPool(s->ctx.device, &poolInfo, nullptr, &s->pool));
  createBuffers(*s);
  createTargets(*s);
  s->layout = createPipelineLayout(s->ctx.device);
  s->pipeline = createPipeline(s->ctx.device, s->pass, s->layout, config.variant, s->samples, s->extent);
  s->frameCmd = recordCommandBuffer(*s, recordRenderPass);
  s->readbackCmd = recordCommandBuffer(*s, recordReadback);
  s->frameFence = createFence(s->ctx.device);
  s->readbackFence = createFence(s->ctx.device);
  return std::unique_ptr<RawSpheres>(new RawSpheres(std::move(s)));
}

RawSpheres::RawSpheres(std::unique_ptr<State> state) : s_(std::move(state)) {}
RawSpheres::~RawSpheres() = default;

RawSpheres::State::~State() {
  VkDevice d = ctx.device;
  if (d) {
    vkDeviceWaitIdle(d); // teardown only; a failure here changes nothing we could act on
    if (frameFence) vkDestroyFence(d, frameFence, nullptr);
    if (readbackFence) vkDestroyFence(d, readbackFence, nullptr);
    if (pool) vkDestroyCommandPool(d, pool, nullptr); // frees both command buffers
    if (pipeline) vkDestroyPipeline(d, pipeline, nullptr);
    if (layout) vkDestroyPipelineLayout(d, layout, nullptr);
    if (framebuffer) vkDestroyFramebuffer(d, framebuffer, nullptr);
    if (pass) vkDestroyRenderPass(d, pass, nullptr);
    destroyImage(d, depth);
    destroyImage(d, msColor);
    destroyImage(d, color);
    destroyBuffer(d, readback);
    destroyBuffer(d, offsets);
    destroyBuffer(d, indices);
    destroyBuffer(d, vertices);
  }
  destroyContext(ctx);
}

bool RawSpheres::frame(std::string* error) {
  if (!submitAndWait(*s_, s_->frameCmd, s_->frameFence, error)) return false;
  ++s_->framesRendered;
  return true;
}

std::vector<uint8_t> RawSpheres::readbackRGBA8(std::string* error) {
  if (s_->framesRendered == 0 && !frame(error)) return {};
  if (!submitAndWait(*s_, s_->readbackCmd, s_->readbackFence, error)) return {};
  const uint8_t* bytes = static_cast<const uint8_t*>(s_->readback.mapped);
  return std::vector<uint8_t>(bytes, bytes + s_->readback.size); // tightly packed: bufferRowLength = 0
}

const Config& RawSpheres::config() const {
  return s_->config;
}
const std::string& RawSpheres::deviceName() const {
  return s_->deviceName;
}
int RawSpheres::validationMessageCount() const {
  return s_->sink.count.load();
}
int RawSpheres::processValidationMessageCount() {
  return processMessageCount();
}

} // namespace rtr::rawbench
