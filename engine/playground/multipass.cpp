#include "playground/multipass.h"

#include "playground/channel_textures.h"
#include "playground/multipass_pass.h"
#include "vk/barriers.h"
#include "vk/check.h"
#include "vk/pipeline_tables.h"

#include <cstring>
#include <map>

namespace rtr::playground {
namespace {

constexpr VkFormat kBufferFormat = VK_FORMAT_R32G32B32A32_SFLOAT; // Shadertoy's buffers: 32-bit float RGBA

constexpr VkPipelineStageFlags2 kFragment = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
constexpr VkAccessFlags2 kSampled = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;

// Clears `image` to 0 and leaves it ready for sampling (first frame, restart).
void recordClear(VkCommandBuffer cmd, VkImage image) {
  vk::imageBarrier(cmd, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   kFragment | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                   VK_ACCESS_2_TRANSFER_WRITE_BIT);
  VkClearColorValue zero{};
  VkImageSubresourceRange range = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdClearColorImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &range);
  vk::imageBarrier(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                   VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, kFragment, kSampled);
}

bool supports(const vk::Context& ctx, VkFormat format, VkImageUsageFlags usage) {
  VkImageFormatProperties props{};
  return vkGetPhysicalDeviceImageFormatProperties(ctx.physicalDevice(), format, VK_IMAGE_TYPE_2D,
                                                  VK_IMAGE_TILING_OPTIMAL, usage, 0, &props) == VK_SUCCESS;
}

bool linearFilterable(const vk::Context& ctx, VkFormat format) {
  VkFormatProperties props{};
  vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), format, &props);
  return props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
}

// Shadertoy's unbound channel: opaque black.
TextureImage blackTexel() {
  TextureImage t;
  t.width = t.height = 1;
  t.format = TexelFormat::RGBA8_UNORM;
  t.levels.push_back({1, 1, {0, 0, 0, 255}});
  return t;
}

} // namespace

Result<std::unique_ptr<Multipass>> Multipass::create(const vk::Context& ctx, const MultipassProgram& program,
                                                     const MultipassInfo& info) {
  std::unique_ptr<Multipass> m(new Multipass(ctx));
  m->info_ = info;
  auto target =
      vk::OffscreenTarget::create(ctx, {info.width, info.height, info.format, gfx::DepthFormat::None, 1});
  if (!target) return target.error();
  m->target_ = std::move(*target);
  RTR_TRY(m->createResources(program));
  for (int p = 0; p < kPassCount; ++p) {
    if (!m->present_[p]) continue;
    const VkFormat format = p == kImagePass ? vk::toVk(vk::kColorFormat, info.format) : kBufferFormat;
    const std::string name = std::string("shadertoy ") + passName(p) + " pass";
    auto pass = MultipassPass::create(ctx, format, program.spirv[p], program.userUniformBytes[p], name);
    if (!pass) return pass.error();
    m->passes_[p] = std::move(*pass);
  }
  RTR_TRY(m->bindChannels(program));
  RTR_TRY(m->restart());
  return m;
}

Multipass::~Multipass() = default;

