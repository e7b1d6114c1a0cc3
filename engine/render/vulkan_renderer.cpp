// The Vulkan backend: a FramePlan becomes buffers, a descriptor set, pipelines from the cache and one
// pre-recorded command buffer (dynamic rendering into an OffscreenTarget), plus a second command buffer
// for the readback copy. Thin by design: every policy (what to draw, in which order, with which state)
// was decided by planFrame(); this file only maps it onto Vulkan objects.
#include "render/vulkan_renderer.h"

#include "render/effect_library.h"
#include "render/frame_plan.h"
#include "vk/allocation.h"
#include "vk/check.h"
#include "vk/engine_layout.h"
#include "vk/offscreen.h"
#include "vk/pipeline.h"
#include "vk/sampler_cache.h"
#include "vk/texture.h"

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
// gfx/vertex.h, bindings 0..3, for meshes with joints the skinning streams of bindings 5, 6, and for meshes
// with TEXCOORD_1 the uv1 stream of binding 7), and the index buffer.
struct MeshBuffers {
  vk::UniqueBuffer vertices, indices;
  VkDeviceSize streamOffset[4] = {};
  VkDeviceSize skinOffset[2] = {}; // joints, weights
  VkDeviceSize uv1Offset = 0;      // binding 7: uv1, or uv0 (streamOffset[3]) for a mesh without it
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
  std::optional<double> gpuMilliseconds() const override {
    if (!timestamps_ || !submitted_) return std::nullopt;
    uint64_t ticks[2] = {};
    if (vkGetQueryPoolResults(ctx_.device(), timestamps_.get(), 0, 2, sizeof ticks, ticks, sizeof ticks[0],
                              VK_QUERY_RESULT_64_BIT) != VK_SUCCESS)
      return std::nullopt; // not available is not an error for a statistic
    const uint64_t mask = timestampBits_ >= 64 ? ~0ull : (1ull << timestampBits_) - 1;
    return double((ticks[1] - ticks[0]) & mask) * double(ctx_.properties().limits.timestampPeriod) * 1e-6;
  }

  vk::OffscreenTarget target_;
  std::vector<MeshBuffers> meshes_;
  vk::UniqueBuffer frameUbo_, lightUbo_, instances_;
  vk::UniqueBuffer skinning_, morphDeltas_, morphWeights_; // set 0 bindings 2..4
  vk::UniqueBuffer constantStream_;   // bindings 5, 6 of unskinned draws (stride 0, see vk::meshVertexInput)
  std::vector<vk::Texture> textures_; // the scene's textures (index = Scene::textures)
  std::vector<vk::UniqueBuffer> textureBlocks_; // one TextureBlock per plan texture set
  vk::UniqueDescriptorPool pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  std::vector<VkDescriptorSet> textureSets_; // set 1, one per FramePlan::textureSets
  vk::UniqueCommandBuffer renderCmd_, readbackCmd_;
  vk::UniqueFence fence_;
  vk::UniqueQueryPool timestamps_; // two timestamps around the render (absent without queue timestamps)
  uint32_t timestampBits_ = 0;
  bool submitted_ = false;

private:
  Result<void> run(VkCommandBuffer cmd) {
    submitted_ = submitted_ || cmd == renderCmd_.get();
    return vk::submitAndWait(ctx_, cmd, fence_.get(),
                             cmd == renderCmd_.get() ? "the frame's submission" : "the frame's readback");
  }
  const vk::Context& ctx_;
};

class VulkanRenderer final : public Renderer {
public:
  static Result<std::unique_ptr<Renderer>> create(const RendererOptions& options);
  const DeviceInfo& device() const override { return info_; }
  std::vector<std::string> validationMessages() const override { return ctx_->messages(); }
  void reloadEffects() override;
  Result<std::unique_ptr<RecordedFrame>> record(const scene::Scene& scene,
                                                const FrameOptions& frame) override;

private:
  Result<VkPipeline> pipeline(const PlannedDraw& draw);
  static Result<gfx::PipelineDesc> effectState(void* self, const std::string& effect);
  Result<void> uploadMeshes(const scene::Scene& scene, VulkanFrame& f) const;
  Result<void> uploadTextures(const scene::Scene& scene, VulkanFrame& f) const;
  Result<void> bindResources(VulkanFrame& f, const FramePlan& plan) const;
  Result<void> bindTextureSets(VulkanFrame& f, const FramePlan& plan);
  Result<void> makeCommands(VulkanFrame& f) const;

