#include "raw_pipeline.h"

#include "rawbench/spheres_frag.spv.h"
#include "rawbench/spheres_vert_draws.spv.h"
#include "rawbench/spheres_vert_instanced.spv.h"
#include "vk_check.h"

#include <cstdint>

namespace rtr::rawbench {
namespace {

VkAttachmentDescription attachment(VkFormat format, VkSampleCountFlagBits samples, VkAttachmentLoadOp load,
                                   VkAttachmentStoreOp store, VkImageLayout finalLayout) {
  VkAttachmentDescription a = {};
  a.format = format;
  a.samples = samples;
  a.loadOp = load;
  a.storeOp = store;
  a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  a.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED; // every frame clears (or fully resolves) its targets
  a.finalLayout = finalLayout;
  return a;
}

VkShaderModule createModule(VkDevice device, const uint32_t* code, size_t bytes) {
  VkShaderModuleCreateInfo info = {VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = bytes;
  info.pCode = code;
  VkShaderModule module = VK_NULL_HANDLE;
  RAW_VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module));
  return module;
}

// The spec's vertex layout; binding 1 and location 2 exist only in the instanced variant.
constexpr VkVertexInputBindingDescription kBindings[2] = {
    {0, 24, VK_VERTEX_INPUT_RATE_VERTEX},   // interleaved float3 position, float3 normal
    {1, 12, VK_VERTEX_INPUT_RATE_INSTANCE}, // float3 offset o_k
};
constexpr VkVertexInputAttributeDescription kAttributes[3] = {
    {0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
    {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12},
    {2, 1, VK_FORMAT_R32G32B32_SFLOAT, 0},
};

VkPipelineVertexInputStateCreateInfo vertexInputState(bool instanced) {
  VkPipelineVertexInputStateCreateInfo info = {VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  info.vertexBindingDescriptionCount = instanced ? 2 : 1;
  info.pVertexBindingDescriptions = kBindings;
  info.vertexAttributeDescriptionCount = instanced ? 3 : 2;
  info.pVertexAttributeDescriptions = kAttributes;
  return info;
}

} // namespace

VkRenderPass createRenderPass(VkDevice device, VkSampleCountFlagBits samples) {
  bool msaa = samples != VK_SAMPLE_COUNT_1_BIT;
  constexpr VkImageLayout kColorLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  constexpr VkImageLayout kDepthLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  VkAttachmentDescription attachments[3] = {
      attachment(kColorFormat, samples, VK_ATTACHMENT_LOAD_OP_CLEAR,
                 msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE, kColorLayout),
      attachment(kDepthFormat, samples, VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_DONT_CARE,
                 kDepthLayout),
      attachment(kColorFormat, VK_SAMPLE_COUNT_1_BIT, VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                 VK_ATTACHMENT_STORE_OP_STORE, kColorLayout),
  };
  VkAttachmentReference colorRef = {0, kColorLayout};
  VkAttachmentReference depthRef = {1, kDepthLayout};
  VkAttachmentReference resolveRef = {2, kColorLayout};
  VkSubpassDescription subpass = {};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &colorRef;
  subpass.pResolveAttachments = msaa ? &resolveRef : nullptr;
  subpass.pDepthStencilAttachment = &depthRef;

  // Frame k+1 rewrites the colour and depth targets of frame k (write-after-write; without this the
  // implicit dependency from TOP_OF_PIPE orders nothing). A readback in between ends with a barrier from
  // its copy to COLOR_ATTACHMENT_OUTPUT, so its read is ordered before this dependency by chaining.
  VkSubpassDependency dependency = {};
  dependency.srcSubpass = VK_SUBPASS_EXTERNAL;
  dependency.dstSubpass = 0;
  dependency.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                            VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                            VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  dependency.srcAccessMask =
      VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  dependency.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                            VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                            VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  dependency.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT |
                             VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                             VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;

  VkRenderPassCreateInfo info = {VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = msaa ? 3 : 2;
  info.pAttachments = attachments;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 1;
  info.pDependencies = &dependency;
  VkRenderPass pass = VK_NULL_HANDLE;
  RAW_VK_CHECK(vkCreateRenderPass(device, &info, nullptr, &pass));
  return pass;
}

VkPipelineLayout createPipelineLayout(VkDevice device) {
  VkPushConstantRange ranges[2] = {
      {VK_SHADER_STAGE_VERTEX_BIT, kPushViewProjOffset, kPushEyeOffset},          // bytes 0..79
      {VK_SHADER_STAGE_FRAGMENT_BIT, kPushEyeOffset, kPushSize - kPushEyeOffset}, // bytes 80..95
  };
  VkPipelineLayoutCreateInfo info = {VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.pushConstantRangeCount = 2;
  info.pPushConstantRanges = ranges;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  RAW_VK_CHECK(vkCreatePipelineLayout(device, &info, nullptr, &layout));
  return layout;
}

VkPipeline createPipeline(VkDevice device, VkRenderPass pass, VkPipelineLayout layout, Variant variant,
                          VkSampleCountFlagBits samples, VkExtent2D extent) {
  bool instanced = variant == Variant::Instanced;
  VkShaderModule vert = instanced
                            ? createModule(device, kRawSpheresVertInstanced, sizeof(kRawSpheresVertInstanced))
                            : createModule(device, kRawSpheresVertDraws, sizeof(kRawSpheresVertDraws));
  VkShaderModule frag = createModule(device, kRawSpheresFrag, sizeof(kRawSpheresFrag));
  VkPipelineShaderStageCreateInfo stages[2] = {
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, vert,
       "main"},
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, frag,
       "main"},
  };

  VkPipelineVertexInputStateCreateInfo vertexInput = vertexInputState(instanced);

  VkPipelineInputAssemblyStateCreateInfo assembly = {
      VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;

  VkViewport viewport = {0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  VkRect2D scissor = {{0, 0}, extent};
  VkPipelineViewportStateCreateInfo viewportState = {VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewportState.viewportCount = 1;
  viewportState.pViewports = &viewport;
  viewportState.scissorCount = 1;
  viewportState.pScissors = &scissor;

  VkPipelineRasterizationStateCreateInfo raster = {
      VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_BACK_BIT;
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE; // with P[1][1] negated
  raster.lineWidth = 1.0f;

  VkPipelineMultisampleStateCreateInfo multisample = {
      VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = samples; // no sample shading

  VkPipelineDepthStencilStateCreateInfo depth = {VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = VK_TRUE;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;

  VkPipelineColorBlendAttachmentState blendAttachment = {};
  blendAttachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                   VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  VkPipelineColorBlendStateCreateInfo blend = {VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = 1;
  blend.pAttachments = &blendAttachment;

  VkGraphicsPipelineCreateInfo info = {VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &vertexInput;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewportState;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.layout = layout;
  info.renderPass = pass;
  info.subpass = 0;
  VkPipeline pipeline = VK_NULL_HANDLE;
  RAW_VK_CHECK(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  vkDestroyShaderModule(device, vert, nullptr);
  vkDestroyShaderModule(device, frag, nullptr);
  return pipeline;
}

} // namespace rtr::rawbench