Result<void> Multipass::createResources(const MultipassProgram& program) {
  const MultipassDesc& d = program.desc;
  auto black = vk::uploadTexture(ctx_, blackTexel(), {false, "shadertoy unbound channel"});
  if (!black) return black.error();
  black_ = std::move(*black);
  for (int p = 0; p < kPassCount; ++p) present_[p] = d.passes[p].present || p == kImagePass;
  const VkImageUsageFlags bufferUsage =
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  for (int b = 0; b < kBufferCount; ++b) {
    if (!present_[b]) continue;
    if (!supports(ctx_, kBufferFormat, bufferUsage))
      return makeError("multipass: this device cannot render into and sample R32G32B32A32_SFLOAT images");
    for (int i = 0; i < 2; ++i) {
      auto image = vk::makeImage(ctx_,
                                 {kBufferFormat,
                                  {info_.width, info_.height},
                                  VK_SAMPLE_COUNT_1_BIT,
                                  bufferUsage,
                                  VK_IMAGE_ASPECT_COLOR_BIT},
                                 std::string("shadertoy ") + passName(b) + " image " + std::to_string(i));
      if (!image) return image.error();
      buffers_[b][i] = std::move(*image);
    }
  }
  std::map<const TextureImage*, size_t> uploaded;
  for (int p = 0; p < kPassCount; ++p)
    for (const ChannelSpec& ch : d.passes[p].channels) {
      usesKeyboard_ |= present_[p] && ch.type == ChannelType::Keyboard;
      if ((ch.type != ChannelType::Image && ch.type != ChannelType::Cube) || !present_[p]) continue;
      if (!ch.texture)
        return makeError("multipass: channel texture " + ch.image.string() + " was not loaded");
      if (uploaded.count(ch.texture.get())) continue;
      const std::string file = (ch.type == ChannelType::Image ? ch.image : ch.cubeFaces[0]).string();
      auto t = vk::uploadTexture(ctx_, *ch.texture, {false, file});
      if (!t) return t.error();
      uploaded[ch.texture.get()] = textures_.size();
      textures_.push_back(std::move(*t));
    }
  if (usesKeyboard_) {
    auto keyboard = vk::makeImage(ctx_,
                                  {VK_FORMAT_R8G8B8A8_UNORM,
                                   {uint32_t(KeyboardTexture::kWidth), uint32_t(KeyboardTexture::kHeight)},
                                   VK_SAMPLE_COUNT_1_BIT,
                                   VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                   VK_IMAGE_ASPECT_COLOR_BIT},
                                  "shadertoy keyboard");
    if (!keyboard) return keyboard.error();
    keyboardImage_ = std::move(*keyboard);
    auto staging = vk::makeBuffer(ctx_, VkDeviceSize(KeyboardTexture::kWidth) * KeyboardTexture::kHeight * 4,
                                  VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true, "shadertoy keyboard staging");
    if (!staging) return staging.error();
    keyboardStaging_ = std::move(*staging);
  }
  // Sizes for iChannelResolution, per pass and channel.
  for (int p = 0; p < kPassCount; ++p)
    for (int c = 0; c < kChannelCount; ++c) {
      const ChannelSpec& ch = d.passes[p].channels[c];
      glm::vec3& s = channelSizes_[p][c];
      if (ch.type == ChannelType::Buffer) s = {float(info_.width), float(info_.height), 1.0f};
      if (ch.type == ChannelType::Keyboard)
        s = {float(KeyboardTexture::kWidth), float(KeyboardTexture::kHeight), 1.0f};
      if (ch.texture) s = {float(ch.texture->width), float(ch.texture->height), 1.0f};
    }
  // Textures are matched back to their channel through the upload order above.
  textureIndex_ = std::move(uploaded);
  return {};
}

Result<void> Multipass::bindChannels(const MultipassProgram& program) {
  const bool bufferLinear = linearFilterable(ctx_, kBufferFormat);
  for (int p = 0; p < kPassCount; ++p) {
    if (!present_[p]) continue;
    for (int c = 0; c < kChannelCount; ++c) {
      const ChannelSpec& ch = program.desc.passes[p].channels[c];
      for (int parity = 0; parity < 2; ++parity) {
        VkImageView view = black_.view();
        bool linearOk = true;
        switch (ch.type) {
        case ChannelType::Buffer:
          // Buffers that ran earlier this frame are read as written now; the rest as last frame left them.
          view = buffers_[ch.buffer][ch.buffer < p ? parity : 1 - parity]->view;
          linearOk = bufferLinear;
          break;
        case ChannelType::Image:
        case ChannelType::Cube: {
          const vk::Texture& t = textures_[textureIndex_.at(ch.texture.get())];
          view = t.view();
          linearOk = t.linearFilterable();
          break;
        }
        case ChannelType::Keyboard:
          view = keyboardImage_->view;
          break;
        case ChannelType::None:
          break;
        }
        ChannelSpec sampling = ch;
        if (ch.type == ChannelType::None) sampling.filter = ChannelFilter::Nearest;
        auto sampler = samplers_.get(channelSampler(sampling, linearOk));
        if (!sampler) return sampler.error();
        passes_[p]->bindChannel(parity, c, view, *sampler);
      }
    }
  }
  return {};
}

