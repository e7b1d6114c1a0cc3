#include "playground/multipass_pass.h"

#include "playground/shadertoy_source.h"
#include "shader/compiler.h"
#include "vk/allocation.h"
#include "vk/check.h"
#include "vk/pipeline.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace rtr::playground {
namespace {

constexpr uint32_t kBindings = 2 + kChannelCount; // block, channels, user block

Result<vk::UniqueDescriptorSetLayout> makeSetLayout(const vk::Context& ctx, const std::string& name) {
  std::array<VkDescriptorSetLayoutBinding, kBindings> b{};
  b[0] = {kUniformBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  for (uint32_t c = 0; c < kChannelCount; ++c)
    b[1 + c] = {kFirstChannelBinding + c, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  b[kBindings - 1] = {kUserUniformBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
                      nullptr};
  VkDescriptorSetLayoutCreateInfo ci = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  ci.bindingCount = uint32_t(b.size());
  ci.pBindings = b.data();
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  RTR_TRY(vk::vkAlloc("vkCreateDescriptorSetLayout", name + " set layout",
                      [&] { return vkCreateDescriptorSetLayout(ctx.device(), &ci, nullptr, &layout); }));
  ctx.name(VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, layout, name + " set 0");
  return vk::UniqueDescriptorSetLayout(ctx, layout);
}

Result<vk::UniquePipelineLayout> makePipelineLayout(const vk::Context& ctx, VkDescriptorSetLayout set,
                                                    const std::string& name) {
  VkPipelineLayoutCreateInfo ci = {VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  ci.setLayoutCount = 1;
  ci.pSetLayouts = &set;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  RTR_TRY(vk::vkAlloc("vkCreatePipelineLayout", name + " layout",
                      [&] { return vkCreatePipelineLayout(ctx.device(), &ci, nullptr, &layout); }));
  ctx.name(VK_OBJECT_TYPE_PIPELINE_LAYOUT, layout, name + " layout");
  return vk::UniquePipelineLayout(ctx, layout);
}

Result<vk::UniqueDescriptorPool> makePool(const vk::Context& ctx, const std::string& name) {
  std::array<VkDescriptorPoolSize, 2> sizes = {
      {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 4},
       {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2 * kChannelCount}}};
  VkDescriptorPoolCreateInfo ci = {VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  ci.maxSets = 2;
  ci.poolSizeCount = uint32_t(sizes.size());
  ci.pPoolSizes = sizes.data();
  return vk::makeDescriptorPool(ctx, ci, name + " pool");
}

} // namespace

Result<std::unique_ptr<MultipassPass>> MultipassPass::create(const vk::Context& ctx, VkFormat target,
                                                             std::span<const uint32_t> fragmentSpirv,
                                                             uint32_t userUniformBytes,
                                                             const std::string& name) {
  std::unique_ptr<MultipassPass> p(new MultipassPass(ctx));
  p->userBytes_ = userUniformBytes;
  auto uniforms = vk::makeBuffer(ctx, sizeof(ShadertoyBlock), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true,
                                 name + " uniforms");
  if (!uniforms) return uniforms.error();
  p->uniforms_ = std::move(*uniforms);
  // A block is always bound (16 bytes when the shader has no user uniforms), so the layout is one shape.
  const VkDeviceSize userSize = std::max<VkDeviceSize>(16, (userUniformBytes + 15) / 16 * 16);
  auto user =
      vk::makeBuffer(ctx, userSize, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true, name + " user uniforms");
  if (!user) return user.error();
  p->user_ = std::move(*user);
  std::memset(p->user_->mapped, 0, size_t(userSize));
  auto setLayout = makeSetLayout(ctx, name);
  if (!setLayout) return setLayout.error();
  p->setLayout_ = std::move(*setLayout);
  auto layout = makePipelineLayout(ctx, p->setLayout_.get(), name);
  if (!layout) return layout.error();
  p->layout_ = std::move(*layout);
  auto pool = makePool(ctx, name);
  if (!pool) return pool.error();
  p->pool_ = std::move(*pool);
  const VkDescriptorSetLayout layouts[2] = {p->setLayout_.get(), p->setLayout_.get()};
  RTR_TRY(vk::allocateDescriptorSets(ctx, p->pool_.get(), layouts, 2, p->sets_, name + " descriptor sets"));
  VkDescriptorBufferInfo blockInfo = {p->uniforms_->buffer, 0, sizeof(ShadertoyBlock)};
  VkDescriptorBufferInfo userInfo = {p->user_->buffer, 0, userSize};
  for (int parity = 0; parity < 2; ++parity) {
    ctx.name(VK_OBJECT_TYPE_DESCRIPTOR_SET, p->sets_[parity],
             name + " set 0 parity " + std::to_string(parity));
    std::array<VkWriteDescriptorSet, 2> w{};
    for (int i = 0; i < 2; ++i) {
      w[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
      w[i].dstSet = p->sets_[parity];
      w[i].dstBinding = i == 0 ? kUniformBinding : kUserUniformBinding;
      w[i].descriptorCount = 1;
      w[i].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
      w[i].pBufferInfo = i == 0 ? &blockInfo : &userInfo;
    }
    vkUpdateDescriptorSets(ctx.device(), uint32_t(w.size()), w.data(), 0, nullptr);
  }

  // The vertex shader is fixed text; a failure to compile it is a bug, reported like any error.
  shader::CompileOptions vo;
  vo.stage = shader::Stage::Vertex;
  vo.fileName = "<fullscreen triangle>";
  vo.reflect = false;
  auto vertex = shader::compileGlsl(fullscreenVertexSource(), vo);
  if (!vertex) return vertex.error();
  vk::GraphicsPipelineInfo pi;
  pi.stages = {{VK_SHADER_STAGE_VERTEX_BIT, vertex->words, "shadertoy fullscreen triangle"},
               {VK_SHADER_STAGE_FRAGMENT_BIT, fragmentSpirv, name}};
  pi.desc.targets.depth = gfx::DepthFormat::None;
  pi.colorFormatOverride = target;
  pi.layout = p->layout_.get();
  pi.name = name;
  auto pipeline = vk::createGraphicsPipeline(ctx, pi);
  if (!pipeline) return pipeline.error();
  p->pipeline_ = std::move(*pipeline);
  return p;
}

void MultipassPass::bindChannel(int parity, int channel, VkImageView view, VkSampler sampler) {
  VkDescriptorImageInfo info = {sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet w = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = sets_[parity];
  w.dstBinding = kFirstChannelBinding + uint32_t(channel);
  w.descriptorCount = 1;
  w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  w.pImageInfo = &info;
  vkUpdateDescriptorSets(ctx_.device(), 1, &w, 0, nullptr);
}

void MultipassPass::setUniforms(const ShadertoyBlock& block, std::span<const std::byte> user) {
  std::memcpy(uniforms_->mapped, &block, sizeof block); // host-coherent; the previous frame was waited on
  const size_t n = std::min<size_t>(user.size(), userBytes_);
  if (n) std::memcpy(user_->mapped, user.data(), n);
}

void MultipassPass::record(VkCommandBuffer cmd, int parity) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &sets_[parity], 0,
                          nullptr);
  vkCmdDraw(cmd, 3, 1, 0, 0);
}

} // namespace rtr::playground
