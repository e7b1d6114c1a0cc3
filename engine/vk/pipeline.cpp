#include "vk/pipeline.h"

#include "gfx/vertex.h"
#include "vk/allocation.h"
#include "vk/check.h"
#include "vk/pipeline_tables.h"
#include "vk/spirv_inputs.h"

#include <array>
#include <set>

namespace rtr::vk {
namespace {

VkStencilOpState toVk(const gfx::StencilFaceState& s) {
  VkStencilOpState o{};
  o.failOp = vk::toVk(kStencilOp, s.fail);
  o.passOp = vk::toVk(kStencilOp, s.pass);
  o.depthFailOp = vk::toVk(kStencilOp, s.depthFail);
  o.compareOp = vk::toVk(kCompareOp, s.compare);
  o.compareMask = s.compareMask;
  o.writeMask = s.writeMask;
  o.reference = s.reference;
  return o;
}

bool usesDualSource(gfx::BlendFactor f) {
  return f == gfx::BlendFactor::Src1Color || f == gfx::BlendFactor::OneMinusSrc1Color ||
         f == gfx::BlendFactor::Src1Alpha || f == gfx::BlendFactor::OneMinusSrc1Alpha;
}

} // namespace

VertexInput meshVertexInput(std::span<const uint32_t> vertexSpirv, bool skinnedMesh, bool twoUvSets) {
  const std::set<uint32_t> used = spirvInputLocations(vertexSpirv);
  VertexInput in;
  std::set<uint32_t> bindings;
  for (const auto& st : gfx::kVertexStreams) {
    if (!used.count(st.location)) continue;
    in.attributes.push_back({st.location, st.binding, toVk(kVertexFormat, st.format), st.offset});
    // Streams the variant declares but never reads: one element for every vertex (no per-vertex fetch).
    const bool skinStream = st.binding == gfx::kJointsBinding || st.binding == gfx::kWeightsBinding;
    const bool unread = (skinStream && !skinnedMesh) || (st.binding == gfx::kUv1Binding && !twoUvSets);
    const uint32_t stride = unread ? 0 : st.stride;
    if (bindings.insert(st.binding).second)
      in.bindings.push_back(
          {st.binding, stride, st.perInstance ? VK_VERTEX_INPUT_RATE_INSTANCE : VK_VERTEX_INPUT_RATE_VERTEX});
  }
  return in;
}

std::string unsupportedState(const Context& ctx, const gfx::PipelineDesc& d) {
  const auto& f = ctx.features();
  const auto& limits = ctx.properties().limits;
  if (d.raster.polygon != gfx::PolygonMode::Fill && !f.fillModeNonSolid)
    return "polygon mode '" + std::string(gfx::name(d.raster.polygon)) + "' needs fillModeNonSolid";
  if (d.raster.lineWidth != 1.0f && !f.wideLines) return "line width other than 1 needs wideLines";
  if (d.raster.lineWidth < limits.lineWidthRange[0] || d.raster.lineWidth > limits.lineWidthRange[1])
    return "line width " + std::to_string(d.raster.lineWidth) + " is outside the device's range";
  if (d.raster.depthClamp && !f.depthClamp) return "depth clamp needs depthClamp";
  if (d.raster.depthBias && d.raster.depthBiasClamp != 0.0f && !f.depthBiasClamp)
    return "depth bias clamp needs depthBiasClamp";
  if (d.multisample.sampleShading && !f.sampleRateShading) return "sample shading needs sampleRateShading";
  if (d.multisample.alphaToOne && !f.alphaToOne) return "alpha-to-one needs alphaToOne";
  if (d.multisample.sampleShading &&
      !(d.multisample.minSampleShading >= 0.0f && d.multisample.minSampleShading <= 1.0f))
    return "min sample shading must be in [0, 1]";
  if (d.depthStencil.depthBoundsTest && !f.depthBounds) return "depth bounds test needs depthBounds";
  bool sampleOk = false;
  for (int s : ctx.framebufferSampleCounts()) sampleOk |= s == d.multisample.samples;
  if (!sampleOk) return std::to_string(d.multisample.samples) + " samples are not offered by the device";
  for (int i = 0; i < d.targets.colorCount; ++i) {
    const auto& b = d.blend.targets[i];
    if (b.enable && (usesDualSource(b.srcColor) || usesDualSource(b.dstColor) || usesDualSource(b.srcAlpha) ||
                     usesDualSource(b.dstAlpha))) {
      if (!f.dualSrcBlend) return "dual-source blend factors need dualSrcBlend";
      if (d.targets.colorCount != 1) return "dual-source blending works with one colour target only";
    }
    if (i > 0 && !f.independentBlend && !(b == d.blend.targets[0]))
      return "different blend state per target needs independentBlend";
  }
  return {};
}

Result<UniquePipeline> createGraphicsPipeline(const Context& ctx, const GraphicsPipelineInfo& info) {
  const gfx::PipelineDesc& d = info.desc;
  if (std::string why = unsupportedState(ctx, d); !why.empty()) return makeError(info.name + ": " + why);

  // Shader modules live only until the pipeline exists.
  std::vector<UniqueShaderModule> modules;
  std::vector<VkPipelineShaderStageCreateInfo> stages;
  std::vector<VkSpecializationMapEntry> specEntries;
  std::vector<int32_t> specData;
  for (const auto& s : info.specialization) {
    specEntries.push_back({s.id, uint32_t(specData.size() * sizeof(int32_t)), sizeof(int32_t)});
    specData.push_back(s.value);
  }
  VkSpecializationInfo spec = {uint32_t(specEntries.size()), specEntries.data(),
                               specData.size() * sizeof(int32_t), specData.data()};
  for (const auto& s : info.stages) {
    VkShaderModuleCreateInfo mci = {VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    mci.codeSize = s.spirv.size_bytes();
    mci.pCode = s.spirv.data();
    VkShaderModule module = VK_NULL_HANDLE;
    RTR_TRY(vkAlloc("vkCreateShaderModule", "shader module " + s.name,
                    [&] { return vkCreateShaderModule(ctx.device(), &mci, nullptr, &module); }));
    ctx.name(VK_OBJECT_TYPE_SHADER_MODULE, module, s.name);
    modules.emplace_back(ctx, module);
    VkPipelineShaderStageCreateInfo ssi = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    ssi.stage = s.stage;
    ssi.module = module;
    ssi.pName = "main";
    ssi.pSpecializationInfo = specEntries.empty() ? nullptr : &spec;
    stages.push_back(ssi);
  }

  VkPipelineVertexInputStateCreateInfo vi = {VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vi.vertexBindingDescriptionCount = uint32_t(info.vertexInput.bindings.size());
  vi.pVertexBindingDescriptions = info.vertexInput.bindings.data();
  vi.vertexAttributeDescriptionCount = uint32_t(info.vertexInput.attributes.size());
  vi.pVertexAttributeDescriptions = info.vertexInput.attributes.data();

  VkPipelineInputAssemblyStateCreateInfo ia = {VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = toVk(kTopology, d.inputAssembly.topology);
  ia.primitiveRestartEnable = d.inputAssembly.primitiveRestart;

  VkPipelineViewportStateCreateInfo vp = {VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  vp.viewportCount = 1;
  vp.scissorCount = 1;

  VkPipelineRasterizationStateCreateInfo rs = {VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rs.depthClampEnable = d.raster.depthClamp;
  rs.rasterizerDiscardEnable = d.raster.rasterizerDiscard;
  rs.polygonMode = toVk(kPolygonMode, d.raster.polygon);
  rs.cullMode = toVk(kCullMode, d.raster.cull);
  rs.frontFace = toVk(kFrontFace, d.raster.front);
  rs.depthBiasEnable = d.raster.depthBias;
  rs.depthBiasConstantFactor = d.raster.depthBiasConstant;
  rs.depthBiasClamp = d.raster.depthBiasClamp;
  rs.depthBiasSlopeFactor = d.raster.depthBiasSlope;
  rs.lineWidth = d.raster.lineWidth;

  VkSampleMask sampleMask = d.multisample.sampleMask;
  VkPipelineMultisampleStateCreateInfo ms = {VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = VkSampleCountFlagBits(d.multisample.samples);
  ms.sampleShadingEnable = d.multisample.sampleShading;
  ms.minSampleShading = d.multisample.minSampleShading;
  ms.pSampleMask = &sampleMask;
  ms.alphaToCoverageEnable = d.multisample.alphaToCoverage;
  ms.alphaToOneEnable = d.multisample.alphaToOne;

  VkPipelineDepthStencilStateCreateInfo ds = {VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  ds.depthTestEnable = d.depthStencil.depthTest;
  ds.depthWriteEnable = d.depthStencil.depthWrite;
  ds.depthCompareOp = toVk(kCompareOp, d.depthStencil.depthCompare);
  ds.depthBoundsTestEnable = d.depthStencil.depthBoundsTest;
  ds.stencilTestEnable = d.depthStencil.stencilTest;
  ds.front = toVk(d.depthStencil.front);
  ds.back = toVk(d.depthStencil.back);
  ds.minDepthBounds = d.depthStencil.minDepthBounds;
  ds.maxDepthBounds = d.depthStencil.maxDepthBounds;

  std::array<VkPipelineColorBlendAttachmentState, gfx::kMaxColorTargets> attachments{};
  std::array<VkFormat, gfx::kMaxColorTargets> colorFormats{};
  for (int i = 0; i < d.targets.colorCount; ++i) {
    const auto& b = d.blend.targets[i];
    auto& a = attachments[i];
    a.blendEnable = b.enable;
    a.srcColorBlendFactor = toVk(kBlendFactor, b.srcColor);
    a.dstColorBlendFactor = toVk(kBlendFactor, b.dstColor);
    a.colorBlendOp = toVk(kBlendOp, b.colorOp);
    a.srcAlphaBlendFactor = toVk(kBlendFactor, b.srcAlpha);
    a.dstAlphaBlendFactor = toVk(kBlendFactor, b.dstAlpha);
    a.alphaBlendOp = toVk(kBlendOp, b.alphaOp);
    a.colorWriteMask = VkColorComponentFlags(b.writeMask);
    colorFormats[i] = i == 0 && info.colorFormatOverride != VK_FORMAT_UNDEFINED
                          ? info.colorFormatOverride
                          : toVk(kColorFormat, d.targets.color[i]);
  }
  VkPipelineColorBlendStateCreateInfo cb = {VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  cb.attachmentCount = d.targets.colorCount;
  cb.pAttachments = attachments.data();
  for (int i = 0; i < 4; ++i) cb.blendConstants[i] = d.blend.constants[i];

  VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dyn = {VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dyn.dynamicStateCount = 2;
  dyn.pDynamicStates = dynamicStates;

  VkFormat depthFormat = toVk(kDepthFormat, d.targets.depth);
  VkPipelineRenderingCreateInfo rendering = {VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = d.targets.colorCount;
  rendering.pColorAttachmentFormats = colorFormats.data();
  rendering.depthAttachmentFormat = depthFormat;
  rendering.stencilAttachmentFormat =
      d.targets.depth == gfx::DepthFormat::D32_SFLOAT_S8_UINT ? depthFormat : VK_FORMAT_UNDEFINED;

  VkGraphicsPipelineCreateInfo pci = {VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  pci.pNext = &rendering;
  pci.stageCount = uint32_t(stages.size());
  pci.pStages = stages.data();
  pci.pVertexInputState = &vi;
  pci.pInputAssemblyState = &ia;
  pci.pViewportState = &vp;
  pci.pRasterizationState = &rs;
  pci.pMultisampleState = &ms;
  pci.pDepthStencilState = &ds;
  pci.pColorBlendState = &cb;
  pci.pDynamicState = &dyn;
  pci.layout = info.layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  RTR_TRY(vkAlloc("vkCreateGraphicsPipelines", "pipeline " + info.name, [&] {
    return vkCreateGraphicsPipelines(ctx.device(), VK_NULL_HANDLE, 1, &pci, nullptr, &pipeline);
  }));
  ctx.name(VK_OBJECT_TYPE_PIPELINE, pipeline, info.name);
  return UniquePipeline(ctx, pipeline);
}

} // namespace rtr::vk
