// The Vulkan backend: a FramePlan becomes buffers, a descriptor set, pipelines from the cache and one
// pre-recorded command buffer (dynamic rendering into an OffscreenTarget), plus a second command buffer
// for the readback copy. Thin by design: every policy (what to draw, in which order, with which state)
// was decided by planFrame(); this file only maps it onto Vulkan objects.
#include "render/vulkan_renderer.h"

#include "render/effect_library.h"
#include "render/frame_plan.h"
#include "vk/check.h"
#include "vk/offscreen.h"
#include "vk/pipeline.h"

#include <cstring>
#include <map>

namespace rtr::render {
namespace {

struct PipelineKey {
  std::string effect;
  ShaderVariant variant;
  gfx::PipelineDesc desc;
  bool operator<(const PipelineKey& o) const {
    if (effect != o.effect) return effect < o.effect;
    if (int c = std::memcmp(&variant, &o.variant, sizeof variant); c != 0) return c < 0;
    return std::memcmp(&desc, &o.desc, sizeof desc) < 0; // no padding: bytewise order is well defined
  }
};

// A mesh on the GPU: one buffer holding each attribute as its own array (the vertex streams of
// gfx/vertex.h, bindings 0..3, and for meshes with joints the skinning streams of bindings 5, 6), and the
// index buffer.
struct MeshBuffers {
  vk::UniqueBuffer vertices, indices;
  VkDeviceSize streamOffset[4] = {};
  VkDeviceSize skinOffset[2] = {}; // joints, weights
  bool skinStreams = false;
  uint32_t vertexCount = 0, indexCount = 0;
  VkIndexType indexType = VK_INDEX_TYPE_UINT32;
};

class VulkanFrame final : public RecordedFrame {
public:
  explicit VulkanFrame(const vk::Context& ctx) : ctx_(ctx) {}
  Result<void> submit() override { return run(renderCmd_.get()); }
  Result<Image> readback() override {
    auto r = run(readbackCmd_.get());
    if (!r) return r.error();
    return target_.readback();
  }

  vk::OffscreenTarget target_;
  std::vector<MeshBuffers> meshes_;
  vk::UniqueBuffer frameUbo_, lightUbo_, instances_;
  vk::UniqueBuffer skinning_, morphDeltas_, morphWeights_; // set 0 bindings 2..4
  vk::UniqueBuffer constantStream_; // bindings 5, 6 of unskinned draws (stride 0, see vk::meshVertexInput)
  vk::UniqueDescriptorPool pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  vk::UniqueCommandBuffer renderCmd_, readbackCmd_;
  vk::UniqueFence fence_;

private:
  Result<void> run(VkCommandBuffer cmd) {
    VkCommandBufferSubmitInfo cbi = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cbi.commandBuffer = cmd;
    VkSubmitInfo2 si = {VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &cbi;
    RTR_VK_CHECK(vkQueueSubmit2(ctx_.queue(), 1, &si, fence_.get()));
    RTR_VK_CHECK(vkWaitForFences(ctx_.device(), 1, &fence_.get(), VK_TRUE, UINT64_MAX));
    RTR_VK_CHECK(vkResetFences(ctx_.device(), 1, &fence_.get()));
    return {};
  }
  const vk::Context& ctx_;
};

class VulkanRenderer final : public Renderer {
public:
  static Result<std::unique_ptr<Renderer>> create(const RendererOptions& options);
  const DeviceInfo& device() const override { return info_; }
  std::vector<std::string> validationMessages() const override { return ctx_->messages(); }
  Result<std::unique_ptr<RecordedFrame>> record(const scene::Scene& scene,
                                                const FrameOptions& frame) override;

private:
  Result<VkPipeline> pipeline(const PlannedDraw& draw);
  static Result<gfx::PipelineDesc> effectState(void* self, const std::string& effect);
  void uploadMeshes(const scene::Scene& scene, VulkanFrame& f) const;
  void bindResources(VulkanFrame& f, const FramePlan& plan) const;