  std::unique_ptr<vk::Context> ownedCtx_; // empty when RendererOptions::context was given
  vk::Context* ctx_ = nullptr;
  DeviceInfo info_;
  vk::EngineLayout layout_;
  std::unique_ptr<vk::SamplerCache> samplers_;
  vk::Texture white2D_, whiteCube_; // what unbound texture slots hold
  EffectLibrary effects_;
  std::map<PipelineKey, vk::UniquePipeline> pipelines_;
};

Result<std::unique_ptr<Renderer>> VulkanRenderer::create(const RendererOptions& options) {
  auto r = std::make_unique<VulkanRenderer>();
  if (options.context) {
    r->ctx_ = options.context;
  } else {
    auto ctx = vk::Context::create({options.device, options.validate, {}, {}});
    if (!ctx) return ctx.error();
    r->ownedCtx_ = std::move(*ctx);
    r->ctx_ = r->ownedCtx_.get();
  }
  const auto& props = r->ctx_->properties();
  r->info_.deviceName = props.deviceName;
  r->info_.driverName = r->ctx_->driverProperties().driverName;
  r->info_.driverInfo = r->ctx_->driverProperties().driverInfo;
  r->info_.apiVersion = std::to_string(VK_API_VERSION_MAJOR(props.apiVersion)) + "." +
                        std::to_string(VK_API_VERSION_MINOR(props.apiVersion)) + "." +
                        std::to_string(VK_API_VERSION_PATCH(props.apiVersion));
  r->info_.maxImageDimension2D = int(props.limits.maxImageDimension2D);
  r->info_.sampleCounts = r->ctx_->framebufferSampleCounts();

  auto layout = vk::createEngineLayout(*r->ctx_);
  if (!layout) return layout.error();
  r->layout_ = std::move(*layout);

  r->samplers_ = std::make_unique<vk::SamplerCache>(*r->ctx_);
  TextureImage white;
  white.width = white.height = 1;
  white.format = TexelFormat::RGBA8_UNORM;
  white.levels.push_back({1, 1, std::vector<uint8_t>(4, 255)});
  auto white2D = vk::uploadTexture(*r->ctx_, white, {false, "unbound slot (white)"});
  if (!white2D) return white2D.error();
  r->white2D_ = std::move(*white2D);
  white.layers = 6;
  white.cube = true;
  white.levels[0].bytes.assign(24, 255);
  auto whiteCube = vk::uploadTexture(*r->ctx_, white, {false, "unbound cube slot (white)"});
  if (!whiteCube) return whiteCube.error();
  r->whiteCube_ = std::move(*whiteCube);
  return std::unique_ptr<Renderer>(std::move(r));
}

void VulkanRenderer::reloadEffects() {
  // Pipelines of built-in effects are kept (their shaders cannot change); every other is rebuilt.
  for (auto it = pipelines_.begin(); it != pipelines_.end();)
    it = it->first.effect.ends_with(".json") ? pipelines_.erase(it) : std::next(it);
  effects_.clear();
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
  info.vertexInput = vk::meshVertexInput(e.vertex, draw.variant.skinning != 0, draw.variant.uvSets == 2);
  info.desc = draw.desc;
  info.layout = layout_.pipeline.get();
  auto p = vk::createGraphicsPipeline(*ctx_, info);
  if (!p) return p.error();
  VkPipeline handle = p->get();
  pipelines_.emplace(std::move(key), std::move(*p));
  return handle;
}