Result<void> Multipass::restart() {
  frame_ = 0;
  keyboard_.reset();
  RTR_TRY(ctx_.submitNow([&](VkCommandBuffer cmd) {
    for (auto& pair : buffers_)
      for (auto& image : pair)
        if (image) recordClear(cmd, image->image);
    if (keyboardImage_ && !cleared_) recordClear(cmd, keyboardImage_->image);
  }));
  cleared_ = true;
  keyboardUploaded_ = ~uint64_t(0);
  return {};
}

void Multipass::recordKeyboardUpload(VkCommandBuffer cmd) {
  const std::vector<uint8_t> bytes = keyboard_.rgba();
  std::memcpy(keyboardStaging_->mapped, bytes.data(), bytes.size()); // host-coherent; seen at submission
  vk::imageBarrier(cmd, keyboardImage_->image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kFragment, 0, VK_PIPELINE_STAGE_2_COPY_BIT,
                   VK_ACCESS_2_TRANSFER_WRITE_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {uint32_t(KeyboardTexture::kWidth), uint32_t(KeyboardTexture::kHeight), 1};
  vkCmdCopyBufferToImage(cmd, keyboardStaging_->buffer, keyboardImage_->image,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  vk::imageBarrier(cmd, keyboardImage_->image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                   VK_ACCESS_2_TRANSFER_WRITE_BIT, kFragment, kSampled);
  keyboardUploaded_ = keyboard_.generation();
}

void Multipass::recordBuffer(VkCommandBuffer cmd, int b, int parity) const {
  VkImage image = buffers_[b][parity]->image;
  // Last read as a channel (any earlier frame): the transition waits for those reads (write-after-read).
  vk::imageBarrier(cmd, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kFragment,
                   0, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  VkRenderingAttachmentInfo color = {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = buffers_[b][parity]->view;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE; // the fullscreen triangle writes every pixel
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  VkRenderingInfo ri = {VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, {info_.width, info_.height}};
  ri.layerCount = 1;
  ri.colorAttachmentCount = 1;
  ri.pColorAttachments = &color;
  vkCmdBeginRendering(cmd, &ri);
  VkViewport viewport = {0.0f, 0.0f, float(info_.width), float(info_.height), 0.0f, 1.0f};
  VkRect2D scissor = {{0, 0}, {info_.width, info_.height}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  passes_[b]->record(cmd, parity);
  vkCmdEndRendering(cmd);
  vk::imageBarrier(cmd, image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kFragment, kSampled);
}

Result<rtr::Image> Multipass::render(const ShadertoyInputs& inputs, bool readback,
                                     std::span<const std::span<const std::byte>> userUniforms) {
  const int parity = int(frame_ & 1);
  for (int p = 0; p < kPassCount; ++p) {
    if (!present_[p]) continue;
    ShadertoyInputs in = inputs;
    for (int c = 0; c < kChannelCount; ++c) in.channelResolution[c] = channelSizes_[p][c];
    passes_[p]->setUniforms(packBlock(in),
                            size_t(p) < userUniforms.size() ? userUniforms[p] : std::span<const std::byte>{});
  }
  RTR_TRY(ctx_.submitNow([&](VkCommandBuffer cmd) {
    if (usesKeyboard_ && keyboard_.generation() != keyboardUploaded_) recordKeyboardUpload(cmd);
    for (int b = 0; b < kBufferCount; ++b)
      if (present_[b]) recordBuffer(cmd, b, parity);
    target_.begin(cmd, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    passes_[kImagePass]->record(cmd, parity);
    target_.end(cmd);
    if (readback) target_.recordReadback(cmd);
  }));
  ++frame_;
  return readback ? target_.readback() : rtr::Image{};
}

} // namespace rtr::playground