  std::unique_ptr<vk::Context> ctx_;
  DeviceInfo info_;
  vk::UniqueDescriptorSetLayout setLayout_;
  vk::UniquePipelineLayout pipelineLayout_;
  EffectLibrary effects_;
  std::map<PipelineKey, vk::UniquePipeline> pipelines_;
};

Result<std::unique_ptr<Renderer>> VulkanRenderer::create(const RendererOptions& options) {
  auto ctx = vk::Context::create({options.device, options.validate, {}, {}});
  if (!ctx) return ctx.error();
  auto r = std::make_unique<VulkanRenderer>();
  r->ctx_ = std::move(*ctx);
  const auto& props = r->ctx_->properties();
  r->info_.deviceName = props.deviceName;
  r->info_.driverName = r->ctx_->driverProperties().driverName;
  r->info_.driverInfo = r->ctx_->driverProperties().driverInfo;
  r->info_.apiVersion = std::to_string(VK_API_VERSION_MAJOR(props.apiVersion)) + "." +
                        std::to_string(VK_API_VERSION_MINOR(props.apiVersion)) + "." +
                        std::to_string(VK_API_VERSION_PATCH(props.apiVersion));
  r->info_.maxImageDimension2D = int(props.limits.maxImageDimension2D);
  r->info_.sampleCounts = r->ctx_->framebufferSampleCounts();

  // One layout for every effect: the engine interface of shaders/lib/interface.glsl.
  const VkShaderStageFlags stages =
      VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  const VkShaderStageFlags vertex = VK_SHADER_STAGE_VERTEX_BIT;
  VkDescriptorSetLayoutBinding bindings[] = {
      {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, stages, nullptr},                         // FrameBlock
      {1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, stages, nullptr},                         // LightBlock
      {gfx::kSkinningBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, vertex, nullptr},     // joint palettes
      {gfx::kMorphDeltasBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, vertex, nullptr},  // morph deltas
      {gfx::kMorphWeightsBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, vertex, nullptr}, // morph weights
  };
  VkDescriptorSetLayoutCreateInfo dci = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  dci.bindingCount = uint32_t(std::size(bindings));
  dci.pBindings = bindings;
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  RTR_VK_CHECK(vkCreateDescriptorSetLayout(r->ctx_->device(), &dci, nullptr, &setLayout));
  r->ctx_->name(VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, setLayout, "engine interface set 0");
  r->setLayout_ = vk::UniqueDescriptorSetLayout(*r->ctx_, setLayout);
  VkPushConstantRange materialRange = {stages, 0, sizeof(GpuMaterial)};
  VkPipelineLayoutCreateInfo pci = {VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  pci.pushConstantRangeCount = 1;
  pci.pPushConstantRanges = &materialRange;
  pci.setLayoutCount = 1;
  pci.pSetLayouts = &r->setLayout_.get();
  VkPipelineLayout layout = VK_NULL_HANDLE;
  RTR_VK_CHECK(vkCreatePipelineLayout(r->ctx_->device(), &pci, nullptr, &layout));
  r->ctx_->name(VK_OBJECT_TYPE_PIPELINE_LAYOUT, layout, "engine interface layout");
  r->pipelineLayout_ = vk::UniquePipelineLayout(*r->ctx_, layout);
  return std::unique_ptr<Renderer>(std::move(r));
}

Result<gfx::PipelineDesc> VulkanRenderer::effectState(void* self, const std::string& effect) {
  auto loaded = static_cast<VulkanRenderer*>(self)->effects_.get(effect);
  if (!loaded) return loaded.error();
  return (*loaded)->effect.state;
}

Result<VkPipeline> VulkanRenderer::pipeline(const PlannedDraw& draw) {
  PipelineKey key{draw.effect, draw.variant, draw.desc};
  if (auto it = pipelines_.find(key); it != pipelines_.end()) return it->second.get();
  auto loaded = effects_.get(draw.effect);
  if (!loaded) return loaded.error();
  const LoadedEffect& e = **loaded;
  vk::GraphicsPipelineInfo info;
  info.name =
      draw.effect + " (shading " + std::to_string(draw.variant.shadingFrequency) +
      (draw.variant.skinning ? ", skinning " + std::to_string(draw.variant.skinning) : "") +
      (draw.variant.morphTargets ? ", " + std::to_string(draw.variant.morphTargets) + " morph targets" : "") +
      ")";
  info.stages.push_back({VK_SHADER_STAGE_VERTEX_BIT, e.vertex, e.effect.vertex.filename().string()});
  if (!e.geometry.empty()) {
    if (!ctx_->features().geometryShader)
      return makeError("effect '" + draw.effect + "' needs a geometry shader, which this device lacks");
    info.stages.push_back({VK_SHADER_STAGE_GEOMETRY_BIT, e.geometry, e.effect.geometry.filename().string()});
  }
  info.stages.push_back({VK_SHADER_STAGE_FRAGMENT_BIT, e.fragment, e.effect.fragment.filename().string()});
  int32_t constants[kShaderVariantConstants];
  std::memcpy(constants, &draw.variant, sizeof constants);
  for (int id = 0; id < kShaderVariantConstants; ++id)
    info.specialization.push_back({uint32_t(id), constants[id]});
  info.vertexInput = vk::meshVertexInput(e.vertex, draw.variant.skinning != 0);
  info.desc = draw.desc;
  info.layout = pipelineLayout_.get();
  auto p = vk::createGraphicsPipeline(*ctx_, info);
  if (!p) return p.error();
  VkPipeline handle = p->get();
  pipelines_.emplace(std::move(key), std::move(*p));
  return handle;
}

void VulkanRenderer::uploadMeshes(const scene::Scene& scene, VulkanFrame& f) const {
  f.meshes_.resize(scene.meshes.size());
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const auto& m = scene.meshes[i];
    auto& b = f.meshes_[i];
    const size_t n = m.vertices.size();
    b.vertexCount = uint32_t(n);
    b.indexCount = uint32_t(m.indices.size());
    if (n == 0) continue;
    // Interleaved records -> one array per attribute (positions, normals, colours, uv0, and for skinned
    // meshes joints and weights), in one buffer. Every stream starts at a multiple of 4 bytes.
    b.skinStreams = m.joints.size() == n && m.weights.size() == n;
    const VkDeviceSize sizes[4] = {12, 12, 16, 8};
    VkDeviceSize offset = 0;
    for (int s = 0; s < 4; ++s) {
      b.streamOffset[s] = offset;
      offset += sizes[s] * n;
    }
    if (b.skinStreams) {
      b.skinOffset[0] = offset;
      b.skinOffset[1] = offset + 8 * n;
      offset += 24 * n;
    }
    std::vector<uint8_t> soa(offset);
    for (size_t v = 0; v < n; ++v) {
      const gfx::Vertex& x = m.vertices[v];
      std::memcpy(&soa[b.streamOffset[0] + 12 * v], &x.position, 12);
      std::memcpy(&soa[b.streamOffset[1] + 12 * v], &x.normal, 12);
      std::memcpy(&soa[b.streamOffset[2] + 16 * v], &x.color, 16);
      std::memcpy(&soa[b.streamOffset[3] + 8 * v], &x.uv0, 8);
    }
    if (b.skinStreams) {
      static_assert(sizeof(glm::u16vec4) == 8 && sizeof(glm::vec4) == 16);
      std::memcpy(&soa[b.skinOffset[0]], m.joints.data(), 8 * n);
      std::memcpy(&soa[b.skinOffset[1]], m.weights.data(), 16 * n);
    }
    b.vertices = vk::makeDeviceBuffer(*ctx_, soa.data(), soa.size(), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                      "mesh '" + m.name + "' vertex streams");
    if (m.indices.empty()) continue;
    // 16-bit indices when every index fits: half the index traffic, as any engine would do.
    if (n <= 65536) {
      std::vector<uint16_t> small(m.indices.begin(), m.indices.end());
      b.indexType = VK_INDEX_TYPE_UINT16;
      b.indices = vk::makeDeviceBuffer(*ctx_, small.data(), small.size() * sizeof(uint16_t),
                                       VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "mesh '" + m.name + "' indices");
    } else {
      b.indices = vk::makeDeviceBuffer(*ctx_, m.indices.data(), m.indices.size() * sizeof(uint32_t),
                                       VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "mesh '" + m.name + "' indices");
    }
  }
}

void VulkanRenderer::bindResources(VulkanFrame& f, const FramePlan& plan) const {
  auto hostBuffer = [&](const void* data, size_t size, VkBufferUsageFlags usage, const char* name) {
    auto b = vk::makeBuffer(*ctx_, std::max<size_t>(size, 16), usage, true, name);
    std::memcpy(b->mapped, data, size);
    return b;
  };
  f.frameUbo_ = hostBuffer(&plan.frame, sizeof plan.frame, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "frame block");
  f.lightUbo_ = hostBuffer(plan.lights.data(), plan.lights.size() * sizeof(GpuLight),
                           VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "lights");
  f.instances_ = hostBuffer(plan.instances.data(), plan.instances.size() * sizeof(gfx::InstanceData),
                            VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "instances");
  f.skinning_ = hostBuffer(plan.skinning.data(), plan.skinning.size() * sizeof(glm::vec4),
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "joint palettes");
  f.morphDeltas_ = hostBuffer(plan.morphDeltas.data(), plan.morphDeltas.size() * sizeof(glm::vec4),
                              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "morph deltas");
  f.morphWeights_ = hostBuffer(plan.morphWeights.data(), plan.morphWeights.size() * sizeof(float),
                               VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "morph weights");
  const uint8_t zeros[16] = {};
  f.constantStream_ =
      hostBuffer(zeros, sizeof zeros, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "unskinned joints/weights");

  VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 2},
                                  {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 3}};
  VkDescriptorPoolCreateInfo pci = {VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pci.maxSets = 1;
  pci.poolSizeCount = 2;
  pci.pPoolSizes = sizes;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  RTR_VK_CHECK(vkCreateDescriptorPool(ctx_->device(), &pci, nullptr, &pool));
  ctx_->name(VK_OBJECT_TYPE_DESCRIPTOR_POOL, pool, "frame descriptors");
  f.pool_ = vk::UniqueDescriptorPool(*ctx_, pool);
  VkDescriptorSetAllocateInfo ai = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = pool;
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &setLayout_.get();
  RTR_VK_CHECK(vkAllocateDescriptorSets(ctx_->device(), &ai, &f.set_));

  VkDescriptorBufferInfo infos[] = {{f.frameUbo_->buffer, 0, VK_WHOLE_SIZE},
                                    {f.lightUbo_->buffer, 0, VK_WHOLE_SIZE},
                                    {f.skinning_->buffer, 0, VK_WHOLE_SIZE},
                                    {f.morphDeltas_->buffer, 0, VK_WHOLE_SIZE},
                                    {f.morphWeights_->buffer, 0, VK_WHOLE_SIZE}};
  VkWriteDescriptorSet writes[5];
  for (uint32_t i = 0; i < 5; ++i) {
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = f.set_;
    writes[i].dstBinding = i; // 0, 1 uniform; 2..4 storage (gfx/shader_interface.h)
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = i < 2 ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(ctx_->device(), 5, writes, 0, nullptr);
}

Result<std::unique_ptr<RecordedFrame>> VulkanRenderer::record(const scene::Scene& scene,
                                                              const FrameOptions& options) {
  auto plan = planFrame(scene, options, &VulkanRenderer::effectState, this);
  if (!plan) return plan.error();
  gfx::DepthFormat depth = gfx::DepthFormat::D32_SFLOAT;
  for (const auto& d : plan->draws)
    if (d.desc.targets.depth == gfx::DepthFormat::D32_SFLOAT_S8_UINT) depth = d.desc.targets.depth;
  for (auto& d : plan->draws) d.desc.targets.depth = depth; // one framebuffer: every pipeline agrees on it

  auto target = vk::OffscreenTarget::create(
      *ctx_, {uint32_t(options.width), uint32_t(options.height), options.format, depth, options.samples});
  if (!target) return target.error();

  std::vector<VkPipeline> pipelines;
  for (const auto& d : plan->draws) {
    auto p = pipeline(d);
    if (!p) return p.error();
    pipelines.push_back(*p);
  }

  auto f = std::make_unique<VulkanFrame>(*ctx_);
  f->target_ = std::move(*target);
  uploadMeshes(scene, *f);
  bindResources(*f, *plan);
  f->fence_ = vk::makeFence(*ctx_, "frame fence");
  f->renderCmd_ = vk::makeCommandBuffer(*ctx_, "frame render");
  f->readbackCmd_ = vk::makeCommandBuffer(*ctx_, "frame readback");

  VkCommandBufferBeginInfo bi = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO}; // re-submittable (no ONE_TIME)
  VkCommandBuffer cmd = f->renderCmd_.get();
  RTR_VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
  f->target_.begin(cmd, plan->clear);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), 0, 1, &f->set_, 0,
                          nullptr);
  const VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, gfx::kInstanceBinding, 1, &f->instances_->buffer, &zero);
  const VkBuffer constant[2] = {f->constantStream_->buffer, f->constantStream_->buffer};
  const VkDeviceSize zeros[2] = {0, 0};
  vkCmdBindVertexBuffers(cmd, gfx::kJointsBinding, 2, constant, zeros);
  VkPipeline bound = VK_NULL_HANDLE;
  int boundMesh = -1, boundSkinStreams = -1; // mesh whose joints/weights are bound, -1: the constant stream
  const GpuMaterial* boundMaterial = nullptr;
  const VkShaderStageFlags materialStages =
      VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  for (size_t i = 0; i < plan->draws.size(); ++i) {
    const PlannedDraw& d = plan->draws[i];
    const MeshBuffers& mesh = f->meshes_[d.mesh];
    if (mesh.vertexCount == 0) continue;
    if (pipelines[i] != bound) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bound = pipelines[i]);
    if (!boundMaterial || std::memcmp(boundMaterial, &d.material, sizeof d.material) != 0) {
      vkCmdPushConstants(cmd, pipelineLayout_.get(), materialStages, 0, sizeof d.material, &d.material);
      boundMaterial = &d.material;
    }
    if (d.mesh != boundMesh) {
      const VkBuffer buffers[4] = {mesh.vertices->buffer, mesh.vertices->buffer, mesh.vertices->buffer,
                                   mesh.vertices->buffer};
      vkCmdBindVertexBuffers(cmd, 0, 4, buffers, mesh.streamOffset);
      if (mesh.indexCount) vkCmdBindIndexBuffer(cmd, mesh.indices->buffer, 0, mesh.indexType);
      boundMesh = d.mesh;
    }
    const int skinStreams = d.variant.skinning && mesh.skinStreams ? d.mesh : -1;
    if (skinStreams != boundSkinStreams) {
      const VkBuffer skin[2] = {mesh.vertices->buffer, mesh.vertices->buffer};
      vkCmdBindVertexBuffers(cmd, gfx::kJointsBinding, 2, skinStreams >= 0 ? skin : constant,
                             skinStreams >= 0 ? mesh.skinOffset : zeros);
      boundSkinStreams = skinStreams;
    }
    if (mesh.indexCount)
      vkCmdDrawIndexed(cmd, mesh.indexCount, d.instanceCount, 0, 0, d.firstInstance);
    else
      vkCmdDraw(cmd, mesh.vertexCount, d.instanceCount, 0, d.firstInstance);
  }
  f->target_.end(cmd);
  RTR_VK_CHECK(vkEndCommandBuffer(cmd));

  VkCommandBuffer rb = f->readbackCmd_.get();
  RTR_VK_CHECK(vkBeginCommandBuffer(rb, &bi));
  f->target_.recordReadback(rb);
  RTR_VK_CHECK(vkEndCommandBuffer(rb));
  return std::unique_ptr<RecordedFrame>(std::move(f));
}

} // namespace

Result<std::unique_ptr<Renderer>> createVulkanRenderer(const RendererOptions& options) {
  return VulkanRenderer::create(options);
}

} // namespace rtr::render
