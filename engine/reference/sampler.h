#pragma once
// CPU reference texture sampling (note §6.2): texel fetch and filtering of 2D textures as the Vulkan 1.3
// specification writes them in "Texel Input Operations" / "Image Operations" (sections "Wrapping
// Operation", "Texel Coordinate Selection", "Texel Filtering", "Level-of-Detail Operation", "Image Level(s)
// Selection"). Pure functions, thread-safe; the reference fragment stage calls them per 2x2 quad.
//
//   corresponder: u = s * width_d, v = t * height_d           (normalized coordinates only)
//   wrap         per address mode on integer texel coordinates (wrapTexel)
//   nearest      i = floor(u), j = floor(v)
//   linear       i0 = floor(u - 0.5), i1 = i0 + 1, alpha = frac(u - 0.5) (texel centres at half integers)
//   LOD          rho_max = max(sqrt(dudx^2 + dvdx^2), sqrt(dudy^2 + dvdy^2)) in level-0 texels,
//                lambda_base = log2(rho_max), lambda' = lambda_base + bias, lambda = clamp(lambda', minLod,
//                maxLod); lambda <= 0: magnified (magFilter), else minified (minFilter)
//   levels       d' = clamp(lambda, 0, q), q = levels - 1; mipmap nearest: d = ceil(d' + 0.5) - 1;
//                linear: d_hi = floor(d'), d_lo = min(d_hi + 1, q), result = mix(tau_hi, tau_lo, frac(d'))
//
// Texels are linear float RGBA: the caller decodes sRGB (and 8-bit UNORM as lavapipe stores it) before
// filtering, as the spec orders it ("sRGB to linear conversion ... before filtering").
//
// Limits (not implemented): anisotropic filtering (maxAnisotropy is ignored: isotropic rho_max, eta = 1),
// cube maps, arrays, 1D/3D images, depth compare, unnormalized coordinates, explicit gradients other than
// the ones passed in, texel offsets, gather, the implementation's reduced sub-texel / LOD precision
// (lavapipe's 8 fractional bits of filter weight are not modelled: results are exact float math), the
// device's maxSamplerLodBias clamp, image-view base level / minLod (level 0 is the view's first level).
#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <vector>

namespace rtr::ref {

// To be replaced by gfx::SamplerDesc (issue 5, engine/gfx) once it lands; kept minimal and local so the
// reference sampler could be written independently. Defaults are VkSamplerCreateInfo's neutral choices.
enum class TexFilter : uint8_t { Nearest, Linear };
enum class MipmapMode : uint8_t { Nearest, Linear };
enum class AddressMode : uint8_t { Repeat, MirroredRepeat, ClampToEdge, ClampToBorder, MirrorClampToEdge };

struct SamplerState {
  TexFilter magFilter = TexFilter::Nearest;
  TexFilter minFilter = TexFilter::Nearest;
  MipmapMode mipmapMode = MipmapMode::Nearest;
  AddressMode addressU = AddressMode::Repeat;
  AddressMode addressV = AddressMode::Repeat;
  glm::vec4 borderColor{0.0f, 0.0f, 0.0f, 0.0f}; // TRANSPARENT_BLACK; custom or predefined, as float RGBA
  float lodBias = 0.0f;                          // mipLodBias
  float minLod = 0.0f;
  float maxLod = 1000.0f; // VK_LOD_CLAMP_NONE
};

// To be replaced by core/texture_image.h (issue 5) once it lands. One mip level: width * height linear RGBA
// floats, row-major, row 0 first. Level i of a well-formed chain is max(1, w0 >> i) by max(1, h0 >> i).
struct TextureLevel {
  uint32_t width = 0, height = 0;
  const float* texels = nullptr; // 4 floats per texel, not owned
};

struct TextureView {
  std::vector<TextureLevel> levels; // level 0 first; empty view samples as (0, 0, 0, 0)
};

// The spec's wrapping operation on one integer texel coordinate for a level of `size` texels. The result
// is in [0, size) except for ClampToBorder, which may return -1 or size (meaning: border colour).
int32_t wrapTexel(AddressMode mode, int32_t i, int32_t size);

// One texel of `level` after wrapping (i, j); the border colour where ClampToBorder leaves the image.
glm::vec4 fetchTexel(const SamplerState& s, const TextureLevel& level, int32_t i, int32_t j);

// Filter one level at normalized (s, t) with `filter` (the Texel Filtering section; no LOD involved).
glm::vec4 filterLevel(const SamplerState& s, const TextureLevel& level, TexFilter filter, glm::vec2 st);

// lambda_base = log2(rho_max) from the normalized-coordinate derivatives, scaled to level-0 texels.
// -infinity when all derivatives are zero (the clamp to minLod then takes over).
float lodBase(const TextureView& tex, glm::vec2 dSdx, glm::vec2 dSdy);

// lambda = clamp(lambda_base + sampler bias + shader bias, minLod, maxLod); NaN becomes minLod.
float lodClamped(const SamplerState& s, float lambdaBase, float shaderBias = 0.0f);

// Sample at an already clamped lambda (lodClamped): magnification / minification choice, level
// selection by the mipmap mode, filtering of one or two levels.
glm::vec4 sampleAtLod(const SamplerState& s, const TextureView& tex, glm::vec2 st, float lambda);

// GLSL texture(sampler2D, st[, bias]) for one 2x2 quad: derivatives are the quad's coarse differences
// (quadDfdx / quadDfdy in reference/pipeline.h), so all four pixels share one lambda. Pixel i as in
// FragmentQuad: (x + (i & 1), y + (i >> 1)).
std::array<glm::vec4, 4> sampleQuad(const SamplerState& s, const TextureView& tex,
                                    const std::array<glm::vec2, 4>& st, float shaderBias = 0.0f);

// GLSL textureLod: lambda_base is the shader's lod (the sampler's bias and clamps still apply).
glm::vec4 sampleLod(const SamplerState& s, const TextureView& tex, glm::vec2 st, float lod);

} // namespace rtr::ref
