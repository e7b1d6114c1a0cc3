#pragma once
// The texturing part of the lit pixel shader's C++ twin (shaders/lib/textures.glsl, lit.frag.glsl), per
// 2x2 quad: GLSL's texture() takes derivatives implicitly across the quad, so the twin evaluates each
// texture coordinate at all four pixels (helper pixels included) before sampling, and the reference
// sampler takes the quad's differences as the GPU does. Internal to engine/reference.
#include "reference/lit_shaders.h"

#include <array>
#include <glm/vec4.hpp>

namespace rtr::ref {

// Everything the pixel stage samples for one quad, per pixel.
struct QuadTexels {
  std::array<glm::vec4, 4> base;     // base colour texel ⊗ detail (white when untextured)
  std::array<glm::vec3, 4> emissive; // emission (material emissive ⊗ emissive texel)
  std::array<float, 4> occlusion;    // 1 + strength · (texel.r - 1)
  std::array<glm::vec3, 4> normal;   // the perturbed normal when a normal texture is bound (else unused)
};

// Samples the bound slots of `b` for the quad. `normal[i]` is the interpolated, normalized, facing-
// corrected normal of pixel i (the input of normal mapping).
void sampleQuadTextures(const LitBindings& b, const FragmentQuad& quad,
                        const std::array<glm::vec3, 4>& normal, QuadTexels& out);

} // namespace rtr::ref