Result<void> VulkanRenderer::uploadMeshes(const scene::Scene& scene, VulkanFrame& f) const {
  f.meshes_.resize(scene.meshes.size());
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const auto& m = scene.meshes[i];
    auto& b = f.meshes_[i];
    const size_t n = m.vertices.size();
    b.vertexCount = uint32_t(n);
    b.indexCount = uint32_t(m.indices.size());
    if (n == 0) continue;
    // Interleaved records -> one array per attribute (positions, normals, colours, uv0, for skinned
    // meshes joints and weights, and uv1 when the mesh has it), in one buffer. Every stream starts at a
    // multiple of 4 bytes.
    b.skinStreams = m.joints.size() == n && m.weights.size() == n;
    const bool uv1 = m.uv1.size() == n;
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
    b.uv1Offset = uv1 ? offset : b.streamOffset[3];
    if (uv1) offset += 8 * n;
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
    static_assert(sizeof(glm::vec2) == 8);
    if (uv1) std::memcpy(&soa[b.uv1Offset], m.uv1.data(), 8 * n);
    auto vertices = vk::makeDeviceBuffer(*ctx_, soa.data(), soa.size(), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                         "mesh '" + m.name + "' vertex streams");
    if (!vertices) return vertices.error();
    b.vertices = std::move(*vertices);
    if (m.indices.empty()) continue;
    // 16-bit indices when every index fits: half the index traffic, as any engine would do.
    std::vector<uint16_t> small;
    if (n <= 65536) {
      small.assign(m.indices.begin(), m.indices.end());
      b.indexType = VK_INDEX_TYPE_UINT16;
    }
    auto indices =
        small.empty()
            ? vk::makeDeviceBuffer(*ctx_, m.indices.data(), m.indices.size() * sizeof(uint32_t),
                                   VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "mesh '" + m.name + "' indices")
            : vk::makeDeviceBuffer(*ctx_, small.data(), small.size() * sizeof(uint16_t),
                                   VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "mesh '" + m.name + "' indices");
    if (!indices) return indices.error();
    b.indices = std::move(*indices);
  }
  return {};
}

Result<void> VulkanRenderer::uploadTextures(const scene::Scene& scene, VulkanFrame& f) const {
  f.textures_.clear();
  for (const scene::Texture& t : scene.textures) {
    auto uploaded =
        vk::uploadTexture(*ctx_, t.image, {t.mips == scene::MipSource::Gpu, "texture '" + t.name + "'"});
    if (!uploaded) return uploaded.error();
    f.textures_.push_back(std::move(*uploaded));
  }
  return {};
}

