#pragma once
// C++ twins of the built-in "lit" shaders (shaders/lit.vert.glsl, lit_flat.geom.glsl, lit.frag.glsl) for the
// CPU reference pipeline. They read the same interface records the GPU reads (gfx/shader_interface.h), take
// the same specialization constants (gfx::ShaderVariant) and evaluate the shading equation with the very
// text of shaders/lib/shading.glsl (gfx/shading.h), so both backends run one set of formulas; only the
// sum over lights (shadeAllLights in shaders/lib/interface.glsl, three lines) is restated here. Vertex
// blending runs shaders/lib/skinning.glsl's text (gfx/skinning.h); fetching the joints' records and the
// morph sum (rtrMorph, rtrSkin of shaders/lib/vertex_inputs.glsl) are restated, reading the same buffers.
//
// Varyings (perspective-correct, as the GLSL declares them): world position (3), normal (3), colour (4).
// Limits: float32 throughout like the GPU, but the order of operations (and fused multiply-adds) may differ
// from the SPIR-V that lavapipe compiles, so results agree to rounding, not bit for bit.
#include "gfx/sampler_desc.h"
#include "gfx/shader_interface.h"
#include "gfx/vertex.h"
#include "reference/pipeline.h"
#include "reference/texture.h"

#include <span>

namespace rtr::ref {

// One combined image sampler of set 1: the texture (never null while its slot is sampled) and the sampler.
struct BoundTexture {
  const Texture* texture = nullptr;
  gfx::SamplerDesc sampler;
};

// Everything the lit shaders read besides the vertex index: the bound vertex and instance streams,
// the uniform blocks, the push-constant material, and the specialization constants.
struct LitBindings {
  std::span<const gfx::Vertex> vertices;
  std::span<const glm::u16vec4> joints;         // JOINTS_0 (read when variant.skinning != 0)
  std::span<const glm::vec4> weights;           // WEIGHTS_0
  std::span<const glm::vec2> uv1;               // TEXCOORD_1 (read when variant.uvSets == 2)
  std::span<const gfx::InstanceData> instances; // indexed by gl_InstanceIndex
  const gfx::GpuFrame* frame = nullptr;
  std::span<const gfx::GpuLight> lights; // variant.lightCount of them
  // Set 0 bindings 2..4 (layouts in gfx/shader_interface.h), indexed through material.draw.
  std::span<const glm::vec4> skinning, morphDeltas;
  std::span<const float> morphWeights;
  gfx::GpuMaterial material{};
  gfx::ShaderVariant variant;
  // Set 1 (texturing, note §6): bindings 0..4 the 2D slots, 5 the cube map; read when variant.textures != 0.
  std::array<BoundTexture, gfx::kTextureSlotCount + 1> textures{};
  const gfx::GpuTextureBlock* textureBlock = nullptr;
};

// Varying slots (float offsets into ClipVertex::varyings). Textured variants add the two UV sets.
inline constexpr int kLitWorldPosition = 0, kLitNormal = 3, kLitColor = 6, kLitUV = 10, kLitVaryingCount = 10,
                     kLitTexturedVaryingCount = 14;
VaryingLayout litVaryings(const gfx::ShaderVariant& variant);

class LitVertexStage final : public VertexStage {
public:
  explicit LitVertexStage(const LitBindings& b) : b_(b) {}
  void run(uint32_t vertexIndex, uint32_t instanceIndex, ClipVertex& out) const override;

private:
  const LitBindings& b_;
};

// Flat shading (note §5.5.1, per primitive): one evaluation at the triangle's centre with its face normal.
class LitFlatGeometryStage final : public GeometryStage {
public:
  explicit LitFlatGeometryStage(const LitBindings& b) : b_(b) {}
  void run(const std::array<ClipVertex, 3>& in, std::vector<std::array<ClipVertex, 3>>& out) const override;

private:
  const LitBindings& b_;
};

class LitFragmentStage final : public FragmentStage {
public:
  explicit LitFragmentStage(const LitBindings& b) : b_(b) {}
  bool mayDiscard() const override { return b_.variant.alphaMask != 0; }
  void run(const FragmentQuad& quad, FragmentQuadOutput& out) const override;

private:
  const LitBindings& b_;
};

} // namespace rtr::ref
