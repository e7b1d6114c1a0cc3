// The CPU backend of Renderer: the same FramePlan the Vulkan backend records, executed by the reference
// pipeline (engine/reference) with the C++ twins of the built-in shaders. One draw of the plan is one
// ref::Device::draw, in plan order, into one framebuffer; the frame's result is its resolve.
//
// Limits: only the built-in effects ("lit", "lit-flat") have C++ twins. An effect file with its own
// shaders cannot run here and is reported as such (one line); there is no SPIR-V interpreter.
#include "render/cpu_renderer.h"

#include "reference/framebuffer.h"
#include "reference/lit_shaders.h"
#include "reference/pipeline.h"
#include "reference/raster.h"
#include "reference/texture.h"
#include "render/effect_library.h"
#include "render/frame_plan.h"

#include <thread>

namespace rtr::render {
namespace {

bool builtinEffect(const std::string& effect) {
  return effect == "lit" || effect == "lit-flat";
}

// The textures a frame samples: the scene's, decoded for the reference sampler (with the box-filtered
// chain where the Vulkan backend would blit one, see scene::MipSource), and the white textures unbound
// slots hold (as on Vulkan).
struct FrameTextures {
  std::vector<ref::Texture> scene;
  const ref::Texture* white2D = nullptr;
  const ref::Texture* whiteCube = nullptr;
};

Result<std::vector<ref::Texture>> decodeTextures(const scene::Scene& scene) {
  std::vector<ref::Texture> out;
  for (const scene::Texture& t : scene.textures) {
    Result<ref::Texture> decoded = makeError("");
    if (t.mips == scene::MipSource::Gpu) {
      TextureImage chain = t.image;
      chain.levels.resize(1);
      auto mips = generateMipsCpu(chain, MipFilter::Box);
      if (!mips) return mips.error().prefixed("texture '" + t.name + "': ");
      decoded = ref::Texture::build(chain);
    } else {
      decoded = ref::Texture::build(t.image);
    }
    if (!decoded) return decoded.error().prefixed("texture '" + t.name + "': ");
    out.push_back(std::move(*decoded));
  }
  return out;
}

class CpuFrame final : public RecordedFrame {
public:
  CpuFrame(ref::Device& device, const scene::Scene& scene, FramePlan plan, ref::Framebuffer fb,
           FrameTextures textures)
      : device_(device), scene_(scene), plan_(std::move(plan)), fb_(std::move(fb)),
        textures_(std::move(textures)) {}

  Result<void> submit() override {
    fb_.clearColor(0, plan_.clear);
    fb_.clearDepthStencil(1.0f, 0);
    for (const PlannedDraw& d : plan_.draws) {
      auto r = draw(d);
      if (!r) return r;
    }
    return {};
  }
  Result<Image> readback() override { return fb_.resolve(0); }

private:
  Result<void> draw(const PlannedDraw& d) {
    const scene::Mesh& mesh = scene_.meshes[size_t(d.mesh)];
    if (mesh.vertices.empty()) return {};
    ref::LitBindings b;
    b.vertices = mesh.vertices;
    b.joints = mesh.joints;
    b.weights = mesh.weights;
    b.uv1 = mesh.uv1;
    b.instances = plan_.instances;
    b.frame = &plan_.frame;
    b.lights = plan_.lights;
    b.skinning = plan_.skinning;
    b.morphDeltas = plan_.morphDeltas;
    b.morphWeights = plan_.morphWeights;
    b.material = d.material;
    b.variant = d.variant;
    const TextureSet& set = plan_.textureSets[size_t(d.textureSet)];
    b.textureBlock = &set.block;
    for (int t = 0; t < kTextureBindings; ++t) {
      const int index = set.texture[size_t(t)];
      b.textures[size_t(t)] = {index >= 0                           ? &textures_.scene[size_t(index)]
                               : t == int(gfx::kCubeTextureBinding) ? textures_.whiteCube
                                                                    : textures_.white2D,
                               set.sampler[size_t(t)]};
    }
    const ref::LitVertexStage vertex(b);
    const ref::LitFlatGeometryStage geometry(b);
    const ref::LitFragmentStage fragment(b);
    ref::DrawCall call;
    call.desc = &d.desc;
    call.vertex = &vertex;
    call.geometry = d.effect == "lit-flat" ? &geometry : nullptr;
    call.fragment = &fragment;
    call.varyings = ref::litVaryings(d.variant);
    if (!mesh.indices.empty()) {
      call.indices = mesh.indices.data();
      call.count = uint32_t(mesh.indices.size());
    } else {
      call.count = uint32_t(mesh.vertices.size());
    }
    call.firstInstance = d.firstInstance;
    call.instanceCount = d.instanceCount;
    auto r = device_.draw(fb_, call);
    if (!r) return r.error().prefixed("mesh '" + mesh.name + "': ");
    return {};
  }