// One descriptor set 1 per texture set of the plan: the slots' image views with their samplers (the white
// textures where a slot is unbound) and the TextureBlock.
Result<void> VulkanRenderer::bindTextureSets(VulkanFrame& f, const FramePlan& plan) {
  const auto count = uint32_t(plan.textureSets.size());
  std::vector<VkDescriptorSetLayout> layouts(count, layout_.textureSet.get());
  f.textureSets_.resize(count);
  RTR_TRY(vk::allocateDescriptorSets(*ctx_, f.pool_.get(), layouts.data(), count, f.textureSets_.data(),
                                     "texture descriptor sets"));
  for (uint32_t s = 0; s < count; ++s) {
    const TextureSet& set = plan.textureSets[s];
    auto made = vk::makeBuffer(*ctx_, sizeof set.block, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true,
                               "texture block " + std::to_string(s));
    if (!made) return made.error();
    f.textureBlocks_.push_back(std::move(*made));
    std::memcpy(f.textureBlocks_.back()->mapped, &set.block, sizeof set.block);
    VkDescriptorImageInfo images[kTextureBindings];
    for (int b = 0; b < kTextureBindings; ++b) {
      const bool cube = b == int(gfx::kCubeTextureBinding);
      const vk::Texture& t = set.texture[size_t(b)] >= 0 ? f.textures_[size_t(set.texture[size_t(b)])]
                             : cube                      ? whiteCube_
                                                         : white2D_;
      auto sampler = samplers_->get(set.sampler[size_t(b)]);
      if (!sampler) return sampler.error();
      images[b] = {*sampler, t.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    }
    const VkDescriptorBufferInfo block = {f.textureBlocks_.back()->buffer, 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet writes[2] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET},
                                      {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
    writes[0].dstSet = writes[1].dstSet = f.textureSets_[s];
    writes[0].dstBinding = 0; // bindings 0..5 are consecutive: one write fills them all
    writes[0].descriptorCount = kTextureBindings;
    writes[0].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    writes[0].pImageInfo = images;
    writes[1].dstBinding = gfx::kTextureBlockBinding;
    writes[1].descriptorCount = 1;
    writes[1].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    writes[1].pBufferInfo = &block;
    vkUpdateDescriptorSets(ctx_->device(), 2, writes, 0, nullptr);
  }
  return {};
}

Result<void> VulkanRenderer::bindResources(VulkanFrame& f, const FramePlan& plan) const {
  auto hostBuffer = [&](vk::UniqueBuffer& out, const void* data, size_t size, VkBufferUsageFlags usage,
                        const char* name) -> Result<void> {
    auto b = vk::makeBuffer(*ctx_, std::max<size_t>(size, 16), usage, true, name);
    if (!b) return b.error();
    if (size) std::memcpy((*b)->mapped, data, size);
    out = std::move(*b);
    return {};
  };
  RTR_TRY(hostBuffer(f.frameUbo_, &plan.frame, sizeof plan.frame, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                     "frame block"));
  RTR_TRY(hostBuffer(f.lightUbo_, plan.lights.data(), plan.lights.size() * sizeof(GpuLight),
                     VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "lights"));
  RTR_TRY(hostBuffer(f.instances_, plan.instances.data(), plan.instances.size() * sizeof(gfx::InstanceData),
                     VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "instances"));
  RTR_TRY(hostBuffer(f.skinning_, plan.skinning.data(), plan.skinning.size() * sizeof(glm::vec4),
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "joint palettes"));
  RTR_TRY(hostBuffer(f.morphDeltas_, plan.morphDeltas.data(), plan.morphDeltas.size() * sizeof(glm::vec4),
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "morph deltas"));
  RTR_TRY(hostBuffer(f.morphWeights_, plan.morphWeights.data(), plan.morphWeights.size() * sizeof(float),
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "morph weights"));
  const uint8_t zeros[16] = {};
  RTR_TRY(hostBuffer(f.constantStream_, zeros, sizeof zeros, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                     "unskinned joints/weights"));

  const auto textureSets = uint32_t(plan.textureSets.size());
  VkDescriptorPoolSize sizes[] = {
      {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 2 + textureSets},
      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 3},
      {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, uint32_t(kTextureBindings) * textureSets}};
  VkDescriptorPoolCreateInfo pci = {VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pci.maxSets = 1 + textureSets;
  pci.poolSizeCount = 3;
  pci.pPoolSizes = sizes;
  auto pool = vk::makeDescriptorPool(*ctx_, pci, "frame descriptors");
  if (!pool) return pool.error();
  f.pool_ = std::move(*pool);
  RTR_TRY(vk::allocateDescriptorSets(*ctx_, f.pool_.get(), &layout_.frameSet.get(), 1, &f.set_,
                                     "the frame descriptor set"));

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
  return {};
}

// The frame's fence, its two command buffers and its timestamp pool.
Result<void> VulkanRenderer::makeCommands(VulkanFrame& f) const {
  auto fence = vk::makeFence(*ctx_, "frame fence");
  if (!fence) return fence.error();
  f.fence_ = std::move(*fence);
  auto render = vk::makeCommandBuffer(*ctx_, "frame render");
  if (!render) return render.error();
  f.renderCmd_ = std::move(*render);
  auto timestamps = vk::makeTimestampPool(*ctx_, 2, "frame timestamps", f.timestampBits_);
  if (!timestamps) return timestamps.error();
  f.timestamps_ = std::move(*timestamps);
  auto readback = vk::makeCommandBuffer(*ctx_, "frame readback");
  if (!readback) return readback.error();
  f.readbackCmd_ = std::move(*readback);
  return {};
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
  RTR_TRY(uploadMeshes(scene, *f));
  RTR_TRY(uploadTextures(scene, *f));
  RTR_TRY(bindResources(*f, *plan));
  RTR_TRY(bindTextureSets(*f, *plan));
  RTR_TRY(makeCommands(*f));

  VkCommandBufferBeginInfo bi = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO}; // re-submittable (no ONE_TIME)
  VkCommandBuffer cmd = f->renderCmd_.get();
  RTR_TRY(vk::allocTry(vkBeginCommandBuffer(cmd, &bi), "vkBeginCommandBuffer", "the frame's commands"));
  if (f->timestamps_) {
    vkCmdResetQueryPool(cmd, f->timestamps_.get(), 0, 2);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, f->timestamps_.get(), 0);
  }
  f->target_.begin(cmd, plan->clear);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.pipeline.get(), 0, 1, &f->set_, 0,
                          nullptr);
  const VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, gfx::kInstanceBinding, 1, &f->instances_->buffer, &zero);
  const VkBuffer constant[2] = {f->constantStream_->buffer, f->constantStream_->buffer};
  const VkDeviceSize zeros[2] = {0, 0};
  vkCmdBindVertexBuffers(cmd, gfx::kJointsBinding, 2, constant, zeros);
  VkPipeline bound = VK_NULL_HANDLE;
  int boundMesh = -1, boundSkinStreams = -1; // mesh whose joints/weights are bound, -1: the constant stream
  const GpuMaterial* boundMaterial = nullptr;
  int boundTextureSet = -1;
  const VkShaderStageFlags materialStages =
      VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  for (size_t i = 0; i < plan->draws.size(); ++i) {
    const PlannedDraw& d = plan->draws[i];
    const MeshBuffers& mesh = f->meshes_[d.mesh];
    if (mesh.vertexCount == 0) continue;
    if (pipelines[i] != bound) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bound = pipelines[i]);
    if (!boundMaterial || std::memcmp(boundMaterial, &d.material, sizeof d.material) != 0) {
      vkCmdPushConstants(cmd, layout_.pipeline.get(), materialStages, 0, sizeof d.material, &d.material);
      boundMaterial = &d.material;
    }
    if (d.textureSet != boundTextureSet) {
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.pipeline.get(), gfx::kTextureSet,
                              1, &f->textureSets_[size_t(d.textureSet)], 0, nullptr);
      boundTextureSet = d.textureSet;
    }
    if (d.mesh != boundMesh) {
      const VkBuffer buffers[4] = {mesh.vertices->buffer, mesh.vertices->buffer, mesh.vertices->buffer,
                                   mesh.vertices->buffer};
      vkCmdBindVertexBuffers(cmd, 0, 4, buffers, mesh.streamOffset);
      vkCmdBindVertexBuffers(cmd, gfx::kUv1Binding, 1, buffers, &mesh.uv1Offset);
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
  if (f->timestamps_)
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, f->timestamps_.get(), 1);
  RTR_TRY(vk::allocTry(vkEndCommandBuffer(cmd), "vkEndCommandBuffer", "the frame's commands"));

  VkCommandBuffer rb = f->readbackCmd_.get();
  RTR_TRY(vk::allocTry(vkBeginCommandBuffer(rb, &bi), "vkBeginCommandBuffer", "the frame's readback"));
  f->target_.recordReadback(rb);
  RTR_TRY(vk::allocTry(vkEndCommandBuffer(rb), "vkEndCommandBuffer", "the frame's readback"));
  return std::unique_ptr<RecordedFrame>(std::move(f));
}

} // namespace

Result<std::unique_ptr<Renderer>> createVulkanRenderer(const RendererOptions& options) {
  return VulkanRenderer::create(options);
}

} // namespace rtr::render
