#include "vk/engine_layout.h"

#include "gfx/shader_interface.h"
#include "vk/allocation.h"
#include "vk/check.h"

#include <iterator>

namespace rtr::vk {
namespace {

Result<VkDescriptorSetLayout> setLayout(const Context& ctx, const VkDescriptorSetLayoutBinding* bindings,
                                        uint32_t count, const char* name) {
  VkDescriptorSetLayoutCreateInfo dci = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  dci.bindingCount = count;
  dci.pBindings = bindings;
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  RTR_TRY(vkAlloc("vkCreateDescriptorSetLayout", name,
                  [&] { return vkCreateDescriptorSetLayout(ctx.device(), &dci, nullptr, &layout); }));
  ctx.name(VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, layout, name);
  return layout;
}

} // namespace

Result<EngineLayout> createEngineLayout(const Context& ctx) {
  EngineLayout out;
  const VkShaderStageFlags stages =
      VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  const VkShaderStageFlags vertex = VK_SHADER_STAGE_VERTEX_BIT;
  const VkDescriptorSetLayoutBinding frame[] = {
      {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, stages, nullptr},                         // FrameBlock
      {1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, stages, nullptr},                         // LightBlock
      {gfx::kSkinningBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, vertex, nullptr},     // joint palettes
      {gfx::kMorphDeltasBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, vertex, nullptr},  // morph deltas
      {gfx::kMorphWeightsBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, vertex, nullptr}, // morph weights
  };
  auto set0 = setLayout(ctx, frame, uint32_t(std::size(frame)), "engine interface set 0");
  if (!set0) return set0.error();
  out.frameSet = UniqueDescriptorSetLayout(ctx, *set0);

  // Set 1: the material's texture units, read by the pixel stage only.
  VkDescriptorSetLayoutBinding textures[gfx::kTextureBlockBinding + 1];
  for (uint32_t b = 0; b < gfx::kTextureBlockBinding; ++b)
    textures[b] = {b, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  textures[gfx::kTextureBlockBinding] = {gfx::kTextureBlockBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
                                         VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  auto set1 = setLayout(ctx, textures, uint32_t(std::size(textures)), "engine interface set 1 (textures)");
  if (!set1) return set1.error();
  out.textureSet = UniqueDescriptorSetLayout(ctx, *set1);

  const VkPushConstantRange material = {stages, 0, sizeof(gfx::GpuMaterial)};
  const VkDescriptorSetLayout sets[2] = {out.frameSet.get(), out.textureSet.get()};
  VkPipelineLayoutCreateInfo pci = {VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  pci.pushConstantRangeCount = 1;
  pci.pPushConstantRanges = &material;
  pci.setLayoutCount = 2;
  pci.pSetLayouts = sets;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  RTR_TRY(vkAlloc("vkCreatePipelineLayout", "engine interface layout",
                  [&] { return vkCreatePipelineLayout(ctx.device(), &pci, nullptr, &layout); }));
  ctx.name(VK_OBJECT_TYPE_PIPELINE_LAYOUT, layout, "engine interface layout");
  out.pipeline = UniquePipelineLayout(ctx, layout);
  return out;
}

} // namespace rtr::vk