  ref::Device& device_;
  const scene::Scene& scene_; // the caller keeps the scene alive while the frame is used (as for Vulkan)
  FramePlan plan_;
  ref::Framebuffer fb_;
  FrameTextures textures_;
};

class CpuRenderer final : public Renderer {
public:
  explicit CpuRenderer(const RendererOptions& options) : device_(options.threads) {
    TextureImage white;
    white.width = white.height = 1;
    white.format = TexelFormat::RGBA8_UNORM;
    white.levels.push_back({1, 1, std::vector<uint8_t>(4, 255)});
    white2D_ = *ref::Texture::build(white); // well-formed by construction
    white.layers = 6;
    white.cube = true;
    white.levels[0].bytes.assign(24, 255);
    whiteCube_ = *ref::Texture::build(white);
    info_.deviceName = "rtr CPU reference (" + std::to_string(device_.threads()) + " threads)";
    info_.driverName = "rtr reference";
    info_.driverInfo = "engine/reference, lavapipe 22.3.6 rules";
    info_.apiVersion = "1.3";
    info_.maxImageDimension2D = int(ref::kMaxTargetSize);
    info_.sampleCounts = {1, 4};
  }
  const DeviceInfo& device() const override { return info_; }
  std::vector<std::string> validationMessages() const override { return {}; }
  void reloadEffects() override { effects_.clear(); }

  Result<std::unique_ptr<RecordedFrame>> record(const scene::Scene& scene,
                                                const FrameOptions& options) override {
    auto plan = planFrame(scene, options, &CpuRenderer::effectState, this);
    if (!plan) return plan.error();
    ref::FramebufferDesc fd;
    fd.width = uint32_t(options.width);
    fd.height = uint32_t(options.height);
    fd.samples = uint32_t(options.samples);
    fd.color[0] = options.format;
    fd.depth = gfx::DepthFormat::D32_SFLOAT;
    for (const auto& d : plan->draws)
      if (d.desc.targets.depth == gfx::DepthFormat::D32_SFLOAT_S8_UINT) fd.depth = d.desc.targets.depth;
    for (auto& d : plan->draws) d.desc.targets.depth = fd.depth; // one framebuffer, as on Vulkan
    auto fb = ref::Framebuffer::create(fd);
    if (!fb) return fb.error();
    auto decoded = decodeTextures(scene);
    if (!decoded) return decoded.error();
    FrameTextures textures{std::move(*decoded), &white2D_, &whiteCube_};
    return std::unique_ptr<RecordedFrame>(
        std::make_unique<CpuFrame>(device_, scene, std::move(*plan), std::move(*fb), std::move(textures)));
  }

private:
  static Result<gfx::PipelineDesc> effectState(void* self, const std::string& effect) {
    auto loaded = static_cast<CpuRenderer*>(self)->effects_.get(effect);
    if (!loaded) return loaded.error();
    if (!builtinEffect(effect))
      return makeError(
          "effect '" + effect +
          "' runs its own shaders; the CPU reference has C++ twins only of the built-in effects (lit, "
          "lit-flat): use --backend vulkan");
    return (*loaded)->effect.state;
  }

  DeviceInfo info_;
  ref::Device device_;
  EffectLibrary effects_;
  ref::Texture white2D_, whiteCube_;
};

} // namespace

Result<std::unique_ptr<Renderer>> createCpuRenderer(const RendererOptions& options) {
  return std::unique_ptr<Renderer>(std::make_unique<CpuRenderer>(options));
}

} // namespace rtr::render
