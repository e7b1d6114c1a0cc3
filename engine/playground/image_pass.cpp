#include "playground/image_pass.h"

#include "playground/shadertoy_source.h"
#include "vk/check.h"
#include "vk/pipeline.h"

#include <array>
#include <cstring>

namespace rtr::playground {
namespace {

vk::UniqueDescriptorSetLayout makeSetLayout(const vk::Context& ctx) {
  std::array<VkDescriptorSetLayoutBinding, 1 + kChannelCount> b{};
  b[0] = {kUniformBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  for (uint32_t c = 0; c < kChannelCount; ++c)
    b[1 + c] = {kFirstChannelBinding + c, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo ci = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  ci.bindingCount = uint32_t(b.size());
  ci.pBindings = b.data();
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  RTR_VK_CHECK(vkCreateDescriptorSetLayout(ctx.device(), &ci, nullptr, &layout));
  ctx.name(VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, layout, "shadertoy set 0");
  return vk::UniqueDescriptorSetLayout(ctx, layout);
}

vk::UniquePipelineLayout makePipelineLayout(const vk::Context& ctx, VkDescriptorSetLayout set) {
  VkPipelineLayoutCreateInfo ci = {VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  ci.setLayoutCount = 1;
  ci.pSetLayouts = &set;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  RTR_VK_CHECK(vkCreatePipelineLayout(ctx.device(), &ci, nullptr, &layout));
  ctx.name(VK_OBJECT_TYPE_PIPELINE_LAYOUT, layout, "shadertoy layout");
  return vk::UniquePipelineLayout(ctx, layout);
}

vk::UniqueDescriptorPool makePool(const vk::Context& ctx) {
  std::array<VkDescriptorPoolSize, 2> sizes = {
      {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}, {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kChannelCount}}};
  VkDescriptorPoolCreateInfo ci = {VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  ci.maxSets = 1;
  ci.poolSizeCount = uint32_t(sizes.size());
  ci.pPoolSizes = sizes.data();
  VkDescriptorPool pool = VK_NULL_HANDLE;
  RTR_VK_CHECK(vkCreateDescriptorPool(ctx.device(), &ci, nullptr, &pool));
  ctx.name(VK_OBJECT_TYPE_DESCRIPTOR_POOL, pool, "shadertoy pool");
  return vk::UniqueDescriptorPool(ctx, pool);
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

Result<std::unique_ptr<ImagePass>> ImagePass::create(const vk::Context& ctx, const ImagePassInfo& info,
                                                     std::span<const uint32_t> fragmentSpirv) {
  std::unique_ptr<ImagePass> p(new ImagePass(ctx));
  p->info_ = info;
  auto target =
      vk::OffscreenTarget::create(ctx, {info.width, info.height, info.format, gfx::DepthFormat::None, 1});
  if (!target) return target.error();
  p->target_ = std::move(*target);

  auto black = vk::uploadTexture(ctx, blackTexel(), {false, "shadertoy unbound channel"});
  if (!black) return black.error();
  p->black_ = std::move(*black);
  gfx::SamplerDesc nearest;
  nearest.magFilter = nearest.minFilter = gfx::Filter::Nearest;
  nearest.mipmapMode = gfx::MipmapMode::Nearest;
  auto sampler = p->samplers_.get(nearest);
  if (!sampler) return sampler.error();

  p->uniforms_ = vk::makeBuffer(ctx, sizeof(ShadertoyBlock), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true,
                                "shadertoy uniforms");
  p->setLayout_ = makeSetLayout(ctx);
  p->layout_ = makePipelineLayout(ctx, p->setLayout_.get());
  p->pool_ = makePool(ctx);
  VkDescriptorSetAllocateInfo ai = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = p->pool_.get();
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &p->setLayout_.get();
  RTR_VK_CHECK(vkAllocateDescriptorSets(ctx.device(), &ai, &p->set_));
  ctx.name(VK_OBJECT_TYPE_DESCRIPTOR_SET, p->set_, "shadertoy set 0");

  VkDescriptorBufferInfo bufferInfo = {p->uniforms_->buffer, 0, sizeof(ShadertoyBlock)};
  VkDescriptorImageInfo imageInfo = {*sampler, p->black_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  std::array<VkWriteDescriptorSet, 1 + kChannelCount> writes{};
  for (uint32_t i = 0; i < writes.size(); ++i) {
    auto& w = writes[i];
    w = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = p->set_;
    w.dstBinding = i == 0 ? kUniformBinding : kFirstChannelBinding + i - 1;
    w.descriptorCount = 1;
    w.descriptorType = i == 0 ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    if (i == 0)
      w.pBufferInfo = &bufferInfo;
    else
      w.pImageInfo = &imageInfo;
  }
  vkUpdateDescriptorSets(ctx.device(), uint32_t(writes.size()), writes.data(), 0, nullptr);

  // The vertex shader is fixed text; a failure to compile it is a bug, reported like any error.
  shader::CompileOptions vo;
  vo.stage = shader::Stage::Vertex;
  vo.fileName = "<fullscreen triangle>";
  vo.reflect = false;
  auto vertex = shader::compileGlsl(fullscreenVertexSource(), vo);
  if (!vertex) return vertex.error();

  vk::GraphicsPipelineInfo pi;
  pi.stages = {{VK_SHADER_STAGE_VERTEX_BIT, vertex->words, "shadertoy fullscreen triangle"},
               {VK_SHADER_STAGE_FRAGMENT_BIT, fragmentSpirv, "shadertoy image pass"}};
  pi.desc.targets.color[0] = info.format;
  pi.desc.targets.depth = gfx::DepthFormat::None;
  pi.layout = p->layout_.get();
  pi.name = "shadertoy image pass";
  auto pipeline = vk::createGraphicsPipeline(ctx, pi);
  if (!pipeline) return pipeline.error();
  p->pipeline_ = std::move(*pipeline);
  return p;
}

ImagePass::~ImagePass() = default;

rtr::Image ImagePass::render(const ShadertoyInputs& inputs, bool readback) {
  ShadertoyInputs in = inputs;
  for (auto& r : in.channelResolution) r = glm::vec3(0.0f); // no channel is bound to an input yet
  const ShadertoyBlock block = packBlock(in);
  std::memcpy(uniforms_->mapped, &block, sizeof block); // host-coherent; the previous frame was waited on
  ctx_.submitNow([&](VkCommandBuffer cmd) {
    target_.begin(cmd, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &set_, 0, nullptr);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    target_.end(cmd);
    if (readback) target_.recordReadback(cmd);
  });
  return readback ? target_.readback() : rtr::Image{};
}

} // namespace rtr::playground
