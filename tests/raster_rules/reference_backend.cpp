// The CPU reference side of the harness (harness.h): ref::Device::draw with C++ passthrough stages, the
// twins of the Vulkan side's GLSL (position, point size and colour unchanged, colour `smooth`).
#include "harness.h"
#include "reference/framebuffer.h"
#include "reference/pipeline.h"

namespace rtr::rules {
namespace {

class PassthroughVertex final : public ref::VertexStage {
public:
  explicit PassthroughVertex(const std::vector<ClipVertex>& v) : vertices_(v) {}
  void run(uint32_t vertexIndex, uint32_t, ref::ClipVertex& out) const override {
    const ClipVertex& v = vertices_[vertexIndex];
    out.position = v.position;
    out.pointSize = v.pointSize;
    for (int c = 0; c < 4; ++c) out.varyings[size_t(c)] = v.color[c];
  }

private:
  const std::vector<ClipVertex>& vertices_;
};

class PassthroughFragment final : public ref::FragmentStage {
public:
  bool mayDiscard() const override { return false; }
  void run(const ref::FragmentQuad& quad, ref::FragmentQuadOutput& out) const override {
    for (size_t i = 0; i < 4; ++i) {
      const auto& v = quad.varyings[i];
      out.pixel[i].color[0] = glm::vec4(v[0], v[1], v[2], v[3]);
    }
    out.discardMask = 0;
  }
};

class ReferenceBackend final : public Backend {
public:
  Result<DrawResult> draw(const DrawRequest& r) override {
    ref::FramebufferDesc fd;
    fd.width = r.width;
    fd.height = r.height;
    fd.samples = r.desc.multisample.samples;
    fd.colorCount = 1;
    fd.color[0] = r.desc.targets.color[0];
    fd.depth = r.desc.targets.depth;
    auto fb = ref::Framebuffer::create(fd);
    if (!fb) return fb.error();
    fb->clearColor(0, r.clearColor);
    if (fd.depth != gfx::DepthFormat::None) fb->clearDepthStencil(r.clearDepth, 0);

    const PassthroughVertex vertex(r.vertices);
    const PassthroughFragment fragment;
    ref::DrawCall call;
    call.desc = &r.desc;
    call.vertex = &vertex;
    call.fragment = &fragment;
    call.varyings.count = 4;
    call.varyings.mode.fill(ref::Interpolation::Perspective);
    call.count = uint32_t(r.vertices.size());
    if (call.count > 0) RTR_TRY(device_.draw(*fb, call));
    DrawResult out;
    out.image = fb->resolve(0);
    return out;
  }

private:
  ref::Device device_{0};
};

} // namespace

Backend* referenceBackend(std::string& error) {
  static ReferenceBackend backend;
  error.clear();
  return &backend;
}

} // namespace rtr::rules
