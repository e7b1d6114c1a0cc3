// The Vulkan side of the harness (harness.h): lavapipe under the validation layer. Pipelines come from
// vk::createGraphicsPipeline with a raw vertex input (one interleaved binding: vec4 position at location
// 0, vec4 colour at location 1, float point size at location 2), since the engine's stream table
// (gfx::kVertexStreams) has vec3 positions.
#include "harness.h"
#include "shader/compiler.h"
#include "vk/check.h"
#include "vk/context.h"
#include "vk/offscreen.h"
#include "vk/pipeline.h"
#include "vk/resources.h"

#include <cstdlib>
#include <cstring>
#include <map>
#include <sys/stat.h>

namespace rtr::rules {
namespace {

constexpr const char* kVertexShader = R"(#version 450
layout(location = 0) in vec4 inPosition;
layout(location = 1) in vec4 inColor;
layout(location = 2) in float inPointSize;
layout(location = 0) out vec4 vColor;
void main() {
  gl_Position = inPosition;
  gl_PointSize = inPointSize;
  vColor = inColor;
}
)";
constexpr const char* kFragmentShader = R"(#version 450
layout(location = 0) in vec4 vColor;
layout(location = 0) out vec4 outColor;
void main() { outColor = vColor; }
)";

Result<std::vector<uint32_t>> compile(const char* source, shader::Stage stage, const char* name) {
  shader::CompileOptions o;
  o.stage = stage;
  o.fileName = name;
  auto spv = shader::compileGlsl(source, o);
  if (!spv) return spv.error();
  return spv->words;
}

class VulkanBackend final : public Backend {
public:
  static Result<std::unique_ptr<VulkanBackend>> create() {
    if (const char* d = std::getenv("XDG_RUNTIME_DIR"); !d || !*d) {
      char dir[] = "/tmp/rtr-rules-XXXXXX";
      if (mkdtemp(dir)) setenv("XDG_RUNTIME_DIR", dir, 1);
    }
    auto ctx = vk::Context::create({"", /*validate=*/true, {}, {}});
    if (!ctx) return ctx.error();
    if (!(*ctx)->validating()) return makeError("the validation layer is not active");
    std::unique_ptr<VulkanBackend> b(new VulkanBackend(std::move(*ctx)));
    auto vert = compile(kVertexShader, shader::Stage::Vertex, "rules_passthrough.vert");
    if (!vert) return vert.error();
    auto frag = compile(kFragmentShader, shader::Stage::Fragment, "rules_passthrough.frag");
    if (!frag) return frag.error();
    b->vert_ = std::move(*vert);
    b->frag_ = std::move(*frag);
    VkPipelineLayoutCreateInfo pci = {VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    VkPipelineLayout layout = VK_NULL_HANDLE;
    RTR_VK_CHECK(vkCreatePipelineLayout(b->ctx_->device(), &pci, nullptr, &layout));
    b->ctx_->name(VK_OBJECT_TYPE_PIPELINE_LAYOUT, layout, "rules layout");
    b->layout_ = vk::UniquePipelineLayout(*b->ctx_, layout);
    return b;
  }

  ~VulkanBackend() override {
    pipelines_.clear();
    layout_.reset();
  }

  Result<DrawResult> draw(const DrawRequest& r) override {
    const size_t before = ctx_->messages().size();
    auto pipeline = pipelineFor(r.desc);
    if (!pipeline) return pipeline.error();
    vk::OffscreenInfo oi;
    oi.width = r.width;
    oi.height = r.height;
    oi.color = r.desc.targets.color[0];
    oi.depth = r.desc.targets.depth;
    oi.samples = r.desc.multisample.samples;
    auto target = vk::OffscreenTarget::create(*ctx_, oi);
    if (!target) return target.error();
    const VkDeviceSize bytes =
        std::max<VkDeviceSize>(sizeof(ClipVertex), r.vertices.size() * sizeof(ClipVertex));
    auto made = vk::makeBuffer(*ctx_, bytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, true, "rules vertices");
    if (!made) return made.error();
    vk::UniqueBuffer vb = std::move(*made);
    if (!r.vertices.empty())
      std::memcpy(vb->mapped, r.vertices.data(), r.vertices.size() * sizeof(ClipVertex));
    const VkPipeline p = *pipeline;
    auto ran = ctx_->submitNow([&](VkCommandBuffer cmd) {
      target->begin(cmd, r.clearColor, r.clearDepth);
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p);
      const VkDeviceSize offset = 0;
      vkCmdBindVertexBuffers(cmd, 0, 1, &vb->buffer, &offset);
      if (!r.vertices.empty()) vkCmdDraw(cmd, uint32_t(r.vertices.size()), 1, 0, 0);
      target->end(cmd);
      target->recordReadback(cmd);
    });
    if (!ran) return ran.error();
    DrawResult out;
    out.image = target->readback();
    const auto all = ctx_->messages();
    out.messages.assign(all.begin() + std::ptrdiff_t(std::min(before, all.size())), all.end());
    return out;
  }

private:
  explicit VulkanBackend(std::unique_ptr<vk::Context> ctx) : ctx_(std::move(ctx)) {}

  Result<VkPipeline> pipelineFor(const gfx::PipelineDesc& desc) {
    const uint64_t key = gfx::hash(desc);
    if (auto it = pipelines_.find(key); it != pipelines_.end() && it->second.first == desc)
      return it->second.second.get();
    vk::GraphicsPipelineInfo info;
    info.stages.push_back({VK_SHADER_STAGE_VERTEX_BIT, vert_, "rules_passthrough.vert"});
    info.stages.push_back({VK_SHADER_STAGE_FRAGMENT_BIT, frag_, "rules_passthrough.frag"});
    info.vertexInput.bindings.push_back({0, sizeof(ClipVertex), VK_VERTEX_INPUT_RATE_VERTEX});
    info.vertexInput.attributes.push_back(
        {0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(ClipVertex, position)});
    info.vertexInput.attributes.push_back({1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(ClipVertex, color)});
    info.vertexInput.attributes.push_back({2, 0, VK_FORMAT_R32_SFLOAT, offsetof(ClipVertex, pointSize)});
    info.desc = desc;
    info.layout = layout_.get();
    info.name = "rules pipeline";
    auto p = vk::createGraphicsPipeline(*ctx_, info);
    if (!p) return p.error();
    const VkPipeline handle = p->get();
    pipelines_[key] = {desc, std::move(*p)};
    return handle;
  }

  std::unique_ptr<vk::Context> ctx_;
  std::vector<uint32_t> vert_, frag_;
  vk::UniquePipelineLayout layout_;
  std::map<uint64_t, std::pair<gfx::PipelineDesc, vk::UniquePipeline>> pipelines_;
};

} // namespace

Backend* vulkanBackend(std::string& error) {
  static std::string createError;
  static std::unique_ptr<VulkanBackend> backend = [] {
    auto b = VulkanBackend::create();
    if (!b) {
      createError = b.error().message;
      return std::unique_ptr<VulkanBackend>();
    }
    return std::move(*b);
  }();
  error = createError;
  return backend.get();
}

} // namespace rtr::rules
